# One library with all the physics and I/O; the executable is only the CLI.
file(GLOB_RECURSE IMPACTDEM_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fewbody/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bed/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/study/*.cpp)
add_library(impactdem_core STATIC ${IMPACTDEM_LIB_SOURCES})
target_include_directories(impactdem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The bed's pair kernel on wider vectors (bed/pair_kernel.hpp): only these two
# files get ISA flags; the code chooses at run time what the CPU supports, so
# the build stays portable. Bitwise the same results on every path. (-mfma
# only because Eigen's headers refuse -mavx512f without it; with
# -ffp-contract=off GCC emits no FMA for our expressions — checked with
# objdump, docs/performance.md; GCC 12's simd header warns spuriously
# there about its masked sqrt.)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/bed/pair_kernel_avx2.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/bed/pair_kernel_avx512.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx512f;-mfma;-Wno-maybe-uninitialized")
  target_compile_definitions(impactdem_core PRIVATE IMPACTDEM_X86_KERNELS=1)
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/bed/pair_kernel.cpp
  PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")  # the same, with IMPACTDEM_NATIVE
target_compile_definitions(impactdem_core PUBLIC
  IMPACTDEM_VERSION="${PROJECT_VERSION}"
  IMPACTDEM_GIT="${IMPACTDEM_GIT}"
  IMPACTDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMPACTDEM_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}"
  IMPACTDEM_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
target_link_libraries(impactdem_core PUBLIC
  SUNDIALS::arkode SUNDIALS::nvecserial Eigen3::Eigen GSL::gsl
  tomlplusplus::tomlplusplus CLI11::CLI11 nlohmann_json::nlohmann_json
  OpenMP::OpenMP_CXX)

file(GLOB IMPACTDEM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(impactdem ${IMPACTDEM_CLI_SOURCES})
target_link_libraries(impactdem PRIVATE impactdem_core)
