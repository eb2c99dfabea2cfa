# dis (avsim::dis): IEEE 1278.1-2012 (DIS version 7) Entity State PDUs: encode/decode, dead
# reckoning (sender thresholds and heartbeat, receiver extrapolation), WGS-84 geodesy for the
# world frame, and a small UDP socket. Depends on nothing else of avsim's.
avsim_add_library(NAME dis)
target_link_libraries(dis PRIVATE Eigen3::Eigen)
