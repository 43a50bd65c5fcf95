/* The tank of the FMU tests: the model itself, shared by the FMI 2.0 and FMI 3.0 wrappers
   (fmi2_tank.c, fmi3_tank.c).

   A gravity-drained tank, the one tests/equations_plant writes as equations:

       q_in   = pump * q_pump                 (m3/s, pump 0..1)
       q_out  = k * sqrt(max(h, 0))           (m3/s)
       der(h) = (q_in - q_out) / area         (m/s)
       high   = h > h_high                    (an alarm: a discrete output, changed at events)

   `high` changes only at events: model exchange detects them through the event indicator
   z = h - h_high, co-simulation evaluates it at each communication point. A level above
   h_max is an error of the model (the tank overflows), reported as an FMI error status
   with a log message, as a Modelica assert() is.

   Co-simulation integrates with its own solver: fixed-step RK4 at TANK_INTERNAL_STEP,
   the communication step divided into whole steps, the input held over them. */

#ifndef TANK_MODEL_H
#define TANK_MODEL_H

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Value references, as the modelDescription.xml that tests/fmu/build.py writes names them. */
enum {
    VR_TIME = 0, VR_H = 1, VR_DER_H = 2, VR_PUMP = 3, VR_Q_OUT = 4, VR_Q_IN = 5,
    VR_AREA = 6, VR_K = 7, VR_Q_PUMP = 8, VR_H0 = 9, VR_H_HIGH = 10, VR_H_MAX = 11,
    VR_HIGH = 12, VR_Z = 13
};

#define TANK_INTERNAL_STEP 1e-3
#define TANK_TOKEN "{8c4e810f-3df3-4a00-8276-176fa3c9b7a1}"

typedef enum {
    MODE_INSTANTIATED, MODE_INITIALIZATION, MODE_EVENT, MODE_CONTINUOUS, MODE_STEP,
    MODE_TERMINATED
} TankMode;

typedef struct {
    double time;
    double h;                       /* the state: the level (m) */
    double pump;                    /* the input */
    double area, k, q_pump, h0, h_high, h_max;     /* the parameters */
    int high;                       /* the discrete output */
    int co_simulation;
    TankMode mode;
    char message[256];              /* the last error, for the importer's logger */
} Tank;

/* The parameters' and the input's start values (the modelDescription's `start`). */
static void tank_defaults(Tank *tank) {
    tank->time = 0.0;
    tank->pump = 0.0;
    tank->area = 1.0;
    tank->k = 0.01;
    tank->q_pump = 0.02;
    tank->h0 = 0.5;
    tank->h_high = 1.8;
    tank->h_max = 2.0;
    tank->h = tank->h0;
    tank->high = 0;
    tank->message[0] = '\0';
}

static double tank_q_in(const Tank *tank) {
    return tank->pump * tank->q_pump;
}

static double tank_q_out(const Tank *tank, double h) {
    return tank->k * sqrt(h > 0.0 ? h : 0.0);
}

/* der(h) at level h, written as the equations plant computes it: (q_in - q_out) / area. */
static double tank_rate(const Tank *tank, double h) {
    return (tank_q_in(tank) - tank_q_out(tank, h)) / tank->area;
}

/* 0 while the level h at time t is within the tank; else 1, with the reason in
   tank->message. */
static int tank_overflows(Tank *tank, double h, double t) {
    if (h > tank->h_max) {
        snprintf(tank->message, sizeof tank->message,
                 "the tank overflows: h = %.6g m is above h_max = %.6g m at t = %.6g s",
                 h, tank->h_max, t);
        return 1;
    }
    return 0;
}

/* The discrete output, evaluated at an event (or a communication point). */
static void tank_update_discrete(Tank *tank) {
    tank->high = tank->h > tank->h_high;
}

/* Co-simulation: advance from tank->time by `step` in whole internal RK4 steps; 0 on
   success, 1 if the tank overflowed (tank->message says when). */
