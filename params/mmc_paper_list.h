/* The paper's printed values (mmc_paper.h), one row each, in id order: one list generates the ids
 * (mmc_paper.h) and the table (mmc_paper.c), so they cannot drift.  Source of every number:
 * docs/MODEL.md sections 3, 6 and 6.1, which restate Haus, Orsag, Bogdan (2017) with its equation and
 * figure numbers.  Copy a value here exactly as printed.
 *
 * MMC_PAPER_ROW(ID, name, value, unit, where, what)
 *   the id is MMC_PAPER_ID, ID being name in capitals; the other fields as mmc_paper_value's.
 */
/* ---- A1: (39) = ZOH of G_mm (38) at T_s = 0.01 s, Table 1 ---- */
MMC_PAPER_ROW(EQ39_NUM_Z2, eq39_num_z2, -0.03377, "rad/(m s)", "(39)",
              "result: ZOH rate plant omega_y/u_theta, numerator coefficient of z^2")
MMC_PAPER_ROW(EQ39_NUM_Z1, eq39_num_z1, 0.06832, "rad/(m s)", "(39)",
              "result: ZOH rate plant omega_y/u_theta, numerator coefficient of z^1")
MMC_PAPER_ROW(EQ39_NUM_Z0, eq39_num_z0, -0.03379, "rad/(m s)", "(39)",
              "result: ZOH rate plant omega_y/u_theta, numerator coefficient of z^0")
MMC_PAPER_ROW(EQ39_DEN_Z3, eq39_den_z3, 1.0, "1", "(39)",
              "result: ZOH rate plant, denominator coefficient of z^3 (monic, printed as z^3)")
MMC_PAPER_ROW(EQ39_DEN_Z2, eq39_den_z2, -2.724, "1", "(39)",
              "result: ZOH rate plant, denominator coefficient of z^2")
MMC_PAPER_ROW(EQ39_DEN_Z1, eq39_den_z1, 2.473, "1", "(39)",
              "result: ZOH rate plant, denominator coefficient of z^1")
MMC_PAPER_ROW(EQ39_DEN_Z0, eq39_den_z0, -0.749, "1", "(39)",
              "result: ZOH rate plant, denominator coefficient of z^0")

/* ---- A2: Bode of (38), (38) with a PT1 servo, (48) ---- */
MMC_PAPER_ROW(CROSSOVER_MMC_RAD_S, crossover_mmc_rad_s, 2.68, "rad/s", "(49)",
              "result: crossover frequency of the MMC rate plant G_mm (38), unit gain")
MMC_PAPER_ROW(CROSSOVER_ROTOR_RAD_S, crossover_rotor_rad_s, 0.12, "rad/s", "(49)",
              "result: crossover frequency of the rotor-speed rate plant G_r (48), unit gain")
MMC_PAPER_ROW(GAIN_MARGIN_MMC_PT1, gain_margin_mmc_pt1, INFINITY, "1", "A2, Fig. 4",
              "claim: (38) with a PT1 servo in place of PT2S has an infinite gain margin (PT2S: finite)")

/* ---- A3: arm-length design, (50)-(57), section 6.1 ---- */
MMC_PAPER_ROW(KAPPA_1, kappa_1, 0.1404, "kg m", "(53)",
              "constant: lateral arms 2, 4 about the CoG, I_ma2 = I_ma4 = kappa_1 L")
MMC_PAPER_ROW(LAMBDA_3, lambda_3, 2.0159, "kg/m", "(54)",
              "constant: longitudinal arms 1, 3, I_ma1 = I_ma3 = lambda_3 L^3 + lambda_1 L")
MMC_PAPER_ROW(LAMBDA_1, lambda_1, 0.0702, "kg m", "(54)",
              "constant: longitudinal arms 1, 3, I_ma1 = I_ma3 = lambda_3 L^3 + lambda_1 L")
MMC_PAPER_ROW(A3_M_KG, a3_m_kg, 1.0, "kg", "(57)",
              "condition: moving mass of the paper's design point, (m, L) = (1 kg, 0.84 m)")
MMC_PAPER_ROW(A3_L_M, a3_L_m, 0.84, "m", "(57)",
              "condition: arm length of the paper's design point, (m, L) = (1 kg, 0.84 m)")
MMC_PAPER_ROW(MAX_ANG_ACC_RAD_S2, max_ang_acc_rad_s2, 0.93, "rad/s^2", "(57)",
              "result: maximum angular acceleration (56) at (m, L) = (1 kg, 0.84 m)")
