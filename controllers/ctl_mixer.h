/* ctl_mixer: commands -> 4 mass position references and 4 rotor speed references.
 *
 * Arms: 1 +x, 2 +y, 3 -x, 4 -y (MODEL.md section 1); rotor drag sign +1 on 1, 3.
 *   MMC mode (CTL_ATT_MMC):
 *     x1_ref = x3_ref = u_theta        (CoG to +x: positive pitch moment)
 *     y2_ref = y4_ref = -u_phi         (positive roll moment needs the CoG at -y)
 *     Omega_1,3 = w + dO_psi,  Omega_2,4 = w - dO_psi
 *     hybrid (controller: hybrid): the same plus the rotor differentials dO_phi, dO_theta of the
 *     slow path, signed as u_phi, u_theta in rotor mode (Omega_1 = w - dO_theta + dO_psi, ...)
 *   Classic rotor mode (CTL_ATT_ROTOR), masses held at mid-arm:
 *     Omega_1 = w - u_theta + dO_psi,  Omega_3 = w + u_theta + dO_psi
 *     Omega_2 = w + u_phi   - dO_psi,  Omega_4 = w - u_phi   - dO_psi
 * (a thrust at +x pushes the nose up, i.e. a negative pitch moment; at +y a positive
 * roll moment).  Rotor speed references are clamped to [0, omega_max].
 */
#ifndef CTL_MIXER_H
#define CTL_MIXER_H

typedef struct ctl_mixer_cfg {
  int rotor_attitude;      /* 0: MMC (ctl_att_mode CTL_ATT_MMC), 1: classic rotor mode */
  double omega_max_rad_s;  /* rotor speed references clamped to [0, this] */
} ctl_mixer_cfg;

typedef struct ctl_mixer_input {
  double u_phi;             /* roll command: m (MMC) or rad/s (rotor) */
  double u_theta;           /* pitch command: m (MMC) or rad/s (rotor) */
  double collective_rad_s;  /* common rotor speed w */
  double domega_yaw_rad_s;  /* yaw differential dO_psi */
  double domega_phi_rad_s;  /* MMC mode: the hybrid's roll and pitch rotor differentials (ctl_hybrid.h), */
  double domega_theta_rad_s;/* added as in rotor mode; 0 for the masses alone */
} ctl_mixer_input;

typedef struct ctl_mixer_output {
  double mass_ref_m[4];      /* x1, y2, x3, y4 references, m */
  double omega_ref_rad_s[4]; /* rotor 1..4 speed references, rad/s */
  int n_clamped;             /* how many rotor references were clamped this tick */
} ctl_mixer_output;

typedef struct ctl_mixer {
  ctl_mixer_cfg cfg;
} ctl_mixer;

void ctl_mixer_init(ctl_mixer* x, const ctl_mixer_cfg* cfg);
void ctl_mixer_reset(ctl_mixer* x); /* stateless: nothing to clear */
void ctl_mixer_step(const ctl_mixer* x, const ctl_mixer_input* in, ctl_mixer_output* out);

#endif
