# A workspace map of Example 2's robot (Berti, Merlet, Carricato, Table 2): every equilibrium,
# slack cables included, over a 9 x 9 grid of rho1 and rho3 with rho2 = 10 m (81 instances,
# about 10 s serially). scripts/plot_map draws it (docs/user-guide.md, "Workspace maps").
robot:
  base: [[0, 0, 0], [10, 0, 0], [0, 12, 0]]            # A1..A3, base frame (m)
  platform: [[0, 0, 0], [9.899494936611665, 0, 0], [4.949747468305833, 4.949747468305833, 7]]  # B1'..B3' (m)
  center_of_mass: [4.949747468305833, 4.949747468305833, 0]  # G', platform frame (m)
  load: [0, 0, 1]                                      # force at G, base frame (N)
cables:
  batch:
    grid: {rho1: [4.0, 10.0, 9], rho2: [10.0, 10.0, 1], rho3: [6.0, 12.0, 9]}   # 81 instances
search:
  tension_max: 2.0                                     # tau1..tau3 in [0, 2] N
  slack_cables: true