static int tank_do_step(Tank *tank, double step) {
    int n = (int)ceil(step / TANK_INTERNAL_STEP - 1e-9);
    double dt, h = tank->h;
    int i;
    if (n < 1)
        n = 1;
    dt = step / n;
    for (i = 0; i < n; i++) {
        double k1 = dt * tank_rate(tank, h);
        double k2 = dt * tank_rate(tank, h + 0.5 * k1);
        double k3 = dt * tank_rate(tank, h + 0.5 * k2);
        double k4 = dt * tank_rate(tank, h + k3);
        h = h + (k1 + 2.0 * (k2 + k3) + k4) * (1.0 / 6.0);
        if (tank_overflows(tank, h, tank->time + (i + 1) * dt))
            return 1;
    }
    tank->h = h;
    tank->time += step;
    tank_update_discrete(tank);
    return 0;
}

/* The value of a real variable; 0 if `vr` names one, else 1. */
static int tank_get_real(Tank *tank, unsigned vr, double *value) {
    switch (vr) {
    case VR_TIME: *value = tank->time; return 0;
    case VR_H: *value = tank->h; return 0;
    case VR_DER_H: *value = tank_rate(tank, tank->h); return 0;
    case VR_PUMP: *value = tank->pump; return 0;
    case VR_Q_OUT: *value = tank_q_out(tank, tank->h); return 0;
    case VR_Q_IN: *value = tank_q_in(tank); return 0;
    case VR_AREA: *value = tank->area; return 0;
    case VR_K: *value = tank->k; return 0;
    case VR_Q_PUMP: *value = tank->q_pump; return 0;
    case VR_H0: *value = tank->h0; return 0;
    case VR_H_HIGH: *value = tank->h_high; return 0;
    case VR_H_MAX: *value = tank->h_max; return 0;
    case VR_Z: *value = tank->h - tank->h_high; return 0;
    default: return 1;
    }
}

/* Set a real variable, as far as the mode allows: 0 on success, else 1 with the reason
   in tank->message. The input and the tunable parameters (k, q_pump, h_high) may be set
   at any time; the fixed ones (area, h0, h_max) only before initialization ends. */
static int tank_set_real(Tank *tank, unsigned vr, double value) {
    int configuring = tank->mode == MODE_INSTANTIATED || tank->mode == MODE_INITIALIZATION;
    double *target = NULL;
    switch (vr) {
    case VR_PUMP: target = &tank->pump; break;
    case VR_K: target = &tank->k; break;
    case VR_Q_PUMP: target = &tank->q_pump; break;
    case VR_H_HIGH: target = &tank->h_high; break;
    case VR_AREA: if (configuring) target = &tank->area; break;
    case VR_H0: if (configuring) target = &tank->h0; break;
    case VR_H_MAX: if (configuring) target = &tank->h_max; break;
    default: break;
    }
    if (target == NULL) {
        snprintf(tank->message, sizeof tank->message,
                 "value reference %u cannot be set now", vr);
        return 1;
    }
    if (vr == VR_AREA && !(value > 0.0)) {
        snprintf(tank->message, sizeof tank->message, "area must be positive, not %g", value);
        return 1;
    }
    *target = value;
    return 0;
}

/* The directional derivative of der(h), q_out or q_in (the unknown) along a seed on h
   and pump (the knowns); 0 on success, 1 for a reference that is neither. */
static int tank_partial(const Tank *tank, unsigned unknown, unsigned known, double *value) {
    double h = tank->h;
    double dq_out_dh = h > 0.0 ? tank->k / (2.0 * sqrt(h)) : 0.0;
    if (known != VR_H && known != VR_PUMP)
        return 1;
    switch (unknown) {
    case VR_DER_H:
        *value = known == VR_H ? -dq_out_dh / tank->area : tank->q_pump / tank->area;
        return 0;
    case VR_Q_OUT:
        *value = known == VR_H ? dq_out_dh : 0.0;
        return 0;
    case VR_Q_IN:
        *value = known == VR_H ? 0.0 : tank->q_pump;
        return 0;
    default:
        return 1;
    }
}

#endif
