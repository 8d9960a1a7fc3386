#include "sim_servo.h"

#include <stdlib.h>

#include "mmc_servo.h"
#include "sim.h"

typedef struct servo_ctx {
  mmc_servo_cfg cfg;
} servo_ctx;

static int servo_substep(void* ctx, sim* s, double t_s, mmc_err* e) {
  (void)t_s;
  (void)e;
  const servo_ctx* c = ctx;
  double h = s->m->opt.timestep;
  for (int j = 0; j < 4; j++) {
    double ref = s->d->ctrl[s->v.act_servo[j]];
    s->d->userdata[j] = mmc_servo_integrate(&c->cfg, s->d->userdata[j], ref, s->d->qpos[s->v.qpos_mass[j]], h);
    s->d->userdata[4 + j] = mmc_servo_d_kick(&c->cfg, ref, s->d->userdata[8 + j], h);
    s->d->userdata[8 + j] = ref;
  }
  return 0;
}

static void servo_reset(void* ctx, sim* s) {
  (void)ctx;
  for (int j = 0; j < 12; j++) s->d->userdata[j] = 0.0;
}

static void servo_close(void* ctx) { free(ctx); }

int sim_servo_attach(sim* s, mmc_err* e) {
  if (s->p.servo_law != 1.0) return 0;
  servo_ctx* c = calloc(1, sizeof *c);
  if (!c) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the PID servo");
  mmc_servo_cfg_from_params(&s->p, &c->cfg);
  sim_hooks h = {.name = "servo_pid", .ctx = c, .substep = servo_substep, .reset = servo_reset, .close = servo_close};
  if (sim_hook_add(s, &h, e) != 0) {
    servo_close(c);
    return -1;
  }
  return 0;
}
