// The Catch2 main shared by every unit-test binary (no MPI here: catch_discover_tests runs the
// binaries at build time to list their tests).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
