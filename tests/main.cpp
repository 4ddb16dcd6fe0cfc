// Catch2 v2 entry point for the whole suite (one translation unit only).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
