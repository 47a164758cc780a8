# Example 2 of Berti, Merlet, Carricato, "Solution of the Direct Geometrico-Static Problem
# of 3-3 Cable-Driven Parallel Robots by Interval Analysis: Preliminary Results" (Table 2).
# With search.slack_cables: the 5 equilibria with all cables taut and 12 with one cable slack
# (hanging on two cables: taut 23: 4, 13: 5, 12: 3; docs/user-guide.md, "Slack cables").
# The platform and G' of Example 1 scaled by 7 (exact values; the paper prints them rounded,
# and its "4.98" is a misprint of 4.95): b2' = [7 sqrt 2, 0, 0],
# b3' = [7 sqrt 2 / 2, 7 sqrt 2 / 2, 7], g' = [7 sqrt 2 / 2, 7 sqrt 2 / 2, 0].
robot:
  base: [[0, 0, 0], [10, 0, 0], [0, 12, 0]]            # A1..A3, base frame (m)
  platform: [[0, 0, 0], [9.899494936611665, 0, 0], [4.949747468305833, 4.949747468305833, 7]]  # B1'..B3' (m)
  center_of_mass: [4.949747468305833, 4.949747468305833, 0]  # G', platform frame (m)
  load: [0, 0, 1]                                      # force at G, base frame (N)
cables:
  lengths: [7.5, 10.0, 9.5]                            # rho1..rho3 (m)
search:
  tension_max: 2.0                                     # tau1..tau3 in [0, 2] N
  slack_cables: true                                   # also the equilibria with a cable slack
solver:
  formulation: R1
  epsilon: 1.0e-3
  shaving: false
  bisector: largest_first
