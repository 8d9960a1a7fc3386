# Monte Carlo robustness of the paper's fixed gains to an unknown payload: z_m uniform on
# [-0.15, 0.15] m, I_yy normal (6.5, 0.8) kg m^2, 64 draws, seed 2017; the same seed gives the same
# rows in the same order whatever --jobs or --shard.
#   mmcsim sweep scenarios/sweep_payload_mc.yaml --jobs 2
name: payload_mc
base: sweep_base_pitch_step.yaml
seed: 2017
samples: 64
vary:
  - {param: z_m, uniform: [-0.15, 0.15]}
  - {param: I_yy, normal: [6.5, 0.8]}
metrics:
  - {column: rise_s, path: steps.0.rise_time_s}
  - {column: overshoot_pct, path: steps.0.overshoot_pct}
  - {column: settling_s, path: steps.0.settling_time_s}
  - {column: wrongway_pct, path: steps.0.undershoot_pct}
  - {column: stable, path: response.stable}
