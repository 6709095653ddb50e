#pragma once
// The solver build: the project's version and the commit the binary was built from, "-dirty"
// when the source tree had changes not committed. Both are inputs of a run's hash (docs/cases.md,
// "Which runs are reused"). Defined in the generated version.cpp, which cmake/version.cmake
// rewrites at every build when they change, not only when cmake configures.
namespace nappe {
extern const char* const kVersion;
extern const char* const kGitCommit;
}  // namespace nappe
