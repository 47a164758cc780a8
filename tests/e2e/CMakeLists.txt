# End-to-end tests: plain CTest tests that run the cdpr-dgp binary (Python 3, standard library).
# COST (on the longest tests) makes them start first when ctest runs tests in parallel (scripts/test).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "python3 not found: the end-to-end tests are not registered")
  return()
endif()

set(_e2e ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME "e2e: example1" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_solve.py $<TARGET_FILE:cdpr-dgp>
         ${PROJECT_SOURCE_DIR}/configs/example1.yaml ${_e2e}/expected_example1.txt)
add_test(NAME "e2e: example2" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_solve.py $<TARGET_FILE:cdpr-dgp>
         ${PROJECT_SOURCE_DIR}/configs/example2.yaml ${_e2e}/expected_example2.txt)
# A process started by hand skips MPI (src/app/mpi_launch.hpp); CDPR_MPI=1 makes it a one-rank
# MPI world instead (Open MPI's singleton), which must give the same solutions.
add_test(NAME "e2e: example2 as a one-rank MPI world (CDPR_MPI=1)" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_solve.py
         $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR}/configs/example2.yaml ${_e2e}/expected_example2.txt)
set_tests_properties("e2e: example2 as a one-rank MPI world (CDPR_MPI=1)" PROPERTIES ENVIRONMENT "CDPR_MPI=1")
# R2 and R3 must find R1's solutions, certified (the same expected rows).
foreach(_f R2 R3)
  foreach(_ex 1 2)
    add_test(NAME "e2e: example${_ex} ${_f}" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_solve.py $<TARGET_FILE:cdpr-dgp>
             ${PROJECT_SOURCE_DIR}/configs/example${_ex}.yaml ${_e2e}/expected_example${_ex}.txt --formulation ${_f})
  endforeach()
endforeach()
add_test(NAME "e2e: bad input" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_bad_input.py $<TARGET_FILE:cdpr-dgp>
         ${PROJECT_SOURCE_DIR})
add_test(NAME "e2e: limit and replace" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_limit.py $<TARGET_FILE:cdpr-dgp>
         ${PROJECT_SOURCE_DIR})
add_test(NAME "e2e: no solution is complete" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_no_solution.py $<TARGET_FILE:cdpr-dgp>
         ${PROJECT_SOURCE_DIR})
set_tests_properties("e2e: example1" PROPERTIES TIMEOUT 900)
# Equilibria on a bound of the requested domain (tau3 = 0; x3 = 4), pinned, R1 = R2 = R3.
foreach(_b tension domain)
  add_test(NAME "e2e: equilibria on the ${_b} bound, R1 R2 R3" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_boundary.py
           $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR}/scripts/mpirun-cdpr ${_e2e}/data/boundary_${_b}.yaml
           ${_e2e}/expected_boundary_${_b}.txt R1 R2 R3)
endforeach()
# The progress line of a run logged to a file: every 10 s.
add_test(NAME "e2e: progress in a log every 10 s" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_progress_log.py
         $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR})
set_tests_properties("e2e: progress in a log every 10 s" PROPERTIES TIMEOUT 600)
# The lift after the search obeys max_boxes; --resume finishes it.
add_test(NAME "e2e: a limit stops the lift, resume finishes it" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_lift_limits.py
         $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR})
set_tests_properties("e2e: a limit stops the lift, resume finishes it" PROPERTIES TIMEOUT 600)
# No silent tension cap: the default finds an equilibrium above 2 |load|; a cap says so.
add_test(NAME "e2e: no silent tension cap" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_tension_cap.py
         $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR})
set_tests_properties("e2e: no silent tension cap" PROPERTIES TIMEOUT 600)
# An uncertain box: stability undecided, the final line a lower bound.
add_test(NAME "e2e: uncertain boxes say what they are" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_uncertain.py
         $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR})
# Two runs into one folder, a killed run's lock, user files across a rerun, the umask.
add_test(NAME "e2e: output folder: lock, user files, umask" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_output_folder.py
         $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR})
