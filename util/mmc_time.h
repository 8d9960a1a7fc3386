/* mmc_time: wall-clock time for measuring how long work takes (never for simulated time). */
#ifndef MMC_TIME_H
#define MMC_TIME_H

/* Seconds of CLOCK_MONOTONIC: differences are elapsed wall time, s. */
double mmc_now_s(void);

#endif
