# Strong scaling and the job size on this machine: scripts/sweep configs/sweeps/scaling.yaml
# (94 runs). K = 1 is the serial solver, K >= 2 a master and
# K - 1 workers; K = 3 is one worker per core here (the master sleeps while it waits).
# Then: scripts/plot results/sweeps/scaling/sweep.csv, and scripts/trace-model on the runs of the
# set `model` (docs/scaling.md).
output: results/sweeps/scaling
repetitions: 5
timeout_s: 300
problems: [configs/example1.yaml, configs/example2.yaml]
sets:
  - name: strong                           # the configs' own N (10000)
    ranks: [1, 2, 3]
  - name: bisections                       # the job size at one worker per core
    ranks: [3]
    bisections_per_job: [10, 100, 1000, 10000]
  - name: model                            # traced runs (trace.csv) for scripts/trace-model
    ranks: [2, 3]
    bisections_per_job: [100, 10000]
    repetitions: 3
    trace: true
