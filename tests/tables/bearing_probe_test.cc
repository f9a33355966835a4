// bench/tables/bearing_probe on a real HDF5 calibration file and a real
// saved SVM: it refuses the SVM's own training set (the file itself, or a
// copy of it by its content hash) in one line naming the file, as `tables
// fit` does, and on a separate calibration set prints its JSON. Built only
// where benchmarks are (the asan preset builds none).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/catalog.h"
#include "datagen/dataset.h"
#include "models/colour_svm.h"
#include "tests/models/synthetic.h"
#include "tests/support/dataset_builder.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using actsee::testing::CommandResult;

class BearingProbeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto train = actsee::testing::Synthetic(240, 1);
    auto calib = actsee::testing::Synthetic(600, 2, /*noise=*/0.9);
    for (std::size_t r = 0; r < calib.rows(); r += 50) calib.merged[r] = 1;
    for (std::size_t r = 0; r < calib.rows(); ++r) {
      two_tone_ += calib.type[r] <= 1 && calib.merged[r] == 0;  // pink_blue, yellow_blue
    }
    train_ = dir_.File("train.h5");
    calib_ = dir_.File("calib.h5");
    actsee::datagen::WriteDataset(train_, actsee::testing::DatasetOf(train, 1));
    actsee::datagen::WriteDataset(calib_, actsee::testing::DatasetOf(calib, 2));
    const auto svm = actsee::models::ColourSvm::Fit(train.histogram, train.spec.histogram_size(),
                                                    train.type, 6, {});
    actsee::models::ModelProvenance p;
    p.feature_spec = train.spec;
    p.type_names = actsee::core::Catalog::Default().Names();
    p.training_data = {train_, train.rows(), actsee::datagen::ContentHash(train)};
    models_ = dir_.File("models");
    svm.Save(models_, p);
  }

  // The probe on `data`; stdout in out, stderr in err_.
  CommandResult Probe(const std::string& data) const {
    return actsee::testing::RunCommand(std::string(ACTSEE_BEARING_PROBE) + " --data " + data +
                                       " --models " + models_ + " 2>" + err_path_);
  }
  std::string Err() const { return actsee::testing::ReadFile(err_path_); }

  actsee::testing::TempDir dir_;
  std::string train_, calib_, models_, err_path_ = dir_.File("err.txt");
  std::size_t two_tone_ = 0;
};

TEST_F(BearingProbeTest, RefusesTheSvmsTrainingSetInOneLineNamingTheFile) {
  const CommandResult same = Probe(train_);
  EXPECT_EQ(same.exit_code, 2);
  EXPECT_EQ(same.out, "");
  std::string err = Err();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(err.rfind("bearing_probe: " + train_ + ": this is the file the SVM was trained on", 0),
            0u)
      << err;

  const std::string copy = dir_.File("copy.h5");
  fs::copy_file(train_, copy);
  const CommandResult copied = Probe(copy);
  EXPECT_EQ(copied.exit_code, 2);
  err = Err();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(copy + ": content hash "), std::string::npos) << err;
  EXPECT_NE(err.find("equals the SVM's training data"), std::string::npos) << err;
}

TEST_F(BearingProbeTest, PrintsItsJsonOnASeparateCalibrationSet) {
  const CommandResult r = Probe(calib_);
  ASSERT_EQ(r.exit_code, 0) << Err();
  EXPECT_EQ(Err(), "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["data"], calib_);
  EXPECT_EQ(j["two_tone_clusters"].get<std::size_t>(), two_tone_);
  ASSERT_GT(two_tone_, 0u);
  std::size_t counted = 0;  // the pooled and other levels' bands hold every cluster once
  for (const char* type : {"pink_blue", "yellow_blue"}) {
    for (const char* part : {"pooled", "other_thetas"}) {
      for (const auto& band : j[type][part]) counted += band["n"].get<std::size_t>();
    }
  }
  EXPECT_EQ(counted, two_tone_);
}

}  // namespace
