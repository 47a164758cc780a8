# A random robot (Example 1's layout with every point, G and the lengths perturbed; seed 1, draw 4
# of a throwaway generator): 9 equilibria, all certified, 0.7 s serially. For the MPI determinism test.
robot:
  base: [[0, 0, 0], [9.574, -1.319, 0.009], [1.928, 13.082, 0.158]]
  platform: [[0, 0, 0], [6.644, 0.044, 1.439], [3.996, 3.618, 4.568]]
  center_of_mass: [3.1, 3.218, -0.518]
  load: [0, 0, 1]
cables:
  lengths: [8.351, 10.961, 10.659]
