(*
    roll.st
    Winder: the unwind parent roll as the PLC knows it, and the line speed ramp.

    F_RollInertia        the roll's inertia at a radius
    FB_DiameterCalc      the roll radius from the line speed and the unwind encoder
    FB_RampLimits        the acceleration, deceleration and jerk the roll allows now
    FB_LineRamp          the jerk-limited line speed reference the windup drive follows
    FB_BrakeFeedForward  the brake voltage the roll needs at the reference acceleration

    The unwind obeys J·dω/dt = R·t − B·ω − T_brake (the paper's equation (9)), with ω the
    roll's angular speed, R its radius, t the web tension and T_brake = K_TB·p the brake
    torque. A line acceleration a is dω/dt = a / R, so holding the tension t needs
    T_brake = R·t − B·ω − J·a / R: less brake while accelerating, more while stopping.
*)

(* What the PLC knows of the unwind: its machine data (commissioning values). *)
TYPE ST_UnwindData :
STRUCT
    fBrakeTorquePerKPa : REAL := 3.6;      (* N·m/kPa, brake torque per airbag pressure *)
    fEPKPaPerVolt      : REAL := 60.0;     (* kPa/V, E/P transducer gain *)
    fEPTimeConstant    : REAL := 3.0;      (* s, E/P and airbag lag *)
    fEPVoltageMax      : REAL := 10.0;     (* V, E/P input at full pressure *)
    fBearingDamping    : REAL := 2.5;      (* N·m·s/rad, bearings and windage *)
    fRadiusMax         : REAL := 1.2;      (* m, a full parent roll *)
    fCoreRadius        : REAL := 0.3;      (* m, the spool: an empty roll *)
    fCoreInertia       : REAL := 264.0;    (* kg·m², the steel spool *)
    fPaperDensity      : REAL := 800.0;    (* kg/m³, paper wound in the roll *)
    fWebWidth          : REAL := 2.5;      (* m *)
    fDriveLag          : REAL := 1.0;      (* s, the windup speed loop's time constant *)
    fEncoderCountsPerRev : REAL := 4096.0; (* unwind encoder edges per revolution *)
END_STRUCT
END_TYPE

(* The ramp's design rules (engineering parameters). *)
TYPE ST_RampParams :
STRUCT
    fAccelMax        : REAL := 0.5;    (* m/s², the drive's and the line's limit *)
    fAccelMin        : REAL := 0.02;   (* m/s², never slower (a ramp must end) *)
    fJerkMax         : REAL := 0.25;   (* m/s³ *)
    fJerkMin         : REAL := 0.01;   (* m/s³ *)
    fAccelTensionShare : REAL := 0.9;  (* the share of the tension setpoint the roll's
                                          inertia may give while accelerating *)
    fStopBrakeShare  : REAL := 0.75;   (* the share of full brake torque a normal stop
                                          plans with; the rest covers the E/P lag *)
    fTripBrakeShare  : REAL := 0.9;    (* ... a fault stop *)
    fEStopTension    : REAL := 400.0;  (* N, the tension an E-stop keeps on the web *)
    fEStopDecelMax   : REAL := 2.0;    (* m/s², the drive's quick stop *)
END_STRUCT
END_TYPE


(* ======================================================================================
   F_RollInertia: J = J_core + π/2·ρ·w·(R⁴ − R_core⁴), a spool with paper wound on it.
   ====================================================================================== *)
FUNCTION F_RollInertia : REAL
VAR_INPUT
    radius : REAL;                    (* m *)
    data   : ST_UnwindData;
END_VAR
VAR_TEMP
    r2     : REAL;                    (* m², radius squared *)
    c2     : REAL;                    (* m², core radius squared *)
END_VAR
    r2 := radius * radius;
    c2 := data.fCoreRadius * data.fCoreRadius;
    F_RollInertia := data.fCoreInertia
                     + 1.5707963 * data.fPaperDensity * data.fWebWidth * MAX(r2 * r2 - c2 * c2, 0.0);
END_FUNCTION


(* ======================================================================================
   FB_DiameterCalc: the roll radius R = v / ω from the line speed v and the unwind's
   angular speed ω, filtered, while the web runs taut above minSpeed. restart sets the
   radius to the full roll's: until it is measured, every limit is the full roll's, so a
   roll changed at standstill can never be driven harder than its inertia allows.
   ====================================================================================== *)
FUNCTION_BLOCK FB_DiameterCalc
VAR_INPUT
    lineSpeed   : REAL;               (* m/s, the windup surface speed *)
    unwindSpeed : REAL;               (* rad/s, from the unwind encoder *)
    measure     : BOOL;               (* the web runs taut and both signals are good *)
    restart     : BOOL;               (* TRUE: forget the radius (standstill) *)
    radiusMin   : REAL;               (* m, the spool *)
    radiusMax   : REAL;               (* m, a full roll *)
    minSpeed    : REAL := 1.0;        (* m/s, below this v / ω is too coarse *)
    filterTime  : REAL := 2.0;        (* s *)
    sampleTime  : TIME;
END_VAR
VAR_OUTPUT
    radius      : REAL := 1.2;        (* m *)
    measured    : BOOL;               (* radius comes from measurements since restart *)
END_VAR
VAR
    filter      : FB_LowPass;
    started     : BOOL;               (* the first call has set the full roll *)
END_VAR
    IF restart OR NOT started THEN
        filter(u := radiusMax, reset := TRUE, sampleTime := sampleTime);
        measured := FALSE;
        started := TRUE;
    ELSIF measure AND lineSpeed > minSpeed AND unwindSpeed * radiusMax > minSpeed THEN
        filter(u := LIMIT(radiusMin, lineSpeed / unwindSpeed, radiusMax),
               filterTime := filterTime, reset := FALSE, sampleTime := sampleTime);
        measured := TRUE;
    END_IF
    radius := LIMIT(radiusMin, filter.y, radiusMax);
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_RampLimits: what the roll allows at its present radius, inertia and speed.
   - Accelerating with the brake open the roll's inertia alone gives the tension
     J·a / R²: a is kept to accelTensionShare of the setpoint.
   - A normal (fault) stop plans with stopBrakeShare (tripBrakeShare) of full brake
     torque: a = (T_plan − R·t + B·ω)·R / J.
   - The jerk lets the E/P follow: the brake torque changes by J·j / R per second.
     Braking harder (jerk), the torque full brake has left over the plan is covered
     within one E/P time constant. Releasing (jerkUp), the pressure can at best decay
     as exp(−t/τ) with the E/P at 0 V: from the torque held at speed to what the
     acceleration leaves takes τ·ln(held / (held − J·a/R)), the time the round-in of
     the acceleration gets.
   - An E-stop brakes with full pressure and decelerates the line as fast as the brake's
     measured pressure can stop the roll while the web keeps eStopTension.
   ====================================================================================== *)
FUNCTION_BLOCK FB_RampLimits
VAR_INPUT
    radius      : REAL;               (* m *)
    inertia     : REAL;               (* kg·m² *)
    unwindSpeed : REAL;               (* rad/s *)
    tension     : REAL;               (* N, the tension setpoint *)
    pressure    : REAL;               (* kPa, the brake's airbag pressure now *)
    data        : ST_UnwindData;
    params      : ST_RampParams;
END_VAR
VAR_OUTPUT
    accel       : REAL;               (* m/s², for a speed increase *)
    decel       : REAL;               (* m/s², for a normal stop or speed reduction *)
    tripDecel   : REAL;               (* m/s², for a fault stop *)
    eStopDecel  : REAL;               (* m/s², for an emergency stop, now *)
    jerk        : REAL;               (* m/s³, towards a lower speed *)
    jerkUp      : REAL;               (* m/s³, towards a higher speed *)
END_VAR
VAR_TEMP
    torqueMax   : REAL;               (* N·m, full brake *)
    damping     : REAL;               (* N·m, bearings at the present speed *)
    held        : REAL;               (* N·m, the brake torque that holds the tension *)
    perAccel    : REAL;               (* N·m per m/s² of line acceleration: J / R *)
END_VAR
    torqueMax := data.fBrakeTorquePerKPa * data.fEPKPaPerVolt * data.fEPVoltageMax;
    damping := data.fBearingDamping * MAX(unwindSpeed, 0.0);
    perAccel := inertia / MAX(radius, 0.01);
    held := MAX(radius * tension - damping, 0.0);
    accel := LIMIT(params.fAccelMin, params.fAccelTensionShare * tension * radius / perAccel,
                   params.fAccelMax);
    decel := LIMIT(params.fAccelMin, (params.fStopBrakeShare * torqueMax - held) / perAccel,
                   params.fAccelMax);
    tripDecel := LIMIT(params.fAccelMin, (params.fTripBrakeShare * torqueMax - held) / perAccel,
                       params.fEStopDecelMax);
    eStopDecel := LIMIT(params.fAccelMin,
                        (data.fBrakeTorquePerKPa * pressure + damping
                         - radius * params.fEStopTension) / perAccel,
                        params.fEStopDecelMax);
    jerk := LIMIT(params.fJerkMin,
                  MIN((1.0 - params.fStopBrakeShare) * torqueMax, held)
                  / (data.fEPTimeConstant * perAccel),
                  params.fJerkMax);
    jerkUp := LIMIT(params.fJerkMin,
                    accel / (data.fEPTimeConstant
                             * LN(MAX(held / MAX(held - accel * perAccel, 0.05 * held), 1.001))),
                    params.fJerkMax);
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_LineRamp: the line speed reference, jerk- and acceleration-limited, ending on the
   target without overshoot. Each call picks the largest acceleration (towards the
   target) from which a round-out at full jerk still ends at the target: with b the
   acceleration after this call, the speed still gained is b·Ts/2 + b²/(2·j) (forward
   Euler, the acceleration falling by j·Ts per call), which must not exceed the
   distance to the target.
   ====================================================================================== *)
FUNCTION_BLOCK FB_LineRamp
VAR_INPUT
    target     : REAL;                (* m/s *)
    accelMax   : REAL;                (* m/s², towards a higher speed *)
    decelMax   : REAL;                (* m/s², towards a lower speed (a magnitude) *)
    jerkMax    : REAL;                (* m/s³ *)
    sampleTime : TIME;
    reset      : BOOL;                (* TRUE: speed := resetSpeed, acceleration 0 *)
    resetSpeed : REAL;                (* m/s *)
END_VAR
VAR_OUTPUT
    speed      : REAL;                (* m/s, the reference *)
    accel      : REAL;                (* m/s², its acceleration *)
END_VAR
VAR_TEMP
    ts         : REAL;                (* s *)
    towards    : REAL;                (* +1 up, -1 down *)
    gap        : REAL;                (* m/s, distance to the target, >= 0 *)
    b          : REAL;                (* m/s², acceleration towards the target *)
    bound      : REAL;                (* m/s², the acceleration limit that way *)
    step       : REAL;                (* m/s², the most the acceleration changes per call *)
    reachable  : REAL;                (* m/s², the most that still ends on the target *)
    jerk       : REAL;                (* m/s³, jerkMax, never 0 *)
END_VAR
    ts := TIME_TO_REAL(sampleTime) / 1000.0;
    IF reset OR NOT (target >= 0.0) THEN
        speed := resetSpeed;
        accel := 0.0;
        RETURN;
    END_IF
    jerk := MAX(jerkMax, 0.001);
    step := jerk * ts;
    IF target >= speed THEN
        towards := 1.0;
        bound := MAX(accelMax, 0.0);
    ELSE
        towards := -1.0;
        bound := MAX(decelMax, 0.0);
    END_IF
    gap := towards * (target - speed);
    b := towards * accel;
    reachable := jerk * (SQRT(0.25 * ts * ts + 2.0 * gap / jerk) - 0.5 * ts);
    b := LIMIT(b - step, MIN(reachable, bound), MAX(MIN(b + step, bound), b - step));
    IF gap <= ABS(b) * ts AND ABS(b) <= step THEN
        (* Lands on the target this call; the acceleration falls within the jerk limit,
           to 0 now or, from more than one step, by one step now and to 0 next call. *)
        speed := target;
        accel := towards * MAX(towards * accel - step, 0.0);
    ELSE
        accel := towards * b;
        speed := MAX(speed + accel * ts, 0.0);
    END_IF
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_BrakeFeedForward: the E/P voltage that holds `tension` on the web at the line's
   acceleration, from equation (9): T = R·t − B·ω − J·a / R. A reference acceleration
   is delayed by the windup speed loop (the windup follows its reference about driveLag
   late) and the E/P's lag is inverted for it, V = V0 + τ·dV0/dt (only the acceleration
   term of V0 changes fast enough to need it); a measured acceleration is taken as it
   is, and too noisy to differentiate.
   ====================================================================================== *)
FUNCTION_BLOCK FB_BrakeFeedForward
VAR_INPUT
    tension     : REAL;               (* N, the tension to hold *)
    radius      : REAL;               (* m *)
    inertia     : REAL;               (* kg·m² *)
    unwindSpeed : REAL;               (* rad/s *)
    lineAccel   : REAL;               (* m/s², the reference acceleration *)
    measured    : BOOL;               (* TRUE: lineAccel is the web's measured acceleration,
                                         not a reference the drive follows late *)
    data        : ST_UnwindData;
    sampleTime  : TIME;
END_VAR
VAR_OUTPUT
    voltage     : REAL;               (* V, feed-forward for the E/P *)
    torque      : REAL;               (* N·m, brake torque the roll needs now *)
    accel       : REAL;               (* m/s², the acceleration the web sees (delayed) *)
END_VAR
VAR
    accelFilter : FB_LowPass;
    accelLast   : REAL;               (* m/s², accel of the previous call *)
END_VAR
VAR_TEMP
    ts          : REAL;               (* s *)
    gain        : REAL;               (* N·m/V, brake torque per E/P volt *)
    perAccel    : REAL;               (* N·m per m/s²: J / R *)
END_VAR
    ts := TIME_TO_REAL(sampleTime) / 1000.0;
    accelFilter(u := lineAccel, filterTime := data.fDriveLag, sampleTime := sampleTime,
                reset := measured);
    accel := accelFilter.y;
    gain := data.fBrakeTorquePerKPa * data.fEPKPaPerVolt;
    perAccel := inertia / MAX(radius, 0.01);
    torque := radius * tension - data.fBearingDamping * unwindSpeed - perAccel * accel;
    voltage := torque / gain;
    IF ts > 0.0 AND NOT measured THEN
        voltage := voltage - data.fEPTimeConstant * perAccel * (accel - accelLast) / ts / gain;
    END_IF
    accelLast := accel;
END_FUNCTION_BLOCK
