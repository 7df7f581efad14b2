# The wire types, generated at build time for both vendors from the one IDL file.
set(idl_file ${CMAKE_CURRENT_SOURCE_DIR}/anyact.idl)

# Fast DDS: fastddsgen, no -typeobject (Cyclone rejects Fast DDS's TYPE_INFORMATION).
find_program(FASTDDSGEN fastddsgen REQUIRED)
set(fast_dir ${CMAKE_CURRENT_BINARY_DIR}/fastdds/idl)
set(fast_sources ${fast_dir}/anyact.cxx ${fast_dir}/anyactPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${fast_sources} ${fast_dir}/anyact.h ${fast_dir}/anyactPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fast_dir}
  COMMAND ${FASTDDSGEN} -replace -d ${fast_dir} ${idl_file} > /dev/null
  DEPENDS ${idl_file}
  COMMENT "fastddsgen anyact.idl")
add_library(anyact_wire_fastdds STATIC ${fast_sources})
target_include_directories(anyact_wire_fastdds PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/fastdds)
target_link_libraries(anyact_wire_fastdds PUBLIC fastrtps fastcdr)
target_compile_options(anyact_wire_fastdds PRIVATE -w)

# Cyclone DDS: idlc, final extensibility, no type information in the descriptors.
idlc_generate(TARGET anyact_wire_cyclonedds_gen FILES ${idl_file} DEFAULT_EXTENSIBILITY final
              NO_TYPE_INFO WARNINGS no-implicit-extensibility)
add_library(anyact_wire_cyclonedds STATIC)
target_link_libraries(anyact_wire_cyclonedds PUBLIC anyact_wire_cyclonedds_gen CycloneDDS::ddsc)
