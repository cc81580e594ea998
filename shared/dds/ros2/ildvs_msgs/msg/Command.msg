# Operator -> controller (/ildvs/command). Acknowledged in Status (ack_request_id, ack_result, ack_reason).
uint64 seq
int64 stamp_ns              # source timestamp, CLOCK_REALTIME [ns]; stale commands are rejected
uint64 request_id
string<=31 verb             # arm | start | stop | reset | set_scheme | set_target | set_desired
string<=255 args            # whitespace-separated arguments
string<=63 sender
