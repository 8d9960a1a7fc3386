#include "report_figs.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "mmc_fs.h"
#include "mmc_outdir.h"
#include "mmc_png.h"
#include "mmc_time.h"

/* Data files, relative to the report folder (report.c writes them there). */
#define AN "data/analyze/"
#define FLIGHT "data/flight_steps/log.csv"

/* The data ranges of a twin-axis plot, for REPORT_GP_ALIGN_ZERO (report_figs.h): reset, then the
 * range of each curve (a using expression) added to its axis' (ax "1" left, "2" right). */
#define SPAN_RESET "set autoscale y\nset autoscale y2\ny1lo = 0; y1hi = 0; y2lo = 0; y2hi = 0\n"
#define SPAN(ax, expr)                                                                               \
  "stats f using " expr " name 'S' nooutput\n"                                                       \
  "y" ax "lo = S_min < y" ax "lo ? S_min : y" ax "lo; y" ax "hi = S_max > y" ax "hi ? S_max : y" ax \
  "hi\n"

/* Unit circle of the z-plane, for the discrete root loci. */
#define UNIT_CIRCLE "set object 1 circle at 0,0 size 1 fc rgb 'gray40' lw 1 dt 2 front\n"

static const report_fig k_figs[] = {
    {"fig4", "Fig. 4",
     "Bode plots of the rate plants: MMC with the PT2S servo (38), MMC with a PT1 servo, classic rotor-speed "
     "control (48); continuous (solid) and ZOH at T_s (dashed)",
     "mmcsim analyze --plot-data (A2)", AN "fig4_bode.csv", 900, 700,
     "set multiplot layout 2,1 title 'Bode of omega_y / u (unit gain)'\n"
     "set logscale x\nset format x '10^{%L}'\n"
     "set ylabel 'magnitude [dB]'\nset key top right\n"
     "plot f using 'w_rad_s':'mmc_db' w l lw 2 lc 1 t 'MMC, PT2S servo (38)', "
     "f using 'w_rad_s':'mmc_pt1_db' w l lw 2 lc 2 t 'MMC, PT1 servo', "
     "f using 'w_rad_s':'rotor_db' w l lw 2 lc 3 t 'rotor speed (48)', "
     "f using 'w_rad_s':'mmc_zoh_db' w l dt 2 lc 1 t 'MMC, ZOH', "
     "0 w l lc rgb 'black' dt 3 notitle\n"
     "set xlabel 'frequency [rad/s]'\nset ylabel 'phase [deg]'\nset key bottom left\n"
     "plot f using 'w_rad_s':'mmc_deg' w l lw 2 lc 1 t 'MMC, PT2S', "
     "f using 'w_rad_s':'mmc_pt1_deg' w l lw 2 lc 2 t 'MMC, PT1', "
     "f using 'w_rad_s':'rotor_deg' w l lw 2 lc 3 t 'rotor', "
     "f using 'w_rad_s':'mmc_zoh_deg' w l dt 2 lc 1 t 'MMC, ZOH', "
     "-180 w l lc rgb 'black' dt 3 notitle\n"
     "unset multiplot\n"},
    {"fig5", "Fig. 5",
     "Maximum angular acceleration (56) over moving mass m and arm length L, I_b,yy solved from (57), "
     "with the chosen point (m, L) of the parameter set",
     "mmcsim analyze --plot-data (A3)", AN "fig5_surface.csv", 800, 600,
     "set title 'maximum angular acceleration [rad/s^2]'\n"
     "set xlabel 'arm length L [m]'\nset ylabel 'moving mass m [kg]'\nset cblabel 'max. angular acceleration [rad/s^2]'\n"
     "set palette rgbformulae 33,13,10\nunset key\nset autoscale xfix\nset autoscale yfix\n"
     "set label 1 sprintf('chosen: m = %g kg, L = %g m', m_kg, L_m) at L_m, m_kg offset 2,0 front\n"
     "plot f using 'L_m':'m_kg':'max_ang_acc_rad_s2' with image notitle, "
     "'+' using (L_m):(m_kg) every ::0::0 w p pt 6 ps 3 lw 3 lc rgb 'black' notitle\n"},
    {"fig7", "Fig. 7",
     "Gain margin, phase margin and crossover of (38) vs the servo's natural frequency omega_mm (zeta 0.7, z_m = 0) "
     "for several I_yy, with the limits GM 5 and PM 60 deg",
     "mmcsim analyze --plot-data (A4)", AN "fig7_sweep.csv", 900, 900,
     "set multiplot layout 3,1 title 'margins and crossover vs omega_{mm} (z_m = 0, zeta_{mm} = 0.7)'\n"
     REPORT_GP_KEY_RIGHT(10, 24) "Is = '2 4 6 8 10'\n"
     "set ylabel 'gain margin [dB]'\n"
     "plot for [I in Is] f using 'omega_mm_rad_s':(($1 == 0 && $2 == I + 0) ? $5 : NaN) w l lw 2 "
     "t sprintf('I = %s kg m^2', I), 20*log10(5) w l dt 2 lc rgb 'black' t 'GM = 5'\n"
     "set ylabel 'phase margin [deg]'\n"
     "plot for [I in Is] f using 'omega_mm_rad_s':(($1 == 0 && $2 == I + 0) ? $6 : NaN) w l lw 2 "
     "t sprintf('I = %s kg m^2', I), 60 w l dt 2 lc rgb 'black' t 'PM = 60 deg'\n"
     "set ylabel 'crossover [rad/s]'\nset xlabel 'omega_{mm} [rad/s]'\n"
     "plot for [I in Is] f using 'omega_mm_rad_s':(($1 == 0 && $2 == I + 0) ? $7 : NaN) w l lw 2 "
     "t sprintf('I = %s kg m^2', I)\n"
     "unset multiplot\n"},
    {"fig8", "Fig. 8", "Servo speed-torque demand of a 0.25 m mass step through the PT2S (58)-(59), inside the stepper's curve",
     "mmcsim analyze --plot-data (A5)", AN "fig8_speed_torque.csv", 800, 600,
     "set title 'servo demand of a 0.25 m step'\n"
     "set xlabel 'pinion speed [rad/s]'\nset ylabel 'torque [N m]'\n" REPORT_GP_KEY_BELOW(4, 5)
     "plot f using 'speed_rad_s':'torque_nm' w l lw 2 t 'demand: torque m a r vs speed v / r', "
     "f using 'speed_rad_s':'curve_torque_nm_at_speed' w l lw 2 dt 2 t 'stepper speed-torque curve'\n"},
    {"fig9", "Fig. 9", "Sensitivity |S_z| (60) of G_mm to z_m, for z_m = +-0.05, +-0.1, +-0.2 m",
     "mmcsim analyze --plot-data (A6)", AN "fig9_sensitivity.csv", 800, 600,
     "set title 'sensitivity of G_{mm} to z_m'\n"
     "set logscale x\nset format x '10^{%L}'\nset xlabel 'frequency [rad/s]'\nset ylabel '|S_z| [dB]'\n"
     "set key bottom right\n"
     "plot f using 1:2 w l lw 2 t 'z_m = -0.2 m', f using 1:3 w l lw 2 t 'z_m = -0.1 m', "
     "f using 1:4 w l lw 2 t 'z_m = -0.05 m', f using 1:5 w l lw 2 dt 2 t 'z_m = +0.05 m', "
     "f using 1:6 w l lw 2 dt 2 t 'z_m = +0.1 m', f using 1:7 w l lw 2 dt 2 t 'z_m = +0.2 m'\n"},
    {"fig10_12", "Figs. 10-12",
     "Discrete root loci of the rate loop (ZOH of (38), P gain 0 to the critical region) for z_m < 0, z_m = 0, z_m > 0; "
     "unit circle dashed",
     "mmcsim analyze --plot-data (A7)", AN "fig10_12_root_loci.csv", 1350, 500,
     "set multiplot layout 1,3 title 'rate-loop root loci in the z-plane'\n"
     "set size ratio -1\nset xrange [-1.5:1.5]\nset yrange [-1.5:1.5]\n" UNIT_CIRCLE
     "set xlabel 'Re z'\nset ylabel 'Im z'\nset cblabel 'z_m [m]'\nset palette rgbformulae 22,13,-31\n"
     "set title 'z_m < 0'\nset cbrange [-0.2:0]\n"
     "plot f using 5:(strcol(1) eq 'rate' && $2 < 0 ? $6 : NaN):2 w p pt 7 ps 0.3 lc palette notitle\n"
     "set xrange [0.4:1.4]\nset yrange [-0.5:0.5]\n"
     "set title 'z_m = 0 (zoom)'\n"
     "plot f using 5:(strcol(1) eq 'rate' && $2 == 0 ? $6 : NaN) w p pt 7 ps 0.3 lc 1 notitle\n"
     "set title 'z_m > 0 (zoom)'\n"
     "set cbrange [0:0.2]\nplot f using 5:(strcol(1) eq 'rate' && $2 > 0 ? $6 : NaN):2 w p pt 7 ps 0.3 lc palette notitle\n"
     "unset multiplot\n"},
    {"fig13", "Fig. 13", "Rate-loop steps with the P gain 1.5 designed for z_m = 0, run at z_m = -0.2, 0, +0.2 m",
     "mmcsim analyze --plot-data (A8)", AN "fig13_rate_steps.csv", 800, 600,
     "set title 'rate-loop unit steps, Kp = 1.5'\n"
     "set xlabel 'time [s]'\nset ylabel 'omega_y / reference'\nset key bottom right\n"
     "plot f using 1:2 w l lw 2 t 'z_m = -0.2 m', f using 1:3 w l lw 2 t 'z_m = 0', "
     "f using 1:4 w l lw 2 t 'z_m = +0.2 m', 1 w l dt 2 lc rgb 'black' notitle\n"},
    {"fig13_sim", "Fig. 13, simulated",
     "Rate-loop steps (angle loop open, P gain 1.5 on the pitch rate) on the nonlinear simulation (solid) against "
     "the ZOH of (38) (dashed), z_m = -0.2, 0, +0.2 m",
     "a rate-steps experiment, scenarios/rate_steps_zm.yaml", "data/rate_steps_zm/rate_steps.csv", 900, 600,
     "set title 'rate-loop steps on the simulation, Kp = 1.5'\n"
     "set xlabel 'time [s]'\nset ylabel 'omega_y / reference'\nset key bottom right\nset xrange [0:5]\n"
     "zs = '-0.2 0 0.2'\n"
     "plot for [i=1:3] f using 't_s':(abs($1 - (word(zs, i) + 0)) < 1e-9 ? column('rate_sim_norm') : NaN) "
     "w l lw 2 lc i t sprintf('z_m = %s m, MuJoCo', word(zs, i)), "
     "for [i=1:3] f using 't_s':(abs($1 - (word(zs, i) + 0)) < 1e-9 ? column('rate_ana_norm') : NaN) "
     "w l lw 1 dt 2 lc i t sprintf('z_m = %s m, ZOH of (38)', word(zs, i)), "
     "1 w l dt 3 lc rgb 'black' notitle\n"},
    {"fig14", "Fig. 14",
     "Design root loci at the parameter set's z_m: inner (rate) loop, and the outer (angle) loop (61) with Kp_in",
     "mmcsim analyze --plot-data (A9)", AN "fig14_root_loci_design.csv", 1100, 550,
     "set multiplot layout 1,2 title sprintf('design root loci (z_m = %g m), zoom on z = 1', z_m)\n"
     "set size ratio -1\nset xrange [0.3:1.5]\nset yrange [-0.6:0.6]\n" UNIT_CIRCLE
     "set xlabel 'Re z'\nset ylabel 'Im z'\n"
     "set title 'inner loop: ZOH of (38), gain Kp_{in}'\n"
     "plot f using 5:(strcol(1) eq 'inner' ? $6 : NaN) w p pt 7 ps 0.3 lc 1 notitle\n"
     "set title sprintf('outer loop (61), Kp_{in} = %g, gain Kp_{out}', Kp_in)\n"
     "plot f using 5:(strcol(1) eq 'outer' ? $6 : NaN) w p pt 7 ps 0.3 lc 2 notitle\n"
     "unset multiplot\n"},
    {"fig15", "Fig. 15",
     "Free flight (scenarios/flight_steps.yaml): roll angle and reference, and the roll masses' positions y2, y4",
     "mmcsim run scenarios/flight_steps.yaml", FLIGHT, 900, 600,
     "set title sprintf('roll steps in free flight (Kp_{in} = %g, Kp_{out} = %g)', Kp_in, Kp_out)\n"
     "set xlabel 'time [s]'\nset ylabel 'angle [deg]'\nset y2label 'mass position [cm]'\n"
     "set ytics nomirror\nset y2tics\n" REPORT_GP_KEY_BELOW(2, 7) SPAN_RESET SPAN("1", "'roll_ref_deg'")
     SPAN("1", "'roll_deg'") SPAN("1", "'pitch_deg'") SPAN("2", "(100*column('mass4_m'))")
     SPAN("2", "(100*column('mass2_m'))") REPORT_GP_ALIGN_ZERO
     "plot f using 't_s':'roll_ref_deg' w l lw 2 dt 2 lc rgb 'black' t 'roll reference', "
     "f using 't_s':'roll_deg' w l lw 2 lc 1 t 'roll', "
     "f using 't_s':'pitch_deg' w l lw 1 lc 3 t 'pitch (other axis)', "
     "f using 't_s':(100*column('mass4_m')) axes x1y2 w l lw 5 lc rgb '#f0c080' t 'mass y_4 (right axis)', "
     "f using 't_s':(100*column('mass2_m')) axes x1y2 w l lw 1 lc 2 t 'mass y_2 (right axis)'\n"},
    {"fig16", "Fig. 16",
     "Free flight (scenarios/flight_steps.yaml): pitch angle and reference, and the pitch masses' positions x1, x3",
     "mmcsim run scenarios/flight_steps.yaml", FLIGHT, 900, 600,
     "set title sprintf('pitch steps in free flight (Kp_{in} = %g, Kp_{out} = %g)', Kp_in, Kp_out)\n"
     "set xlabel 'time [s]'\nset ylabel 'angle [deg]'\nset y2label 'mass position [cm]'\n"
     "set ytics nomirror\nset y2tics\n" REPORT_GP_KEY_BELOW(2, 7) SPAN_RESET SPAN("1", "'pitch_ref_deg'")
     SPAN("1", "'pitch_deg'") SPAN("1", "'roll_deg'") SPAN("2", "(100*column('mass3_m'))")
     SPAN("2", "(100*column('mass1_m'))") REPORT_GP_ALIGN_ZERO
     "plot f using 't_s':'pitch_ref_deg' w l lw 2 dt 2 lc rgb 'black' t 'pitch reference', "
     "f using 't_s':'pitch_deg' w l lw 2 lc 1 t 'pitch', "
     "f using 't_s':'roll_deg' w l lw 1 lc 3 t 'roll (other axis)', "
     "f using 't_s':(100*column('mass3_m')) axes x1y2 w l lw 5 lc rgb '#f0c080' t 'mass x_3 (right axis)', "
     "f using 't_s':(100*column('mass1_m')) axes x1y2 w l lw 1 lc 2 t 'mass x_1 (right axis)'\n"},
    {"fig17_18", "Figs. 17-18",
     "Gain ramp on the simulation: the outer gain Kp_out rises step by step until the angle oscillates and the "
     "masses reach their stops; angle, reference and gain (Fig. 17), mass positions (Fig. 18)",
     "a gain-ramp experiment, scenarios/gain_ramp.yaml (kind gain_ramp)", "data/gain_ramp/gain_ramp.csv",
     900, 800,
     "set multiplot layout 2,1 title 'outer-gain ramp on the nonlinear simulation (pitch)'\n"
     "set xlabel 'time [s]'\nset ylabel 'angle [deg]'\nset y2label 'Kp_{out} [1/s]'\nset ytics nomirror\nset y2tics\n"
     REPORT_GP_KEY_BELOW(4, 5) "set lmargin 10\nset rmargin 10\n" SPAN_RESET SPAN("1", "'ref_deg'") SPAN("1", "'angle_deg'") SPAN("2", "'Kp_out'")
     REPORT_GP_ALIGN_ZERO
     "plot f using 't_s':'ref_deg' w l dt 2 lc rgb 'black' t 'reference', f using 't_s':'angle_deg' w l lw 1.5 lc 1 "
     "t 'angle', f using 't_s':'Kp_out' axes x1y2 w l lw 2 lc 7 t 'Kp_{out} (right axis)'\n"
     "unset y2label\nunset y2tics\nset ytics mirror\nset autoscale y\nset ylabel 'mass position [m]'\n"
     "plot f using 't_s':'mass_a_m' w l lw 1.5 lc 2 t 'mass x_1', f using 't_s':'mass_b_m' w l lw 1 dt 2 lc 4 "
     "t 'mass x_3', dl_m w l dt 3 lc rgb 'black' t 'stops +-dl', -dl_m w l dt 3 lc rgb 'black' notitle\n"
     "unset multiplot\n"},
    {"fig20", "Fig. 20",
     "Identification of I_xx (roll) and I_yy (pitch), A12: the masses held at full displacement, the vehicle "
     "released from level on the gimbal; the measured angle of every run (points, seeded attitude noise), the "
     "double integrator (62) fitted by Nelder-Mead (lines) and the bias model's exact linear response with the "
     "model's own moment, pendulum stiffness and friction (dashed); below, what the fit leaves: measured minus "
     "fit (points) and bias model minus fit (lines), the systematic part the bias model explains",
     "the identification scenario scenarios/identify_inertia.yaml (kind identify_inertia)",
     "data/identify_inertia/fit.csv", 900, 1100,
     "deg = 180 / pi\n"
     "set multiplot layout 3,1 title 'identification of the moments of inertia (62)'\n"
     "set xlabel 'time after the release [s]'\nset ylabel 'angle [deg]'\n" REPORT_GP_KEY_BELOW(2, 6) "set lmargin 10\n"
     "do for [a=0:1] {\n"
     "  set title (a == 0 ? 'roll: I_{xx}' : 'pitch: I_{yy}')\n"
     "  plot f using (column('axis') == a ? column('t_s') : 1/0):(deg*column('theta_meas_rad')) w p pt 7 ps 0.4 "
     "lc 1 t 'measured (every run, sign-corrected)', "
     "for [k=1:16] f using (column('axis') == a && column('run') == k ? column('t_s') : 1/0):"
     "(deg*column('theta_fit_rad')) w l lw 1.5 lc 2 t (k == 1 ? 'fit (62), per run' : ''), "
     "for [k=1:2] f using (column('axis') == a && column('run') == k ? column('t_s') : 1/0):"
     "(deg*column('theta_bias_model_rad')) w l lw 2 dt 2 lc rgb 'black' t (k == 1 ? 'bias model' : '')\n"
     "}\n"
     "set title 'what the fit leaves (run 1 of each axis)'\nset ylabel 'angle - fit (62) [mdeg]'\n"
     "plot f using (column('run') == 1 && column('axis') == 0 ? column('t_s') : 1/0):"
     "(1000*deg*(column('theta_meas_rad') - column('theta_fit_rad'))) w p pt 7 ps 0.4 lc 1 t 'roll, measured', "
     "f using (column('run') == 1 && column('axis') == 0 ? column('t_s') : 1/0):"
     "(1000*deg*(column('theta_bias_model_rad') - column('theta_fit_rad'))) w l lw 2 lc 1 t 'roll, bias model', "
     "f using (column('run') == 1 && column('axis') == 1 ? column('t_s') : 1/0):"
     "(1000*deg*(column('theta_meas_rad') - column('theta_fit_rad'))) w p pt 5 ps 0.4 lc 7 t 'pitch, measured', "
     "f using (column('run') == 1 && column('axis') == 1 ? column('t_s') : 1/0):"
     "(1000*deg*(column('theta_bias_model_rad') - column('theta_fit_rad'))) w l lw 2 lc 7 t 'pitch, bias model', "
     "0 w l lc rgb 'black' dt 3 notitle\n"
     "unset multiplot\n"},
    {"fig21", "Fig. 21",
     "Identification of the mass servo, A13: a step of the reference of each mass with the vehicle held; the "
     "measured position (points), the PT2S (29) fitted by Nelder-Mead (lines) and the PT2S with the configured "
     "omega_mm, zeta_mm (dashed)",
     "the identification scenario scenarios/identify_servo.yaml (kind identify_servo)",
     "data/identify_servo/fit.csv", 900, 600,
     "set title 'identification of the mass servo, PT2S (29)'\n"
     "set xlabel 'time after the step [s]'\nset ylabel 'mass displacement [cm]'\nset key bottom right\n"
     "plot for [j=1:4] f using (column('mass') == j ? column('t_s') : 1/0):(100*column('x_meas_m')) every 10 "
     "w p pt 7 ps 0.5 lc j t sprintf('mass %d, measured', j), "
     "for [j=1:4] f using (column('mass') == j ? column('t_s') : 1/0):(100*column('x_fit_m')) w l lw 1.5 lc j "
     "t sprintf('mass %d, fit (29)', j), "
     "f using (column('mass') == 1 ? column('t_s') : 1/0):(100*column('x_config_m')) w l lw 2 dt 2 "
     "lc rgb 'black' t 'configured omega_{mm}, zeta_{mm}'\n"},
    {"fig22_23", "Figs. 22-23",
     "Gimbal testbed (scenarios/gimbal_steps.yaml): roll (Fig. 22) and pitch (Fig. 23) steps with the PI-P cascade, "
     "rate low-pass, hinge friction, CoG offset and noisy sensors; references and mass positions",
     "the gimbal scenario scenarios/gimbal_steps.yaml", "data/gimbal_steps/log.csv", 900, 900,
     "set multiplot layout 2,1 title 'steps on the gimbal testbed'\n"
     "set xlabel 'time [s]'\nset ylabel 'angle [deg]'\nset y2label 'mass position [cm]'\n"
     "set ytics nomirror\nset y2tics\n" REPORT_GP_KEY_BELOW(4, 5) "set lmargin 10\nset rmargin 10\n"
     "set title 'roll'\n" SPAN_RESET SPAN("1", "'roll_ref_deg'") SPAN("1", "'roll_deg'")
     SPAN("2", "(100*column('mass2_m'))") REPORT_GP_ALIGN_ZERO
     "plot f using 't_s':'roll_ref_deg' w l lw 2 dt 2 lc rgb 'black' t 'roll reference', "
     "f using 't_s':'roll_deg' w l lw 1.5 lc 1 t 'roll', "
     "f using 't_s':(100*column('mass2_m')) axes x1y2 w l lw 1 lc 2 t 'mass y_2 (right axis)'\n"
     "set title 'pitch'\n" SPAN_RESET SPAN("1", "'pitch_ref_deg'") SPAN("1", "'pitch_deg'")
     SPAN("2", "(100*column('mass1_m'))") REPORT_GP_ALIGN_ZERO
     "plot f using 't_s':'pitch_ref_deg' w l lw 2 dt 2 lc rgb 'black' t 'pitch reference', "
     "f using 't_s':'pitch_deg' w l lw 1.5 lc 1 t 'pitch', "
     "f using 't_s':(100*column('mass1_m')) axes x1y2 w l lw 1 lc 2 t 'mass x_1 (right axis)'\n"
     "unset multiplot\n"},
    {"compare_actuators", "Actuators compared",
     "Beyond the paper: the mass path and the classic rotor path, each tuned for phase margin 60 deg and gain margin "
     "2 (rate gain, then angle gain, the largest that meet both), against the engine lag T_r: closed-loop bandwidth "
     "and the angle step's rise time; the rotors are the faster left of the crossing",
     "mmcsim analyze --plot-data (E2)", AN "compare_actuators.csv", 900, 800,
     "set multiplot layout 2,1 title 'each path tuned for PM 60 deg, GM 2'\n"
     "set xlabel 'engine time constant T_r [s]'\nset key top right\n"
     "stats f using 'cross_bandwidth_T_r_s' name 'CB' nooutput\n"
     "stats f using 'cross_rise_T_r_s' name 'CR' nooutput\n"
     "set ylabel 'closed-loop bandwidth [rad/s]'\n"
     "set arrow 1 from CB_mean, graph 0 to CB_mean, graph 1 nohead dt 3 lc rgb 'black'\n"
     "plot f using 'T_r_s':'rotor_bandwidth_rad_s' w lp lw 2 pt 7 lc 3 t 'rotor speeds', "
     "f using 'T_r_s':'mmc_bandwidth_rad_s' w l lw 2 lc 1 t 'moving masses'\n"
     "unset arrow 1\n"
     "set ylabel 'rise time 10-90 % [s]'\nset key top left\n"
     "set arrow 2 from CR_mean, graph 0 to CR_mean, graph 1 nohead dt 3 lc rgb 'black'\n"
     "plot f using 'T_r_s':'rotor_rise_s' w lp lw 2 pt 7 lc 3 t 'rotor speeds', "
     "f using 'T_r_s':'mmc_rise_s' w l lw 2 lc 1 t 'moving masses'\n"
     "unset multiplot\n"},
    {"bode_sim", "Bode, simulated vs analytical",
     "Frequency response of the pitch plant measured on the nonlinear simulation (sinusoids of the mass reference "
     "in hover, DFT over whole periods) and from the MuJoCo linearisation, against the analytical (38)",
     "a frequency-response experiment, scenarios/crossover_mmc.yaml",
     "data/crossover_mmc/frequency_response.csv", 900, 700,
     "a = '" AN "fig4_bode.csv'\n"
     "set multiplot layout 2,1 title 'Simulated vs analytical frequency response, omega_y / u (pitch, MMC)'\n"
     "set logscale x\nset format x '10^{%L}'\nset xrange [0.1:100]\n"
     "set ylabel 'magnitude [dB]'\nset key top right\n"
     "plot a using 'w_rad_s':'mmc_db' w l lw 2 lc 1 t 'analytical (38)', "
     "f using 'w_rad_s':(20*log10(column('mag_sim'))) w p pt 7 ps 1.5 lc 2 t 'simulated (MuJoCo)', "
     "f using 'w_rad_s':(20*log10(column('mag_lin'))) w p pt 6 ps 2.2 lw 2 lc 3 t 'linearised (mjd_transitionFD)' noenhanced, "
     "0 w l lc rgb 'black' dt 3 notitle\n"
     "set xlabel 'frequency [rad/s]'\nset ylabel 'phase [deg]'\nset key bottom left\n"
     "plot a using 'w_rad_s':'mmc_deg' w l lw 2 lc 1 t 'analytical (38)', "
     "f using 'w_rad_s':'phase_sim_deg' w p pt 7 ps 1.5 lc 2 t 'simulated'\n"
     "unset multiplot\n"},
    {"hybrid", "Hybrid control",
     "Hybrid attitude control (controller: hybrid), scenarios/hybrid_offset_payload.yaml: a 5 kg payload 0.12 m "
     "forward of the CoG picked up at 10 s, a moment beyond the masses' reach; pitch, the pitch masses' mean and "
     "the rotor differential (Omega_3 - Omega_1) / 2 that takes the moment over (the masses alone: the compare "
     "table of the run, and the quantity table)",
     "mmcsim run scenarios/hybrid_offset_payload.yaml", "data/hybrid_offset_payload/log.csv", 900, 600,
     "set title 'hybrid: masses for the fast part, rotors for the steady part'\n"
     "set xlabel 'time [s]'\nset ylabel 'pitch [deg], rotor differential [rad/s]'\nset y2label 'mass position [cm]'\n"
     "set ytics nomirror\nset y2tics\n" REPORT_GP_KEY_BELOW(4, 5) SPAN_RESET SPAN("1", "'pitch_deg'")
     SPAN("1", "((column('omega3_rad_s') - column('omega1_rad_s')) / 2)")
     SPAN("2", "(50*(column('mass1_m') + column('mass3_m')))") REPORT_GP_ALIGN_ZERO
     "plot f using 't_s':'pitch_deg' w l lw 2 lc 1 t 'pitch', "
     "f using 't_s':((column('omega3_rad_s') - column('omega1_rad_s')) / 2) w l lw 2 lc 3 t 'rotor differential', "
     "f using 't_s':(50*(column('mass1_m') + column('mass3_m'))) axes x1y2 w l lw 2 lc 2 t 'pitch masses (right axis)'\n"},
    {"adaptive", "Adaptive gains",
     "Adaptive gains (controller: adaptive), scenarios/adaptive_pickup.yaml: 10 kg picked up 0.6 m below the CoG at "
     "5 s, beyond the fixed rate loop's critical gain; pitch and its reference, the pitch masses (the fixed gains: "
     "the compare table of the run, and the quantity table)",
     "mmcsim run scenarios/adaptive_pickup.yaml", "data/adaptive_pickup/log.csv", 900, 600,
     "set title 'adaptive Kp_{in} after a payload pickup'\n"
     "set xlabel 'time [s]'\nset ylabel 'angle [deg]'\nset y2label 'mass position [cm]'\n"
     "set ytics nomirror\nset y2tics\n" REPORT_GP_KEY_BELOW(4, 5) SPAN_RESET SPAN("1", "'pitch_ref_deg'")
     SPAN("1", "'pitch_deg'") SPAN("2", "(100*column('mass1_m'))") REPORT_GP_ALIGN_ZERO
     "plot f using 't_s':'pitch_ref_deg' w l lw 2 dt 2 lc rgb 'black' t 'pitch reference', "
     "f using 't_s':'pitch_deg' w l lw 2 lc 1 t 'pitch', "
     "f using 't_s':(100*column('mass1_m')) axes x1y2 w l lw 1 lc 2 t 'mass x_1 (right axis)'\n"},
    {"convergence", "Convergence",
     "Convergence of the simulation on the analysis: relative error of the simulated MMC crossover and critical "
     "outer gain against RK4 at the smallest step, over the physics step, for MuJoCo's Euler and RK4 integrators; "
     "slopes 1 and 4 for comparison",
     "a convergence experiment, scenarios/convergence.yaml (kind convergence)", "data/convergence/convergence.csv",
     900, 600,
     "set title 'error against the physics step (reference: RK4 at the smallest step)'\n"
     "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\n"
     "set xlabel 'physics step [s]'\nset ylabel '|relative error|'\nset key bottom right\n"
     "e(x) = abs(x) > 0 ? abs(x) : NaN\n"
     "plot f using (strcol('integrator') eq 'euler' ? column('timestep_s') : NaN):(e(column('err_crossover'))) "
     "w lp pt 7 lw 2 lc 1 t 'crossover, Euler', "
     "f using (strcol('integrator') eq 'euler' ? column('timestep_s') : NaN):(e(column('err_critical_gain'))) "
     "w lp pt 5 lw 2 lc 2 t 'critical gain, Euler', "
     "f using (strcol('integrator') eq 'rk4' ? column('timestep_s') : NaN):(e(column('err_crossover'))) "
     "w lp pt 6 lw 2 lc 3 t 'crossover, RK4', "
     "f using (strcol('integrator') eq 'rk4' ? column('timestep_s') : NaN):(e(column('err_critical_gain'))) "
     "w lp pt 4 lw 2 lc 4 t 'critical gain, RK4', "
     "0.4*x w l dt 2 lc rgb 'black' t 'slope 1', 50*x**4 w l dt 3 lc rgb 'black' t 'slope 4'\n"},
    {"gazebo_steps", "Table 1 and the Gazebo set",
     "A 1 deg pitch step of Table 1 (scenarios/pitch_step_table1.yaml), of the authors' released Gazebo simulator's "
     "set (pitch_step_gazebo.yaml, its own gains on its servo) and of "
     "the Gazebo vehicle and servo under Table 1's gains (pitch_step_gazebo_t1gains.yaml): flown (solid) and the exact "
     "sampled-data analysis of the same loops (dashed); the pitch change from the step",
     "mmcsim analyze --gazebo --plot-data (G1)", AN "gazebo_steps.csv", 900, 600,
     "set title 'pitch step of 1 deg: Table 1 against the Gazebo set'\n"
     "set xlabel 'time from the step [s]'\nset ylabel 'pitch change [deg]'\nset key bottom right\n"
     "set xrange [0:10]\nset yrange [-0.5:1.5]\n"
     "plot f using 't_s':'table1_sim_deg' w l lw 2 lc 1 t 'Table 1, flown', "
     "f using 't_s':'table1_ana_deg' w l lw 2 dt 2 lc 1 t 'Table 1, analysis', "
     "f using 't_s':'gazebo_t1gains_sim_deg' w l lw 2 lc 3 t 'Gazebo vehicle, Table 1 gains, flown', "
     "f using 't_s':'gazebo_t1gains_ana_deg' w l lw 2 dt 2 lc 3 t 'Gazebo vehicle, Table 1 gains, analysis', "
     "f using 't_s':'gazebo_sim_deg' w l lw 2 lc 2 t 'Gazebo set as released, flown', "
     "f using 't_s':'gazebo_ana_deg' w l lw 2 dt 2 lc 2 t 'Gazebo set as released, analysis', "
     "1 w l lc rgb 'black' dt 3 notitle\n"},
    /* the section "Engine dynamics" (report_html.c: write_engine) */
    {"engine_margins", "Engine dynamics: margins",
     "The loops through the rotors against the engine time constant T_r (mmcsim analyze, E1: sampled at T_s, the "
     "near-hover plants with T_r and the dead time T_dead): phase and gain margins of the classic pitch rate and angle "
     "loops, the climb-rate and height loops, the yaw-rate and yaw loops, at the nominal gains; the mass loop (38) "
     "beside them, the same at every T_r",
     "mmcsim analyze --plot-data (E1)", AN "engine_lag.csv", 900, 900,
     "set multiplot layout 2,1 title 'margins against the engine lag (nominal gains)'\n"
     "set xlabel 'engine time constant T_r [s]'\nset key outside right top\nset lmargin 10\n"
     "set ylabel 'phase margin [deg]'\n"
     "plot f using 'T_r_s':'rotor_rate_pm_deg' w l lw 2 lc 3 t 'pitch rate, rotors', "
     "f using 'T_r_s':'rotor_angle_pm_deg' w l lw 2 dt 2 lc 3 t 'pitch angle, rotors', "
     "f using 'T_r_s':'climb_rate_pm_deg' w l lw 2 lc 4 t 'climb rate', "
     "f using 'T_r_s':'height_pm_deg' w l lw 2 dt 2 lc 4 t 'height', "
     "f using 'T_r_s':'yaw_rate_pm_deg' w l lw 2 lc 7 t 'yaw rate', "
     "f using 'T_r_s':'yaw_pm_deg' w l lw 2 dt 2 lc 7 t 'yaw', "
     "f using 'T_r_s':'mmc_rate_pm_deg' w l lw 3 lc 1 t 'pitch rate, masses', "
     "f using 'T_r_s':'mmc_angle_pm_deg' w l lw 3 dt 2 lc 1 t 'pitch angle, masses'\n"
     "set ylabel 'gain margin'\nset logscale y\n"
     "plot f using 'T_r_s':'rotor_rate_gm' w l lw 2 lc 3 t 'pitch rate, rotors', "
     "f using 'T_r_s':'rotor_angle_gm' w l lw 2 dt 2 lc 3 t 'pitch angle, rotors', "
     "f using 'T_r_s':'climb_rate_gm' w l lw 2 lc 4 t 'climb rate', "
     "f using 'T_r_s':'height_gm' w l lw 2 dt 2 lc 4 t 'height', "
     "f using 'T_r_s':'yaw_rate_gm' w l lw 2 lc 7 t 'yaw rate', "
     "f using 'T_r_s':'yaw_gm' w l lw 2 dt 2 lc 7 t 'yaw', "
     "f using 'T_r_s':'mmc_rate_gm' w l lw 3 lc 1 t 'pitch rate, masses', "
     "f using 'T_r_s':'mmc_angle_gm' w l lw 3 dt 2 lc 1 t 'pitch angle, masses', "
     "1 w l lc rgb 'black' dt 3 t 'gain margin 1'\n"
     "unset multiplot\n"},
    {"engine_critical", "Engine dynamics: critical gains",
     "The critical outer (angle) gain of the classic rotor cascade (Kp_out_rotor) and of the mass cascade (Kp_out) "
     "against the engine time constant T_r: the analysis E1 (lines) and the simulation (points: "
     "scenarios/sweep_engine_lag_report.yaml, a bisection of fixed-gain flights per point, at three of the five T_r "
     "of scenarios/sweep_engine_lag.yaml to keep the report short), with the nominal gains (dashed); a gain margin is "
     "the critical gain over the nominal one",
     "a sweep, scenarios/sweep_engine_lag_report.yaml", "data/sweep_engine_lag_report/cases.csv", 900, 600,
     "a = '" AN "engine_lag.csv'\n"
     "set title 'critical outer gain: analysis (lines), simulation (points)'\n"
     "set xlabel 'engine time constant T_r [s]'\nset ylabel 'critical outer gain [1/s]'\nset logscale y\n"
     "set yrange [0.5:40]\n"
     "set key top right\n"
     "plot a using 'T_r_s':'rotor_kp_out_crit' w l lw 2 lc 3 t 'rotors, Kp_{out,rotor}: analysis', "
     "f using (strcol('controller') eq 'rotor' ? column('T_r') : NaN):'kp_crit_sim' w p pt 7 ps 1.8 lc 3 "
     "t 'rotors: simulated', "
     "a using 'T_r_s':'mmc_kp_out_crit' w l lw 2 lc 1 t 'masses, Kp_{out}: analysis', "
     "f using (strcol('controller') eq 'mmc' ? column('T_r') : NaN):'kp_crit_sim' w p pt 5 ps 1.8 lc 1 "
     "t 'masses: simulated', "
     "a using 'T_r_s':'Kp_out_rotor' w l lw 1 dt 2 lc 3 t 'nominal Kp_{out,rotor}', "
     "a using 'T_r_s':'Kp_out' w l lw 1 dt 2 lc 1 t 'nominal Kp_{out}'\n"},
    {"engine_steps", "Engine dynamics: steps",
     "A 10 deg pitch step and back in hover (scenarios/engine_step.yaml, engine_step_lag.yaml, "
     "engine_step_combustion.yaml), each flown with the masses (controller mmc) and with the rotors (controller rotor, "
     "the compare: run): the paper's engine (first-order lag T_r), a combustion engine's lags (slower down than up, "
     "the lag inversely proportional to the speed, a dead time), and those with the speed ripple and quantisation of "
     "the authors' released simulator; bottom: the pitch rotors' speeds and commands of the rotor runs at the step, "
     "as changes from their start (the rippled speed of rotor 1 behind them, clipped)",
     "the flights scenarios/engine_step*.yaml", "data/engine_step_combustion/compare/log.csv", 900, 1100,
     "p0 = 'data/engine_step/log.csv'; r0 = 'data/engine_step/compare/log.csv'\n"
     "p1 = 'data/engine_step_lag/log.csv'; r1 = 'data/engine_step_lag/compare/log.csv'\n"
     "p2 = 'data/engine_step_combustion/log.csv'; r2 = f\n"
     "stats r1 using 'omega1_rad_s' every ::0::0 name 'W1' nooutput\n"
     "stats r1 using 'omega3_rad_s' every ::0::0 name 'W3' nooutput\n"
     "stats r2 using 'omega1_rad_s' every ::0::0 name 'V1' nooutput\n"
     "stats r1 using (column('omega1_ref_rad_s') - W1_min) name 'D1' nooutput\n"
     "stats r1 using (column('omega3_ref_rad_s') - W3_min) name 'D3' nooutput\n"
     "set multiplot layout 3,1 title 'the engine seen by the two attitude paths'\n"
     "set xlabel 'time [s]'\nset ylabel 'pitch [deg]'\n" REPORT_GP_KEY_RIGHT(10, 30)
     "set title 'moving masses (controller mmc)'\n"
     "plot p0 using 't_s':'pitch_ref_deg' w l lw 1 dt 2 lc rgb 'black' t 'reference', "
     "p0 using 't_s':'pitch_deg' w l lw 5 lc rgb '#a0c8f0' t 'paper engine', "
     "p1 using 't_s':'pitch_deg' w l lw 2 dt 2 lc 2 t 'combustion lags', "
     "p2 using 't_s':'pitch_deg' w l lw 1 lc 7 t 'lags, ripple, quantisation'\n"
     "set title 'rotor speeds (controller rotor)'\n"
     "plot r0 using 't_s':'pitch_ref_deg' w l lw 1 dt 2 lc rgb 'black' t 'reference', "
     "r0 using 't_s':'pitch_deg' w l lw 5 lc rgb '#a0c8f0' t 'paper engine', "
     "r1 using 't_s':'pitch_deg' w l lw 2 dt 2 lc 2 t 'combustion lags', "
     "r2 using 't_s':'pitch_deg' w l lw 1 lc 7 t 'lags, ripple, quantisation'\n"
     "set title 'pitch rotors at the step, combustion lags (controller rotor)'\nset xrange [1.9:4]\n"
     "lo = D1_min < D3_min ? D1_min : D3_min; hi = D1_max > D3_max ? D1_max : D3_max\n"
     "set yrange [lo - 0.3 * (hi - lo) : hi + 0.3 * (hi - lo)]\n"
     "set ylabel 'rotor speed change [rad/s]'\n"
     "plot r2 using 't_s':(column('omega1_rad_s') - V1_min) w l lw 1 lc rgb '#e0b0b0' t 'rotor 1, with ripple', "
     "r1 using 't_s':(column('omega1_ref_rad_s') - W1_min) w l lw 1 dt 2 lc 3 t 'command 1', "
     "r1 using 't_s':(column('omega1_rad_s') - W1_min) w l lw 2 lc 3 t 'rotor 1', "
     "r1 using 't_s':(column('omega3_ref_rad_s') - W3_min) w l lw 1 dt 2 lc 4 t 'command 3', "
     "r1 using 't_s':(column('omega3_rad_s') - W3_min) w l lw 2 lc 4 t 'rotor 3'\n"
     "unset multiplot\n"},
};

