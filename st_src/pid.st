(* The Twido PID instruction as an IEC function block (reference/twido.md section 2).

   Parameters in TwidoSuite units: KP x0.01 (5000 = gain 50), TI and TD in 0.1 s, TS in 0.01 s;
   OUT_MIN/OUT_MAX in output units (here analog-output counts, 0..4095 = 0..10 V).
   TI <> 0, the incremental algorithm:
       u(n) = u(n-1) + Kp * [ (e(n) - e(n-1)) + (Ts/Ti) * e(n) + (Td/Ts) * (e(n) - 2 e(n-1) + e(n-2)) ]
   TI = 0, the positional algorithm with the +5000 offset:
       u(n) = Kp * [ e(n) + (Td/Ts) * (e(n) - e(n-1)) ] + 5000
   u is clamped to [OUT_MIN, OUT_MAX] after every step, so the incremental form cannot wind up.
   Action: DIRECT = TRUE gives e = PV - SP (direct), FALSE gives e = SP - PV (reverse).
   While ENABLE is FALSE the block is reset: OUT = 0, the history is cleared and the incremental
   accumulator restarts at OUT_MIN, so the first enabled scan gives OUT_MIN + Kp * e(0): the
   valve opens wide on a large error and closes down as the joint nears its setpoint, as the
   seed describes (section 6.4.1). The step uses the configured Ts, not the scan time. *)
FUNCTION_BLOCK TwidoPid
    VAR_INPUT
        ENABLE : BOOL;
        DIRECT : BOOL;
        SP : INT;
        PV : INT;
        KP : INT;
        TI : INT;
        TD : INT;
        TS : INT;
        OUT_MIN : INT;
        OUT_MAX : INT;
    END_VAR
    VAR_OUTPUT
        OUT : INT;
    END_VAR
    VAR
        u : REAL;
        e0 : REAL;
        e1 : REAL;
        e2 : REAL;
        kp_r : REAL;
        dterm : REAL;
        lo : REAL;
        hi : REAL;
    END_VAR
    lo := INT_TO_REAL(OUT_MIN);
    hi := INT_TO_REAL(OUT_MAX);
    IF NOT ENABLE THEN
        u := lo;
        e1 := 0.0;
        e2 := 0.0;
        OUT := 0;
        RETURN;
    END_IF;
    IF DIRECT THEN
        e0 := INT_TO_REAL(PV) - INT_TO_REAL(SP);
    ELSE
        e0 := INT_TO_REAL(SP) - INT_TO_REAL(PV);
    END_IF;
    kp_r := INT_TO_REAL(KP) * 0.01;
    IF TS > 0 THEN
        dterm := INT_TO_REAL(TD) * 10.0 / INT_TO_REAL(TS);
    ELSE
        dterm := 0.0;
    END_IF;
    IF TI <> 0 THEN
        u := u + kp_r * ((e0 - e1) + INT_TO_REAL(TS) / (10.0 * INT_TO_REAL(TI)) * e0
                         + dterm * (e0 - 2.0 * e1 + e2));
    ELSE
        u := kp_r * (e0 + dterm * (e0 - e1)) + 5000.0;
    END_IF;
    IF u < lo THEN
        u := lo;
    ELSIF u > hi THEN
        u := hi;
    END_IF;
    e2 := e1;
    e1 := e0;
    OUT := REAL_TO_INT(u);
END_FUNCTION_BLOCK
