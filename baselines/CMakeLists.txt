# Every folder here with a CMakeLists.txt is a method (or a family of methods): its
# CMakeLists defines its library and appends it to the global property CCD_METHOD_LIBRARIES,
#   set_property(GLOBAL APPEND PROPERTY CCD_METHOD_LIBRARIES baselines_NAME)
# which experiments/ links into the method registry. Adding a method: its folder, and one
# entry in experiments/lib/method_registry.cpp (CONFIGURE_DEPENDS: the next build sees a new folder).
file(GLOB method_dirs CONFIGURE_DEPENDS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT method_dirs)
foreach(dir IN LISTS method_dirs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
