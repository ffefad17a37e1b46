#pragma once
// Where tests find data: the project's data/ and the shared Nori data beside the project.
// Tests that need the shared data call WF_REQUIRE_NORI() first: it skips with a message when
// ../shared/nori is absent (a user's clone), and runs in CI where it is present.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace wf::test {

inline std::string NoriDir() { return NORI_SHARED_DIR; }
inline std::string DataDir() { return PROJECT_DATA_DIR; }
/// The ETH Zurich edition's scenes, beside Nori's (../shared/nori-eth).
inline std::string EthDir() { return NoriDir() + "/../nori-eth"; }
inline bool HaveNori() { return std::filesystem::is_directory(NoriDir() + "/scenes"); }

}  // namespace wf::test

#define WF_REQUIRE_NORI()                                                              \
  do {                                                                                 \
    if (!::wf::test::HaveNori())                                                       \
      GTEST_SKIP() << "shared Nori data not found at " << ::wf::test::NoriDir()        \
                   << " (only CI and developer machines have it)";                     \
  } while (0)
