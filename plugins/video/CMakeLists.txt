# video.*: generic stages over videos, boxes and pixel tracks (grounding, past-track recovery).
bcse_add_plugin(bcse_video SOURCES video_stages.cpp)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(video_stages_test PLUGIN bcse_video SOURCES video_stages_test.cpp)
endif()
