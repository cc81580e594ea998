
add_subdirectory(vision)
