# Weak scaling over instance batches: W workers (K = W + 1 ranks; K = 1: serially, one worker's
# batch) solve one config whose cables.batch holds 4 x W cable-length triples, on a grid over the
# ranges below (around Example 2's [7.5, 10, 9.5]). scripts/sweep configs/sweeps/batch.yaml
# writes the generated configs into results/sweeps/batch/configs/ (docs/scaling.md).
output: results/sweeps/batch
repetitions: 3
timeout_s: 600
problems: [configs/example2.yaml]
sets:
  - name: weak
    ranks: [1, 2, 3]
    batch: {instances_per_worker: 4, rho1: [7.0, 8.0], rho2: [9.5, 10.5], rho3: [9.0, 10.0]}
