# Every folder plugins/<role>/<name>/ (or plugins/<name>/) with a CMakeLists.txt is a plugin.
file(GLOB_RECURSE plugin_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS */CMakeLists.txt)
list(SORT plugin_lists)
foreach(f ${plugin_lists})
  get_filename_component(dir ${f} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
