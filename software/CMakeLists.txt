# Host software: initialisation file, particle generation, float reference, host driver.

# The configuration is the bottom layer: software/config includes nothing of the project but
# itself, and nothing in it links anything. It is compiled with an include path that holds only
# config/ (a link to this directory's config/ in the build tree), so an include of anything above
# it (common/, reference/, sc_models/...) fails the build; the layers above see the whole of
# software/ through the interface include directory.
set(DEMVP_CONFIG_LAYER_DIR ${CMAKE_CURRENT_BINARY_DIR}/config_layer)
file(MAKE_DIRECTORY ${DEMVP_CONFIG_LAYER_DIR})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/config ${DEMVP_CONFIG_LAYER_DIR}/config SYMBOLIC)
add_library(demvp_config config/config.cpp config/record_layout.cpp)
target_include_directories(demvp_config PRIVATE ${DEMVP_CONFIG_LAYER_DIR}
                           INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# The output layer and the number parser of every executable (docs/robustness.md).
add_library(demvp_io io/output_set.cpp io/numbers.cpp)
target_include_directories(demvp_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demvp_io PUBLIC demvp_config Boost::program_options)

add_library(demvp_software
  common/physics.cpp
  scenario/scenario.cpp
  reference/reference.cpp
  host/cost_model.cpp
)
target_include_directories(demvp_software PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demvp_software PUBLIC demvp_config demvp_io Eigen3::Eigen)

# docs/configuration.md is generated from the parser's own key table.
add_executable(gen_config_doc tools/gen_config_doc.cpp)
target_link_libraries(gen_config_doc PRIVATE demvp_cli)


# The command-line front end of every executable (--help, --version, argument checks; cli/).
# version.cpp is written at every build (cli/version.cmake): the git commit of the tree built.
set(DEMVP_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/cli/version.cpp)
add_custom_target(demvp_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${DEMVP_VERSION_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/version.cmake
  BYPRODUCTS ${DEMVP_VERSION_CPP}
  COMMENT "" VERBATIM)
add_library(demvp_cli cli/front_end.cpp ${DEMVP_VERSION_CPP})
add_dependencies(demvp_cli demvp_version)
target_include_directories(demvp_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demvp_cli PUBLIC demvp_config Boost::program_options)
