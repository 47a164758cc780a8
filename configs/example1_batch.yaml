# Example 1's robot for a 2 x 2 grid of cable lengths around the paper's [7.5, 10.0, 9.5]: an
# instance batch (docs/user-guide.md, "Instance batches"), and the harder case of
# scripts/bench-parallel: 4 instances, about 4 times the boxes of Example 1 alone.
robot:
  base: [[0, 0, 0], [10, 0, 0], [0, 12, 0]]            # A1..A3, base frame (m)
  platform: [[0, 0, 0], [1.4142135623730951, 0, 0], [0.7071067811865476, 0.7071067811865476, 1]]  # B1'..B3' (m)
  center_of_mass: [0.7071067811865476, 0.7071067811865476, 0]  # G', platform frame (m)
  load: [0, 0, 1]                                      # force at G, base frame (N)
cables:
  batch:
    grid: {rho1: [7.4, 7.6, 2], rho2: [10.0, 10.0, 1], rho3: [9.4, 9.6, 2]}   # 4 instances
search:
  tension_max: 2.0                                     # tau1..tau3 in [0, 2] N
