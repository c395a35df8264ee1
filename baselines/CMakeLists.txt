# Each baseline lives in its own folder with its own CMakeLists.txt.
add_subdirectory(fcl)
add_subdirectory(fast)
