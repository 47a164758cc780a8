# An exact-data robot symmetric under x -> 8 - x, searched in x3 >= 4: of its 7 equilibria
# there, the 4 that are their own mirror images have x3 = 4 exactly, on the domain's bound; each
# is reported with boundary "x3>=4".
robot:
  base: [[0, 0, 0], [8, 0, 0], [4, 8, 0]]
  platform: [[0, 0, 0], [2, 0, 0], [1, 2, 0]]
  center_of_mass: [1, 1, -1]
  load: [0, 0, 1]
cables:
  lengths: [8, 8, 8]
search:
  tension_max: 4
  domain: {x3: [4, 20]}
