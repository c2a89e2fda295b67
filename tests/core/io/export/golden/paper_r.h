/* FlexTeach taught data for firmware (generated; do not edit).
 * format_version=1
 * format=c
 * project_name=paper-belt
 * project_hash=0123456789abcdef
 * signal=r
 * signal_description=objective r
 * unit=counts
 * scale=651.8986469044033 counts/rad
 * sign=+1
 * counts_per_rev=4096
 * gear_ratio=1
 * rounding=half away from zero, remainder carried (|error| <= 0.5 count)
 * T_s=0.00025
 * cycle_s=0.025
 * samples=14
 * resampling=exact
 * exact_form=piecewise-quadratic objective
 * flexteach_version=0.1.0
 * created=2026-12-14T20:00:00Z
 * final_count=4094
 * peak_increment=392
 * Element k is the position at t = k * FLEXTEACH_TAUGHT_DATA_CYCLE_S.
 */
#ifndef FLEXTEACH_TAUGHT_DATA_H
#define FLEXTEACH_TAUGHT_DATA_H

#include <stdint.h>

#define FLEXTEACH_TAUGHT_DATA_COUNT 14u
#define FLEXTEACH_TAUGHT_DATA_CYCLE_S 0.025

static const int32_t flexteach_taught_data[14] = {
  0, 348, 739, 1130, 1521, 1912, 2303, 2694,
  3086, 3477, 3868, 4094, 4094, 4094
};

#endif /* FLEXTEACH_TAUGHT_DATA_H */
