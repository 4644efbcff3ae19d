// Atomic outputs (architecture.md §4): temporary + rename, nothing left on failure.
#include "core/atomic_file.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace hanim;
using namespace hanim::test;

TEST(AtomicFile, WritesAndRefusesToOverwriteWithoutForce) {
  TempDir d;
  const std::string p = d.file("a.txt");
  writeFileAtomic(p, "one", false);
  EXPECT_EQ(readText(p), "one");
  EXPECT_THROW(writeFileAtomic(p, "two", false), std::runtime_error);
  EXPECT_EQ(readText(p), "one") << "an existing file is untouched";
  writeFileAtomic(p, "two", true);
  EXPECT_EQ(readText(p), "two");
  EXPECT_EQ(listDir(d.path()), std::vector<std::string>{"a.txt"}) << "no temporary left behind";
}

TEST(AtomicFile, OutputSetIsAllOrNothing) {
  TempDir d;
  writeText(d.file("b.txt"), "old");
  {
    OutputSet set(false);
    set.add(d.file("a.txt"), "new a");
    EXPECT_THROW(set.add(d.file("b.txt"), "new b"), std::runtime_error);  // exists, no --force
    // destroyed without commit: a.txt never appears
  }
  EXPECT_EQ(listDir(d.path()), std::vector<std::string>{"b.txt"});
  EXPECT_EQ(readText(d.file("b.txt")), "old");
  OutputSet set(true);
  set.add(d.file("a.txt"), "A");
  set.add(d.file("b.txt"), "B");
  set.commit();
  EXPECT_EQ(readText(d.file("a.txt")), "A");
  EXPECT_EQ(readText(d.file("b.txt")), "B");
  EXPECT_EQ(listDir(d.path()).size(), 2u);
}

TEST(AtomicFile, MissingFolderIsAClearError) {
  try {
    writeFileAtomic("/nonexistent-dir/x.txt", "x", false);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.txt"), std::string::npos);
  }
}
