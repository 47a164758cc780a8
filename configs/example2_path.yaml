# A path of Example 2's robot (Berti, Merlet, Carricato, Table 2): rho1 from 4 to 10 m in 31
# points with rho2 = 10 m and rho3 = 9 m. Every equilibrium of every point, and how each one
# continues into the next point (branches.csv: links proved, branches appearing and vanishing);
# about 2.5 s serially. scripts/plot_path draws it (docs/user-guide.md, "Paths").
robot:
  base: [[0, 0, 0], [10, 0, 0], [0, 12, 0]]            # A1..A3, base frame (m)
  platform: [[0, 0, 0], [9.899494936611665, 0, 0], [4.949747468305833, 4.949747468305833, 7]]  # B1'..B3' (m)
  center_of_mass: [4.949747468305833, 4.949747468305833, 0]  # G', platform frame (m)
  load: [0, 0, 1]                                      # force at G, base frame (N)
cables:
  batch:
    path:                                              # rho1, rho2, rho3 (m), in order along the path
      - [4, 10, 9]
      - [4.2, 10, 9]
      - [4.4, 10, 9]
      - [4.6, 10, 9]
      - [4.8, 10, 9]
      - [5, 10, 9]
      - [5.2, 10, 9]
      - [5.4, 10, 9]
      - [5.6, 10, 9]
      - [5.8, 10, 9]
      - [6, 10, 9]
      - [6.2, 10, 9]
      - [6.4, 10, 9]
      - [6.6, 10, 9]
      - [6.8, 10, 9]
      - [7, 10, 9]
      - [7.2, 10, 9]
      - [7.4, 10, 9]
      - [7.6, 10, 9]
      - [7.8, 10, 9]
      - [8, 10, 9]
      - [8.2, 10, 9]
      - [8.4, 10, 9]
      - [8.6, 10, 9]
      - [8.8, 10, 9]
      - [9, 10, 9]
      - [9.2, 10, 9]
      - [9.4, 10, 9]
      - [9.6, 10, 9]
      - [9.8, 10, 9]
      - [10, 10, 9]
search:
  tension_max: 2.0                                     # tau1..tau3 in [0, 2] N
