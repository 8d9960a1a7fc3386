# Stability map of the MMC attitude cascade over (Kp_in, Kp_out) at z_m = 0.05, simulated
# (response.stable: the error of a small pitch step decays) against the analytical boundary for the
# same parameters (analysis.*: the exact sampled cascade, critical Kp_out at each Kp_in; 8.72 at the
# paper's Kp_in = 0.7, MODEL.md A10 quotes 8.2 from the root locus of (61) and ~7.5 from a ramp).
# Kp_in up to 2 of the rate loop's own critical gain 3.93 (mmcsim analyze: inner_critical_gain).
#   mmcsim sweep scenarios/sweep_stability_map.yaml --jobs 2
name: stability_map
base: sweep_base_pitch_small.yaml
vary:
  - {param: Kp_in, linspace: [0.4, 2.0, 5]}
  - {param: Kp_out, linspace: [1, 16, 16]}
metrics:
  - {column: stable, path: response.stable}
  - {column: lin_stable, path: analysis.stable}
  - {column: kp_out_crit, path: analysis.kp_out_crit}
  - {column: spectral_radius, path: analysis.spectral_radius}
  - {column: decay_ratio, path: response.decay_ratio}
  - {column: err_late_deg, path: response.err_late}
  - {column: overshoot_pct, path: steps.0.overshoot_pct}
  - {column: mass_at_stop, path: steps.0.mass_at_stop}
compare:
  - {a: stable, b: lin_stable}
