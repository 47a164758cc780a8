# Example 1 of Berti, Merlet, Carricato, "Solution of the Direct Geometrico-Static Problem
# of 3-3 Cable-Driven Parallel Robots by Interval Analysis: Preliminary Results" (Table 1).
# Expected: 6 equilibria with all cable tensions positive (10 real solutions in all).
# Exact platform data (the paper prints them rounded): b2' = [sqrt 2, 0, 0],
# b3' = [sqrt 2 / 2, sqrt 2 / 2, 1], g' = [sqrt 2 / 2, sqrt 2 / 2, 0].
robot:
  base: [[0, 0, 0], [10, 0, 0], [0, 12, 0]]            # A1..A3, base frame (m)
  platform: [[0, 0, 0], [1.4142135623730951, 0, 0], [0.7071067811865476, 0.7071067811865476, 1]]  # B1'..B3' (m)
  center_of_mass: [0.7071067811865476, 0.7071067811865476, 0]  # G', platform frame (m)
  load: [0, 0, 1]                                      # force at G, base frame (N)
cables:
  lengths: [7.5, 10.0, 9.5]                            # rho1..rho3 (m)
search:
  tension_max: 2.0                                     # tau1..tau3 in [0, 2] N
solver:
  formulation: R1
  epsilon: 1.0e-3
  shaving: false
  bisector: largest_first