set_tests_properties("e2e: output folder: lock, user files, umask" PROPERTIES TIMEOUT 600)
# Epsilon below the resolution of doubles: the search still ends (R1, R2, R3).
add_test(NAME "e2e: epsilon 1e-15 ends" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_tiny_epsilon.py $<TARGET_FILE:cdpr-dgp>
         ${PROJECT_SOURCE_DIR})
set_tests_properties("e2e: epsilon 1e-15 ends" PROPERTIES TIMEOUT 600)
# 20 robots of the population benchmark: known equilibria found, independent check, R1 = R2 = R3.
add_test(NAME "e2e: robot population subset" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_population.py
         $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR})
set_tests_properties("e2e: robot population subset" PROPERTIES TIMEOUT 1200 COST 40)
# scripts/mpirun-cdpr's command lines for Open MPI, MPICH and srun in SLURM, with stub launchers.
add_test(NAME "e2e: launcher command lines (Open MPI, MPICH, SLURM)" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_launcher.py
         $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR}/scripts/mpirun-cdpr ${PROJECT_SOURCE_DIR}/configs/example1.yaml)
add_test(NAME "e2e: solutions checker" COMMAND ${Python3_EXECUTABLE} ${_e2e}/test_check_solutions.py
         ${_e2e}/expected_example1.txt)

# MPI end-to-end tests: the binary under mpirun, through scripts/mpirun-cdpr (which sets
# --allow-run-as-root, --oversubscribe and --bind-to none for this machine). Each run is killed,
# process group and session, when it exceeds its time-out.
find_program(CDPR_MPIRUN mpirun)
if(NOT CDPR_MPIRUN)
  message(WARNING "mpirun not found: the MPI end-to-end tests are not registered")
