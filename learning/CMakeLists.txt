add_subdirectory(datasets)
add_subdirectory(lam)
add_subdirectory(policy)
add_subdirectory(decoders)
