# scripts/valgrind.sh: two short cases in two threads
name: valgrind_sweep
base: valgrind_sweep_base.yaml
vary:
  - {param: z_m, values: [0.0, 0.1]}
metrics:
  - {column: rise_s, path: steps.0.rise_time_s}