else()
  set(_launcher ${PROJECT_SOURCE_DIR}/scripts/mpirun-cdpr)
  set(_ex1 ${PROJECT_SOURCE_DIR}/configs/example1.yaml)
  set(_ex2 ${PROJECT_SOURCE_DIR}/configs/example2.yaml)
  # Example 2: K ranks x N bisections per job (N = 1 and 10 only with K = 3, they are the slow ones).
  foreach(_runs "1:100;1:1000" "2:100;2:1000" "3:1;3:10;3:100;3:1000" "4:100;4:1000")
    string(REGEX MATCH "^[0-9]+" _k "${_runs}")
    add_test(NAME "e2e mpi: example2 K=${_k} same as serial"
             COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_mpi_determinism.py $<TARGET_FILE:cdpr-dgp> ${_launcher} ${_ex2} ${_runs})
  endforeach()
  add_test(NAME "e2e mpi: example1 K=3 same as serial"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_mpi_determinism.py $<TARGET_FILE:cdpr-dgp> ${_launcher} ${_ex1}
                   --certified 6 3:1000)
  # R3 under mpirun: the pose solutions merged on the master are lifted to R1 there.
  add_test(NAME "e2e mpi: example2 R3 K=3 same as serial"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_mpi_determinism.py $<TARGET_FILE:cdpr-dgp> ${_launcher} ${_ex2}
                   --certified 5 --formulation R3 3:100 3:1000)
  add_test(NAME "e2e mpi: random robot (9 equilibria) same as serial"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_mpi_determinism.py $<TARGET_FILE:cdpr-dgp> ${_launcher}
                   ${_e2e}/data/random_robot.yaml --certified 9 2:10000 3:1000)
  foreach(_b tension domain)
    add_test(NAME "e2e mpi: equilibria on the ${_b} bound, K=3" COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_boundary.py
             $<TARGET_FILE:cdpr-dgp> ${_launcher} ${_e2e}/data/boundary_${_b}.yaml ${_e2e}/expected_boundary_${_b}.txt
             R1:3 R3:3)
  endforeach()
  add_test(NAME "e2e mpi: bad input"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_mpi_bad_input.py $<TARGET_FILE:cdpr-dgp> ${_launcher} ${PROJECT_SOURCE_DIR})
  add_test(NAME "e2e mpi: summary parallel section"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_mpi_summary.py $<TARGET_FILE:cdpr-dgp> ${_launcher} ${_ex2})
  set_tests_properties("e2e mpi: example1 K=3 same as serial" PROPERTIES TIMEOUT 900)
  add_test(NAME "e2e mpi: slack cables on Example 2 (two-taut equilibria, MPI, resume)"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_slack_cables.py $<TARGET_FILE:cdpr-dgp> ${_launcher} ${PROJECT_SOURCE_DIR})
  add_test(NAME "e2e mpi: batch of instances same as each alone"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_batch.py $<TARGET_FILE:cdpr-dgp> ${_launcher} ${PROJECT_SOURCE_DIR})
  set_tests_properties("e2e mpi: batch of instances same as each alone" PROPERTIES TIMEOUT 900)
  add_test(NAME "e2e mpi: a streamed batch stopped, killed, tampered with and resumed"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_batch_stream.py $<TARGET_FILE:cdpr-dgp> ${_launcher} ${PROJECT_SOURCE_DIR})
  set_tests_properties("e2e mpi: a streamed batch stopped, killed, tampered with and resumed" PROPERTIES TIMEOUT 900)
  add_test(NAME "e2e mpi: a batch of 2,000 instances: each as alone, serial = mpirun -np 3 = killed and resumed"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_batch_2000.py $<TARGET_FILE:cdpr-dgp> ${_launcher} ${PROJECT_SOURCE_DIR})
  set_tests_properties("e2e mpi: a batch of 2,000 instances: each as alone, serial = mpirun -np 3 = killed and resumed" PROPERTIES TIMEOUT 1500 COST 200)
  # A path: branches.csv consistent with solutions.csv and summary.json; list = CSV = mpirun -np 3;
  # scripts/plot_path.
  add_test(NAME "e2e mpi: path batch, proved branches and their picture"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_path.py $<TARGET_FILE:cdpr-dgp> ${_launcher} ${PROJECT_SOURCE_DIR})
  set_tests_properties("e2e mpi: path batch, proved branches and their picture" PROPERTIES TIMEOUT 900)
  # Killed (SIGKILL at seeded moments), signalled (SIGUSR1, SIGINT) and resumed runs of Example 1.
  add_test(NAME "e2e mpi: checkpoint, kill and resume"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_checkpoint.py $<TARGET_FILE:cdpr-dgp> ${_launcher} ${PROJECT_SOURCE_DIR})
  set_tests_properties("e2e mpi: checkpoint, kill and resume" PROPERTIES TIMEOUT 900)
  # A network of workstations: two network namespaces joined by a veth pair, Open MPI over TCP,
  # the master on one "host", the workers on the other. Needs root (CAP_NET_ADMIN); skipped
  # (exit status 77) where namespaces cannot be made.
  add_test(NAME "e2e mpi: two hosts over TCP (network namespaces)"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_netns.py $<TARGET_FILE:cdpr-dgp> ${_ex2})
  set_tests_properties("e2e mpi: two hosts over TCP (network namespaces)" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  # scripts/sweep, scripts/plot and scripts/trace-model on a tiny sweep of Example 2 (about 30 s;
  # skipped, exit 77, when their Python environment cannot be set up; the first set-up may take
  # minutes).
  add_test(NAME "e2e mpi: sweep, rerun, plot and trace-model"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_sweep.py $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR})
  set_tests_properties("e2e mpi: sweep, rerun, plot and trace-model" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  # scripts/run-example with a stub cmake: what it builds, what it prints where, a failing build.
  add_test(NAME "e2e mpi: scripts/run-example builds the solver alone, quietly"
           COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_run_example.py $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR})
endif()

# scripts/plot_poses on a solved Example 2 (skipped, exit 77, when its Python environment
# cannot be set up: no venv module or no network for pip on first use).
add_test(NAME "e2e: plot poses"
         COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_plot_poses.py $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR})
set_tests_properties("e2e: plot poses" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1500)

# scripts/plot_map on a solved grid batch (skipped, exit 77, as plot poses).
add_test(NAME "e2e: plot map"
         COMMAND ${Python3_EXECUTABLE} ${_e2e}/e2e_plot_map.py $<TARGET_FILE:cdpr-dgp> ${PROJECT_SOURCE_DIR})
set_tests_properties("e2e: plot map" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1500)
