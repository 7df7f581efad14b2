add_subdirectory(datasets)
add_subdirectory(lam)
