# HDF5 demonstration datasets (robomimic/LIBERO layout) shared by the simulators.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json REQUIRED)

add_library(anyact_datasets STATIC hdf5_io.cc hdf5_dataset.cc env_args.cc latent_labels.cc
            patch_features.cc)
target_include_directories(anyact_datasets PUBLIC ${PROJECT_SOURCE_DIR})
# Plain paths rather than the directory-scoped HDF5::HDF5 target so consumers elsewhere (tests
# that inspect files with the C API) get HDF5's headers and libraries too.
target_include_directories(anyact_datasets SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(anyact_datasets PUBLIC ${HDF5_C_DEFINITIONS})
target_link_libraries(anyact_datasets PUBLIC anyact_core ${HDF5_C_LIBRARIES}
                      PRIVATE nlohmann_json::nlohmann_json)
anyact_warnings(anyact_datasets)
