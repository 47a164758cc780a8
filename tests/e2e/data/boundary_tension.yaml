# An exact-data robot (every number exact in binary, the canonical frame is the input frame) with
# an equilibrium on the bound tau3 = 0: b1 = (3, 0, 4), b2 = (5, 0, 4), b3 = (4, 2, 4),
# tau = (5/4, 5/4, 0). Its enclosure straddles tau3 = 0, so it is reported with boundary
# "tau3>=0" whatever the sign of its rounded tau3. 4 equilibria in all.
robot:
  base: [[0, 0, 0], [8, 0, 0], [4, 5, 0]]
  platform: [[0, 0, 0], [2, 0, 0], [1, 2, 0]]
  center_of_mass: [1, 0, 1]
  load: [0, 0, 2]
cables:
  lengths: [5, 5, 5]
search:
  tension_max: 8
