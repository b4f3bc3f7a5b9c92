#pragma once

#include <gtest/gtest.h>

// A test on freiburg-079, freiburg-campus or infinite-corridor, which a clone alone does not
// carry: without them (RBPF_HAVE_LARGE_LOGS 0) it is compiled as a disabled test, and configure
// lists it among the tests left out. Written at the start of a line, for that list.
#if RBPF_HAVE_LARGE_LOGS
#define LARGE_LOG_TEST(suite, name) TEST(suite, name)
#define LARGE_LOG_TEST_F(fixture, name) TEST_F(fixture, name)
#else
#define LARGE_LOG_TEST(suite, name) TEST(suite, DISABLED_##name)
#define LARGE_LOG_TEST_F(fixture, name) TEST_F(fixture, DISABLED_##name)
#endif
