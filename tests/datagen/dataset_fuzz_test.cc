// A seeded mutation fuzzer of the dataset reader (slow label):
// every corruption of a valid file (bytes replaced, ranges zeroed, the file
// cut short) must read or be refused with an InputError, never another
// exception or a crash. GCC-built: it runs where libFuzzer does not.
// Disabled: libhdf5 crashes on one of its inputs (below).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "core/error.h"
#include "datagen/dataset.h"
#include "tests/models/synthetic.h"
#include "tests/support/dataset_builder.h"
#include "tests/support/temp_dir.h"

namespace actsee::datagen {
namespace {

constexpr int kInputs = 3000;

std::string Mutate(std::string s, std::mt19937_64& rng) {
  auto at = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng() % n); };
  switch (rng() % 4) {
    case 0:  // a few bytes replaced
      for (int k = 1 + static_cast<int>(rng() % 8); k > 0; --k)
        s[at(s.size())] = static_cast<char>(rng());
      break;
    case 1: {  // a range zeroed or set to 0xff
      const std::size_t i = at(s.size()), n = std::min<std::size_t>(1 + at(64), s.size() - i);
      s.replace(i, n, n, rng() % 2 ? '\0' : '\xff');
      break;
    }
    case 2:  // cut short
      s.resize(at(s.size()));
      break;
    default:  // one bit flipped in the first 4 KiB (superblock, root group, headers)
      s[at(std::min<std::size_t>(s.size(), 4096))] ^= static_cast<char>(1u << (rng() % 8));
  }
  return s;
}

// DISABLED: libhdf5 1.10.8 itself crashes on some of these corruptions,
// inside calls the reader cannot check before. The reader now refuses the
// two faults this test first hit (a corrupt datatype size: heap overflow in
// H5Dread -> H5D__scatgath_read -> H5VM_memcpyvv; a chunk stored without
// its deflate step yet shorter than the chunk), but a later input of this
// seed zeroes a chunk dimension in a layout message and H5Dopen2 divides by
// it (SIGFPE in H5D__chunk_set_info) before any check can run.
// docs/dataset.md says what holds; the libFuzzer targets in bench/fuzz fuzz
// the reader where libhdf5 holds. Run with --gtest_also_run_disabled_tests
// to reproduce.
TEST(DatasetReaderFuzz, DISABLED_EveryCorruptionReadsOrIsAnInputError) {
  testing::TempDir dir;
  const std::string good = dir.File("good.h5");
  WriteDataset(good, testing::DatasetOf(testing::Synthetic(40, 3)));
  const std::string bytes = testing::ReadFile(good);
  ASSERT_GT(bytes.size(), 1000u);
  const std::string path = dir.File("fuzz.h5");
  std::mt19937_64 rng(17);
  int read = 0, refused = 0, failures = 0;
  for (int n = 0; n < kInputs && failures < 5; ++n) {
    const std::string corrupt = Mutate(bytes, rng);
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(corrupt.data(), corrupt.size());
    try {
      ReadDataset(path);
      ++read;
    } catch (const InputError& e) {
      ++refused;
      if (std::string(e.what()).find('\n') != std::string::npos) {
        ADD_FAILURE() << "input " << n << ": a message of two lines: " << e.what();
        ++failures;
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "input " << n << ": not an InputError: " << e.what();
      ++failures;
    }
  }
  EXPECT_GT(refused, kInputs / 4);
}

}  // namespace
}  // namespace actsee::datagen
