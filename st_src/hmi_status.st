(* Status: the HMI's view of the controller, written last in the scan.

   STATES_0_15 (%MW0) and STATES_16_21 (%MW1) carry the step flags as bits, as the seed's
   Magelis screen read them (STATE0..15 = %MW0 bits 0..15, STATE16..21 = %MW1 bits 0..5);
   PHASE is the pick-and-place step; START, MOVE_CMD and STOP are requests that the PLC clears
   after the scan that saw them (a request that arrives while a cycle runs is ignored). *)
FUNCTION FlagBit : WORD
    VAR_INPUT
        FLAG : BOOL;
        BIT : INT;
    END_VAR
    IF FLAG THEN
        FlagBit := SHL(WORD#1, BIT);
    ELSE
        FlagBit := WORD#0;
    END_IF;
END_FUNCTION

PROGRAM HmiStatus
    VAR_EXTERNAL
        ST0, ST1, ST2, ST3, ST4, ST5, ST6, ST7, ST8, ST9, ST10 : BOOL;
        ST11, ST12, ST13, ST14, ST15, ST16, ST17, ST18, ST19, ST20, ST21 : BOOL;
        PH_CHECK, PH_PICK, PH_CLOSE, PH_PLACE, PH_OPEN, PH_REST, PH_DONE, PH_MOVE : BOOL;
        STATES_0_15, STATES_16_21 : WORD;
        START, MOVE_CMD, STOP, FAULT_ACTIVE : BOOL;
        CTRL_STATUS, PHASE, CYCLES : INT;
    END_VAR
    STATES_0_15 := FlagBit(ST0, 0) OR FlagBit(ST1, 1) OR FlagBit(ST2, 2) OR FlagBit(ST3, 3)
        OR FlagBit(ST4, 4) OR FlagBit(ST5, 5) OR FlagBit(ST6, 6) OR FlagBit(ST7, 7)
        OR FlagBit(ST8, 8) OR FlagBit(ST9, 9) OR FlagBit(ST10, 10) OR FlagBit(ST11, 11)
        OR FlagBit(ST12, 12) OR FlagBit(ST13, 13) OR FlagBit(ST14, 14) OR FlagBit(ST15, 15);
    STATES_16_21 := FlagBit(ST16, 0) OR FlagBit(ST17, 1) OR FlagBit(ST18, 2) OR FlagBit(ST19, 3)
        OR FlagBit(ST20, 4) OR FlagBit(ST21, 5);
    IF PH_CHECK THEN
        PHASE := 1;
    ELSIF PH_PICK THEN
        PHASE := 2;
    ELSIF PH_CLOSE THEN
        PHASE := 3;
    ELSIF PH_PLACE THEN
        PHASE := 4;
    ELSIF PH_OPEN THEN
        PHASE := 5;
    ELSIF PH_REST THEN
        PHASE := 6;
    ELSIF PH_DONE THEN
        PHASE := 7;
    ELSIF PH_MOVE THEN
        PHASE := 8;
    ELSE
        PHASE := 0;
    END_IF;
    IF PH_DONE THEN
        CYCLES := CYCLES + 1;
        CTRL_STATUS := 2;
    END_IF;
    IF STOP THEN
        CTRL_STATUS := 50;
    END_IF;
    IF FAULT_ACTIVE THEN
        CTRL_STATUS := 60;
    END_IF;
    IF ST21 AND PH_MOVE THEN
        CTRL_STATUS := 2;
    END_IF;
    START := FALSE;
    MOVE_CMD := FALSE;
    STOP := FALSE;
END_PROGRAM
