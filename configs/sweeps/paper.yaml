# The paper's Tables 3-4: Examples 1 and 2 with formulations R1, R2 and R3, serially (K = 1) and
# in parallel (K = 3: a master and 2 workers; the paper's parallel version ran 2 threads on its
# 2-core laptop). scripts/sweep configs/sweeps/paper.yaml, then scripts/plot (docs/scaling.md).
# A rerun of the sweep skips the rows that are done and retries the others.
output: results/sweeps/paper
repetitions: 3
timeout_s: 900
problems: [configs/example1.yaml, configs/example2.yaml]
formulations: [R1, R2, R3]
ranks: [1, 3]
