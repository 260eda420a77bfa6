add_subdirectory(drogue)
