# Payload study: rise time and overshoot of a 10 deg pitch step with the paper's fixed gains
# (Kp_in 0.7, Kp_out 1.4) over the mass-plane height z_m in [-0.2, 0.2] m and the pitch inertia
# I_yy in [4, 9] kg m^2 (a payload raises or lowers the masses relative to the CoG and adds inertia).
#   mmcsim sweep scenarios/sweep_payload_grid.yaml --jobs 2
name: payload_grid
base: sweep_base_pitch_step.yaml
vary:
  - {param: z_m, linspace: [-0.2, 0.2, 9]}
  - {param: I_yy, linspace: [4, 9, 6]}
metrics:
  - {column: rise_s, path: steps.0.rise_time_s}
  - {column: overshoot_pct, path: steps.0.overshoot_pct}
  - {column: settling_s, path: steps.0.settling_time_s}
  - {column: wrongway_pct, path: steps.0.undershoot_pct}
  - {column: mass_at_stop, path: steps.0.mass_at_stop}
  - {column: stable, path: response.stable}
