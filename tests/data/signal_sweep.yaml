# run_signal_test: 80 cases of 10 s, long enough (about 2.5 s on 2 cores) to be interrupted
name: signal_sweep
base: signal_sweep_base.yaml
vary:
  - {param: z_m, linspace: [0.0, 0.08, 80]}
metrics:
  - {column: rise_s, path: steps.0.rise_time_s}
