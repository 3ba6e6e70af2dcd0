add_subdirectory(shade)
