# The tracker format fuzz_measurement_file reads its inputs with (TA-40 joints q1..q6).
delimiter: ";"
decimal: ","
position: [X, Y, Z]
position_unit: m
orientation: {type: euler, columns: [A, B, C], sequence: ZYX, unit: deg}
