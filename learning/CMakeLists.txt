add_subdirectory(datasets)
