# dis_loopback: 1000 DIS entities (half straight, half turning) at the standard's heartbeat and
# thresholds from one process to a Listener on 127.0.0.1; prints loss and the PDU rate per entity
# against the dead-reckoning prediction.
add_executable(dis_loopback_bench dis_loopback_bench.cpp)
target_link_libraries(dis_loopback_bench PRIVATE avsim::dis Threads::Threads avsim_warnings)
