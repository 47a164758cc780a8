# Weak scaling over instance batches: W workers (K = W + 1 ranks; K = 1: serially, one worker's
# batch) solve one config whose cables.batch holds 4 x W cable-length triples, on a grid over the
# ranges below (around Example 2's [7.5, 10, 9.5]; these instances search 18,000-25,000 boxes
# each). scripts/sweep configs/sweeps/batch.yaml writes the generated configs into
# results/sweeps/batch/configs/. Until the binary reads cables.batch every run is an error row,
# retried by a rerun.
output: results/sweeps/batch
repetitions: 3
timeout_s: 600
problems: [configs/example2.yaml]
sets:
  - name: weak
    ranks: [1, 2, 3]
    batch: {instances_per_worker: 4, rho1: [7.0, 8.0], rho2: [9.5, 10.5], rho3: [9.0, 10.0]}
