(* Inverse kinematics of the 3-joint elbow arm with the corrected formulas of
   reference/plant.md section 1.3, in centimetres and degrees.

   The HMI gives the tool point in the HMI frame; the seed's PLC shifts it to the base frame with
   Y1 := Y0 + 9.3 cm. The gripper is horizontal and points radially (G_L = 16.5 cm), so the wrist
   centre is the tool point moved G_L towards the base axis. Only the front, elbow-up solution
   is used (theta3 < 0 with these frames, every range the seed quotes); a target that needs the
   back solution, lies outside the annulus the links can reach, or needs an angle outside the
   joint limits (the Table 2.2 stops less a safety margin) is refused with a status code. *)
FUNCTION ArcTan2 : REAL
    (* The angle of the point (X, Y), in radians, (-pi, pi]; IEC 2nd edition has ATAN only. *)
    VAR_INPUT
        Y : REAL;
        X : REAL;
    END_VAR
    VAR CONSTANT
        PI_R : REAL := 3.14159265;
        HALF_PI : REAL := 1.57079633;
    END_VAR
    IF X > 0.0 THEN
        ArcTan2 := ATAN(Y / X);
    ELSIF X < 0.0 THEN
        IF Y >= 0.0 THEN
            ArcTan2 := ATAN(Y / X) + PI_R;
        ELSE
            ArcTan2 := ATAN(Y / X) - PI_R;
        END_IF;
    ELSIF Y > 0.0 THEN
        ArcTan2 := HALF_PI;
    ELSIF Y < 0.0 THEN
        ArcTan2 := -HALF_PI;
    ELSE
        ArcTan2 := 0.0;
    END_IF;
END_FUNCTION

FUNCTION_BLOCK InverseKinematics
    VAR_INPUT
        X : REAL;           (* tool point, HMI frame, cm *)
        Y : REAL;
        Z : REAL;
    END_VAR
    VAR_OUTPUT
        THETA1 : REAL;      (* joint angles, degrees *)
        THETA2 : REAL;
        THETA3 : REAL;
        CODE : INT;         (* 0 reachable, 1 outside the workspace, 2 outside the joint limits *)
    END_VAR
    VAR CONSTANT
        D1 : REAL := 27.235;        (* shoulder height, cm (%KF233 in m) *)
        A2 : REAL := 26.04;         (* upper arm, cm (%KF240) *)
        A3 : REAL := 25.0;          (* forearm to wrist centre, cm (%KF244) *)
        G_L : REAL := 16.5;         (* gripper length, cm (%KF90) *)
        Y_OFFSET : REAL := 9.3;     (* HMI frame to base frame along y, cm *)
        RAD_TO_DEG_K : REAL := 57.2957795;
        (* joint limits: the seed's Table 2.2 stops less 3, 3 and 5 degrees of margin *)
        J1_MIN : REAL := -64.0;
        J1_MAX : REAL := 110.0;
        J2_MIN : REAL := -42.0;
        J2_MAX : REAL := 42.0;
        J3_MIN : REAL := -130.0;
        J3_MAX : REAL := -50.0;
    END_VAR
    VAR
        xb, yb, rt, xc, yc, r, s, d, c3, s3 : REAL;
    END_VAR
    THETA1 := 0.0;
    THETA2 := 0.0;
    THETA3 := 0.0;
    xb := X;
    yb := Y + Y_OFFSET;
    rt := SQRT(xb * xb + yb * yb);
    IF rt <= G_L THEN
        CODE := 1;    (* the gripper cannot point radially at the target *)
        RETURN;
    END_IF;
    xc := xb - G_L * xb / rt;
    yc := yb - G_L * yb / rt;
    r := SQRT(xc * xc + yc * yc);
    s := Z - D1;
    d := (r * r + s * s - A2 * A2 - A3 * A3) / (2.0 * A2 * A3);
    IF d > 1.0 OR d < -1.0 THEN
        CODE := 1;
        RETURN;
    END_IF;
    c3 := d;
    s3 := -SQRT(1.0 - d * d);     (* elbow up *)
    THETA1 := ArcTan2(Y := yc, X := xc) * RAD_TO_DEG_K;
    THETA3 := ArcTan2(Y := s3, X := c3) * RAD_TO_DEG_K;
    THETA2 := (ArcTan2(Y := s, X := r) - ArcTan2(Y := A3 * s3, X := A2 + A3 * c3)) * RAD_TO_DEG_K;
    IF THETA1 < J1_MIN OR THETA1 > J1_MAX OR THETA2 < J2_MIN OR THETA2 > J2_MAX
            OR THETA3 < J3_MIN OR THETA3 > J3_MAX THEN
        CODE := 2;
    ELSE
        CODE := 0;
    END_IF;
END_FUNCTION_BLOCK
