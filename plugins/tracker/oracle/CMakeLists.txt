# tracker.oracle: true pixel tracks in simulation, through the ground-truth door.
bcse_add_plugin(bcse_tracker_oracle SOURCES oracle_tracker.cpp plugin.cpp)