MMC_PAPER_ROW(OPTIMAL_ARM_LENGTH_M, optimal_arm_length_m, 0.84, "m", "Fig. 5, (56)",
              "result: arm length L_e maximising (56) for m = 1 kg")

/* ---- A4: gain margin, phase margin, crossover of (38) vs omega_mm ---- */
MMC_PAPER_ROW(A4_ZETA_MM, a4_zeta_mm, 0.7, "1", "Fig. 7",
              "condition: servo damping of the omega_mm study")
MMC_PAPER_ROW(A4_I_YY_KGM2, a4_I_yy_kgm2, 6.0, "kg m^2", "Fig. 7",
              "condition: inertia at which the minimum omega_mm is read")
MMC_PAPER_ROW(A4_GAIN_MARGIN_MIN, a4_gain_margin_min, 5.0, "1", "Fig. 7",
              "condition: gain-margin limit of the omega_mm study (absolute factor)")
MMC_PAPER_ROW(A4_PHASE_MARGIN_MIN_DEG, a4_phase_margin_min_deg, 60.0, "deg", "Fig. 7",
              "condition: phase-margin limit of the omega_mm study")
MMC_PAPER_ROW(A4_OMEGA_MM_LO_RAD_S, a4_omega_mm_lo_rad_s, 1.0, "rad/s", "Fig. 7",
              "condition: lower end of the omega_mm sweep")
MMC_PAPER_ROW(A4_OMEGA_MM_HI_RAD_S, a4_omega_mm_hi_rad_s, 50.0, "rad/s", "Fig. 7",
              "condition: upper end of the omega_mm sweep")
MMC_PAPER_ROW(A4_I_YY_LO_KGM2, a4_I_yy_lo_kgm2, 2.0, "kg m^2", "Fig. 7",
              "condition: smallest inertia of the family of curves")
MMC_PAPER_ROW(A4_I_YY_HI_KGM2, a4_I_yy_hi_kgm2, 10.0, "kg m^2", "Fig. 7",
              "condition: largest inertia of the family of curves")
MMC_PAPER_ROW(OMEGA_MM_MIN_RAD_S, omega_mm_min_rad_s, 12.0, "rad/s", "Fig. 7",
              "result: omega_mm >= 12 rad/s meets both margin limits at I = 6 kg m^2")

/* ---- A5: servo speed-torque demand, (58)-(59) ---- */
MMC_PAPER_ROW(A5_STEP_M, a5_step_m, 0.25, "m", "(58)-(59), Fig. 8",
              "condition: mass-position step of the servo demand (equal to Table 1's dl)")
MMC_PAPER_ROW(SERVO_INSIDE_CURVE, servo_inside_curve, 1.0, "1", "Fig. 8",
              "claim: the demand lies inside the chosen stepper's (JVL MIS231) curve (1 = yes)")

/* ---- A7: discrete root loci of the rate loop vs z_m ---- */
MMC_PAPER_ROW(A7_Z_M_LO_M, a7_z_m_lo_m, -0.2, "m", "Figs. 10-12",
              "condition: lowest z_m of the root-locus family, z_m in [-0.2, -0.01], 0, [0.01, 0.2]")
MMC_PAPER_ROW(A7_Z_M_HI_M, a7_z_m_hi_m, 0.2, "m", "Figs. 10-12",
              "condition: highest z_m of the root-locus family")
MMC_PAPER_ROW(A7_Z_M_ABS_MIN_M, a7_z_m_abs_min_m, 0.01, "m", "Figs. 10-12",
              "condition: smallest nonzero |z_m| of the root-locus family")

/* ---- A8: rate-loop steps ---- */
MMC_PAPER_ROW(A8_RATE_KP, a8_rate_kp, 1.5, "m/(rad/s)", "Fig. 13",
              "condition: rate-loop P gain, designed for z_m = 0")
MMC_PAPER_ROW(A8_Z_M_DESIGN_M, a8_z_m_design_m, 0.0, "m", "Fig. 13",
              "condition: z_m for which the rate-loop gain was designed")
MMC_PAPER_ROW(A8_Z_M_STABLE_M, a8_z_m_stable_m, -0.2, "m", "Fig. 13",
              "result: at this z_m the rate loop with the A8 gain is stable")
