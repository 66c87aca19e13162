CONNECTING SYSTEM src_drive " the lag driven by the source named src
u[src_lag] = y[src]
END