const report_fig* report_figs(int* count) {
  *count = (int)(sizeof k_figs / sizeof k_figs[0]);
  return k_figs;
}

/* The figures shown in a section of their own, by id. */
static const char* const k_fig_sections[][2] = {
    {"engine_margins", "engine"}, {"engine_critical", "engine"}, {"engine_steps", "engine"}};

const char* report_fig_section(const report_fig* f) {
  for (size_t i = 0; f && i < sizeof k_fig_sections / sizeof k_fig_sections[0]; i++)
    if (!strcmp(f->id, k_fig_sections[i][0])) return k_fig_sections[i][1];
  return NULL;
}

int report_fig_script(const char* dir, const report_fig* f, const mmc_params* p, mmc_err* e) {
  char path[MMC_FS_PATH_MAX], err[2400];
  if (mmc_fs_path(path, sizeof path, "%s/gp/%s.gp", dir, f->id) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "report folder '%.64s...': path too long", dir);
  mmc_fs_file a; /* whole or not at all: a half-written script is never run by a later redraw */
  FILE* o = mmc_fs_open(&a, path, err, sizeof err);
  if (!o) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  fprintf(o,
          "# %s: %s\n# data: %s (made by: %s)\n# run from the report folder: gnuplot gp/%s.gp\n"
          "# fig/%s.png; gnuplot -e \"fmt='svg'\" (or 'pdf') gp/%s.gp draws fig/%s.svg (.pdf)\n",
          f->label, f->caption, f->data, f->needs, f->id, f->id, f->id, f->id);
  report_gp_terminal(o, f->width_px, f->height_px);
  fprintf(o,
          "set output 'fig/%s.'.fmt\n"
          "set datafile separator ','\nset datafile commentschars '#'\nset grid\n"
          "f = '%s'\n"
          "m_kg = %.9g\nL_m = %.9g\nz_m = %.9g\ndl_m = %.9g\nKp_in = %.9g\nKp_out = %.9g\n",
          f->id, f->data, p->m, p->L, p->z_m, p->dl, p->Kp_in, p->Kp_out);
  fputs(f->script ? f->script : "", o);
  if (mmc_fs_commit(&a, err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  return 0;
}

void report_gp_terminal(FILE* o, int width_px, int height_px) {
  fprintf(o,
          "if (!exists('fmt')) fmt = 'png'\n"
          "if (fmt eq 'svg') {\n  set terminal svg size %d,%d dynamic enhanced font 'DejaVu Sans,10' background rgb 'white'\n"
          "} else { if (fmt eq 'pdf') {\n  set terminal pdfcairo size %.4gin,%.4gin enhanced font 'DejaVu Sans,10'\n"
          "} else {\n  set terminal pngcairo size %d,%d enhanced font 'DejaVu Sans,10'\n} }\n",
          width_px, height_px, width_px / 72.0, height_px / 72.0, width_px, height_px);
}

void report_gp_align_zero(FILE* o) { fputs(REPORT_GP_ALIGN_ZERO, o); }

void report_gp_key_below(FILE* o, int cols, int rows) {
  fprintf(o, "set key outside bottom center horizontal Left reverse samplen 3 maxcols %d\nset bmargin %d\n", cols,
          rows + 4);
}

/* A child's stdout or stderr: /dev/null as it is, a file through its temporary (util/mmc_fs.h:
 * created exclusively, never through a link planted at its name), renamed into place when the child
 * has ended.  0, or -1 with e. */
static int out_open(mmc_fs_file* a, const char* path, mmc_err* e) {
  memset(a, 0, sizeof *a);
  char err[1200];
  if (!path || !strcmp(path, "/dev/null")) return 0;
  if (mmc_fs_open_fd(a, path, err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  return 0;
}

/* In the child: fd onto a's temporary (a NULL or not open: path as it is, /dev/null). */
static int redirect(const mmc_fs_file* a, const char* path, int fd) {
  int t = a && a->is_open ? a->fd : open(path, fd == 0 ? O_RDONLY : O_WRONLY);
  if (t < 0 || dup2(t, fd) < 0) return -1;
  return 0;
}

/* Both outputs committed (or removed: abort).  0, or -1 with e. */
static int out_close(mmc_fs_file* o, mmc_fs_file* r, int abort, mmc_err* e) {
  char err[1200];
  int rc = 0;
  for (mmc_fs_file* a = o; a; a = a == o ? r : NULL) {
    if (!a->is_open) continue;
    if (abort) mmc_fs_abort(a);
    else if (mmc_fs_commit(a, err, sizeof err) != 0 && rc == 0) rc = mmc_err_set(e, MMC_ERR_IO, "%s", err);
  }
  return rc;
}

/* In a child before exec: each "NAME=VALUE" of env that the environment does not already set. */
static void child_env(const char* const* env) {
  for (int i = 0; env && env[i]; i++) {
    const char* eq = strchr(env[i], '=');
    char name[64];
    if (!eq || eq - env[i] >= (long)sizeof name) continue;
    memcpy(name, env[i], (size_t)(eq - env[i]));
    name[eq - env[i]] = '\0';
    setenv(name, eq + 1, 0); /* 0: not over the caller's own */
  }
}

int report_spawn(report_child* c, char* const argv[], const char* cwd, const char* stdout_path,
                 const char* stderr_path, mmc_err* e) {
  return report_spawn_env(c, argv, NULL, cwd, stdout_path, stderr_path, e);
}

int report_spawn_env(report_child* c, char* const argv[], const char* const* env, const char* cwd,
                     const char* stdout_path, const char* stderr_path, mmc_err* e) {
  fflush(stdout);
  fflush(stderr);
  memset(c, 0, sizeof *c);
  c->name = argv[0];
  if (out_open(&c->out, stdout_path, e) != 0 || out_open(&c->err, stderr_path, e) != 0) {
    out_close(&c->out, &c->err, 1, NULL);
    return -1;
  }
  pid_t pid = fork();
  if (pid < 0) {
    out_close(&c->out, &c->err, 1, NULL);
    return mmc_err_set(e, MMC_ERR_TOOL, "cannot start '%s': fork: %s", argv[0], strerror(errno));
  }
  if (pid == 0) {
    /* the output paths are relative to the caller's directory: opened before chdir */
    if (redirect(NULL, "/dev/null", 0) != 0) _exit(127);
    if (stdout_path && redirect(&c->out, stdout_path, 1) != 0) _exit(127);
    if (stderr_path && redirect(&c->err, stderr_path, 2) != 0) _exit(127);
    if (cwd && chdir(cwd) != 0) _exit(127);
    child_env(env);
    execvp(argv[0], argv);
    _exit(127);
  }
  c->pid = (int)pid;
  c->t_start_s = mmc_now_s();
  return 0;
}

/* The CPU time (user + system) of this process's waited-for children so far, s. */
static double children_cpu_s(void) {
  struct rusage ru;
  if (getrusage(RUSAGE_CHILDREN, &ru) != 0) return 0.0;
  return (double)(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * (double)(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

/* c has ended with status (cpu0_s: children_cpu_s before it was waited for): its times, its outputs
 * committed, its result. */
static int reaped(report_child* c, int status, double cpu0_s, mmc_err* e) {
  c->wall_s = mmc_now_s() - c->t_start_s;
  c->cpu_s = children_cpu_s() - cpu0_s;
  if (out_close(&c->out, &c->err, 0, e) != 0) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return mmc_err_set(e, MMC_ERR_TOOL, "'%s' was killed by signal %d", c->name,
                     WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

int report_wait(report_child* c, mmc_err* e) {
  int status = 0;
  double cpu0 = children_cpu_s();
  while (waitpid((pid_t)c->pid, &status, 0) < 0) {
    if (errno != EINTR) {
      out_close(&c->out, &c->err, 1, NULL);
      return mmc_err_set(e, MMC_ERR_TOOL, "waiting for '%s': %s", c->name, strerror(errno));
    }
  }
  return reaped(c, status, cpu0, e);
}

int report_wait_any(report_child* const* cs, int n, int* which, mmc_err* e) {
  *which = -1;
  for (;;) {
    int status = 0;
    double cpu0 = children_cpu_s(); /* one child is reaped per call: the difference is its own */
    pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0 && errno == EINTR) continue;
    if (pid < 0) {
      for (int i = 0; i < n; i++) out_close(&cs[i]->out, &cs[i]->err, 1, NULL);
      return mmc_err_set(e, MMC_ERR_TOOL, "waiting for the experiments: %s", strerror(errno));
    }
    for (int i = 0; i < n; i++)
      if (cs[i]->pid == (int)pid) {
        *which = i;
        return reaped(cs[i], status, cpu0, e);
      }
    /* another child of this process (none is expected): not one of these */
  }
}

int report_exec(char* const argv[], const char* cwd, const char* stdout_path, const char* stderr_path, mmc_err* e) {
  report_child c;
  if (report_spawn(&c, argv, cwd, stdout_path, stderr_path, e) != 0) return -1;
  return report_wait(&c, e);
}

int report_band_figure(const char* dir, const char* column, const double* quant, int n_quant, mmc_err* e) {
  char gp[MMC_FS_PATH_MAX], gdir[MMC_FS_PATH_MAX], png[MMC_FS_PATH_MAX], log[MMC_FS_PATH_MAX], rel[400], err[2400];
  if (mmc_fs_path(gdir, sizeof gdir, "%s/gp", dir) != 0 ||
      mmc_fs_path(gp, sizeof gp, "%s/envelope_%s.gp", gdir, column) != 0 ||
      mmc_fs_path(png, sizeof png, "%s/envelope_%s.png", dir, column) != 0 ||
      mmc_fs_path(log, sizeof log, "%s/envelope_%s.log", gdir, column) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "'%.64s...': path too long", dir);
  if (mmc_fs_mkdir_p(gdir) != 0)
    return mmc_err_set(e, MMC_ERR_IO, "cannot create '%s': %s", gdir, mmc_err_reason(errno));
  mmc_fs_file a;
  FILE* o = mmc_fs_open(&a, gp, err, sizeof err);
  if (!o) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  fprintf(o,
          "# the band of %s over the kept logs of a sweep (envelope.csv)\n# run from the sweep's folder: gnuplot "
          "gp/envelope_%s.gp\n"
          "set terminal pngcairo size 800,450 enhanced font 'DejaVu Sans,10'\nset output 'envelope_%s.png'\n"
          "set datafile separator ','\nset grid\nset key top left\nset xlabel 't (s)'\nset ylabel '%s' noenhanced\n"
          "set style fill transparent solid 0.25 noborder\nf = 'envelope.csv'\n",
          column, column, column, column);
  fprintf(o, "plot f using 't_s':'%s_min':'%s_max' with filledcurves lc rgb '#4a7ab5' title 'min-max'", column, column);
  if (n_quant >= 2)
    fprintf(o, ", \\\n  f using 't_s':'%s_q%g':'%s_q%g' with filledcurves lc rgb '#1f4e8c' title 'q%g-q%g'", column,
            100 * quant[0], column, 100 * quant[n_quant - 1], 100 * quant[0], 100 * quant[n_quant - 1]);
  for (int q = 0; q < n_quant; q++)
    if (quant[q] == 0.5) fprintf(o, ", \\\n  f using 't_s':'%s_q50' with lines lw 2 lc rgb '#102a4c' title 'median'", column);
  fprintf(o, ", \\\n  f using 't_s':'%s_mean' with lines lw 1 dt 2 lc rgb '#b5482a' title 'mean'\n", column);
  if (mmc_fs_commit(&a, err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  snprintf(rel, sizeof rel, "gp/envelope_%s.gp", column);
  remove(png); /* gnuplot writes it anew (a link there removed, not followed) */
  char* ga[] = {"gnuplot", rel, NULL};
  int rc = report_exec(ga, dir, NULL, log, e);
  if (rc != 0) {
    remove(png);
    return rc < 0 ? -1 : mmc_err_set(e, MMC_ERR_TOOL, "gnuplot exit %d drawing %s (see %s)", rc, png, log);
  }
  mmc_outdir_record(png);
  return 0;
}

int report_have_pngcairo(void) {
  char* argv[] = {"gnuplot", "-e", "set terminal pngcairo", NULL};
  return report_exec(argv, NULL, "/dev/null", "/dev/null", NULL) == 0;
}

int report_png_ok(const char* path, double min_variance, double* variance) {
  unsigned char* rgb = NULL;
  int w = 0, h = 0;
  char err[512];
  if (variance) *variance = 0.0;
  if (mmc_png_read_rgb(path, &rgb, &w, &h, err, sizeof err) != 0) return 0;
  double v = mmc_png_luma_variance(rgb, w, h);
  free(rgb);
  if (variance) *variance = v;
  return v > min_variance;
}
