# metric.event_track: the recovered event track P against the truth (evaluation).
bcse_add_plugin(bcse_metric_event_track SOURCES event_track_metric.cpp plugin.cpp)
