# Pan target of Baxter's head, on /robot/head/command_head_pan.
float32 target               # radians
float32 speed_ratio          # 0 .. 1
uint8 enable_pan_request     # one of the REQUEST_PAN_ values

float32 MAX_SPEED_RATIO=1.0
float32 MIN_SPEED_RATIO=0.0
uint8 REQUEST_PAN_DISABLE=0
uint8 REQUEST_PAN_ENABLE=1
uint8 REQUEST_PAN_VOID=2