MMC_PAPER_ROW(A8_Z_M_BOUNDARY_M, a8_z_m_boundary_m, 0.2, "m", "Fig. 13",
              "result: at this z_m the A8 gain sits at the stability boundary, wrong-way start")

/* ---- A9: cascade design by root locus; outer plant (61) ---- */
MMC_PAPER_ROW(DESIGN_KP_IN, design_kp_in, 0.7, "m/(rad/s)", "A9, (61)",
              "result: rate-loop P gain chosen by root locus")
MMC_PAPER_ROW(DESIGN_KP_OUT, design_kp_out, 1.4, "1/s", "A9, (61)",
              "result: angle-loop P gain chosen by root locus of (61)")
MMC_PAPER_ROW(EQ61_NUM_Z2, eq61_num_z2, -0.0002364, "s", "(61)",
              "result: outer plant theta/omega_ref with Kp_in, numerator coefficient of z^2")
MMC_PAPER_ROW(EQ61_NUM_Z1, eq61_num_z1, 0.0004782, "s", "(61)",
              "result: outer plant theta/omega_ref with Kp_in, numerator coefficient of z^1")
MMC_PAPER_ROW(EQ61_NUM_Z0, eq61_num_z0, -0.0002365, "s", "(61)",
              "result: outer plant theta/omega_ref with Kp_in, numerator coefficient of z^0")
MMC_PAPER_ROW(EQ61_DEN_Z4, eq61_den_z4, 1.0, "1", "(61)",
              "result: outer plant, denominator coefficient of z^4 (monic, printed as z^4)")
MMC_PAPER_ROW(EQ61_DEN_Z3, eq61_den_z3, -3.748, "1", "(61)",
              "result: outer plant, denominator coefficient of z^3")
MMC_PAPER_ROW(EQ61_DEN_Z2, eq61_den_z2, 5.268, "1", "(61)",
              "result: outer plant, denominator coefficient of z^2")
MMC_PAPER_ROW(EQ61_DEN_Z1, eq61_den_z1, -3.293, "1", "(61)",
              "result: outer plant, denominator coefficient of z^1")
MMC_PAPER_ROW(EQ61_DEN_Z0, eq61_den_z0, 0.7727, "1", "(61)",
              "result: outer plant, denominator coefficient of z^0")

/* ---- A10: critical outer gain ---- */
MMC_PAPER_ROW(OUTER_CRITICAL_GAIN, outer_critical_gain, 8.2, "1/s", "(61), A10",
              "result: critical Kp_out read off the root locus of (61)")
MMC_PAPER_ROW(OUTER_CRITICAL_GAIN_SIMULATION, outer_critical_gain_simulation, 7.5, "1/s", "Figs. 17, 18",
              "result: critical Kp_out (~7.5) in the nonlinear simulation with a rising gain")
MMC_PAPER_ROW(A10_RAMP_STEP, a10_ramp_step, 1.0, "1/s", "Figs. 17, 18",
              "condition: Kp_out rises by this much per ramp period")
MMC_PAPER_ROW(A10_RAMP_PERIOD_S, a10_ramp_period_s, 10.0, "s", "Figs. 17, 18",
              "condition: time between two gain increments of the ramp")

/* ---- A11: free-flight steps ---- */
MMC_PAPER_ROW(CASCADE_RISE_S_SIMULATION, cascade_rise_s_simulation, 1.0, "s", "Figs. 15, 16",
              "result: rise time (~1 s) of the roll and pitch steps in the nonlinear simulation")

/* ---- A12, A13: identification on the testbed ---- */
MMC_PAPER_ROW(IDENTIFIED_I_XX_KGM2, identified_I_xx_kgm2, 6.8, "kg m^2", "A12, (62)",
              "result: identified roll inertia about the CoG, masses at mid-arm (Nelder-Mead fit)")
MMC_PAPER_ROW(IDENTIFIED_I_YY_KGM2, identified_I_yy_kgm2, 6.5, "kg m^2", "A12, (62)",
              "result: identified pitch inertia about the CoG, masses at mid-arm (Nelder-Mead fit)")
MMC_PAPER_ROW(IDENTIFIED_OMEGA_MM_RAD_S, identified_omega_mm_rad_s, 17.0, "rad/s", "A13, (29)",
              "result: identified natural frequency of the mass servo (PT2S fit)")
MMC_PAPER_ROW(IDENTIFIED_ZETA_MM, identified_zeta_mm, 0.85, "1", "A13, (29)",
              "result: identified damping of the mass servo (PT2S fit)")
