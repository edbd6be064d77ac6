#include "event_track_metric.hpp"

static void register_stages(bcse::Registrar& r) {
  r.add<bcse::metric_event_track::EventTrackMetric>(bcse::metric_event_track::EventTrackMetric::spec());
}

BCSE_PLUGIN("bcse_metric_event_track", "1.0.0", register_stages)
