// The pipeline's train driver (train/model_directory.h): the same dataset
// trained in two directories, with one and two threads, gives a model
// directory of the same bytes, whose manifest names the dataset by the
// name it was given and holds no time; a table fitted on each (the
// tables-fit stage's driver) is the same bytes too.
#include "train/model_directory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/error.h"
#include "core/shelf.h"
#include "datagen/dataset.h"
#include "tables/fit_driver.h"
#include "tests/models/synthetic.h"
#include "tests/support/dataset_builder.h"
#include "tests/support/temp_dir.h"

namespace actsee {
namespace {

namespace fs = std::filesystem;

// Every file below `dir`, by its relative path.
std::map<std::string, std::string> FilesOf(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    files[fs::relative(entry.path(), dir).generic_string()] =
        testing::ReadFile(entry.path().string());
  }
  return files;
}

// A run directory as the pipeline lays it out: data/train/train.h5 and
// data/calibration/calibration.h5, the same bytes in every run.
fs::path MakeRun(const fs::path& root, const std::string& name) {
  const fs::path run = root / name;
  fs::create_directories(run / "data" / "train");
  fs::create_directories(run / "data" / "calibration");
  datagen::WriteDataset((run / "data/train/train.h5").string(),
                        testing::DatasetOf(testing::Synthetic(240, 1), 1));
  datagen::WriteDataset((run / "data/calibration/calibration.h5").string(),
                        testing::DatasetOf(testing::Synthetic(900, 2, /*noise=*/0.9), 2));
  return run;
}

struct Trained {
  std::vector<std::string> progress;  // what the progress callback was told
  std::string table;                  // the fitted table's bytes
};

// Trains run/models with the pipeline's names, then fits run/tables/table.ptab.
Trained TrainAndFit(const fs::path& run, int threads) {
  Trained t;
  train::ModelDirectoryOptions o;
  o.data_path = (run / "data/train/train.h5").string();
  o.data_name = "data/train/train.h5";
  o.out_dir = (run / "models").string();
  o.type_names = core::Catalog::Default().Names();
  o.search_samples = 200;
  o.seed = 5;
  o.threads = threads;
  o.progress = [&t](double, const std::string& what) { t.progress.push_back(what); };
  train::TrainModelDirectory(o);

  tables::FitDriverOptions fo;
  fo.data_path = (run / "data/calibration/calibration.h5").string();
  fo.models_dir = (run / "models").string();
  fo.out_path = (run / "table.ptab").string();
  fo.data_name = "data/calibration/calibration.h5";
  fo.models_name = "models";
  fo.cross_validate = false;
  fo.look_pair_scenes = 0;
  fo.threads = threads;
  tables::FitTableFromFiles(fo, core::Catalog::Default(), core::Shelf{});
  t.table = testing::ReadFile(fo.out_path);
  return t;
}

TEST(ModelDirectoryTest, SameInputsInTwoDirectoriesGiveTheSameBytes) {
  testing::TempDir dir;
  const fs::path a = MakeRun(dir.path(), "a"), b = MakeRun(dir.path(), "b");
  const Trained ta = TrainAndFit(a, 1);
  const Trained tb = TrainAndFit(b, 2);

  const std::map<std::string, std::string> fa = FilesOf(a / "models"), fb = FilesOf(b / "models");
  for (const char* name : {"manifest.json", "colour_svm.model", "position_trees.yml",
                           "svm_grid.json", "svm_grid.png"}) {
    EXPECT_EQ(fa.count(name), 1u) << name;
  }
  ASSERT_EQ(fa.size(), fb.size());
  for (const auto& [name, bytes] : fa) {
    ASSERT_EQ(fb.count(name), 1u) << name;
    EXPECT_TRUE(bytes == fb.at(name)) << name << " differs between the two runs";
  }
  EXPECT_EQ(fa.at("manifest.json"), fb.at("manifest.json"));

  // The manifest names the dataset by its run-relative name and records
  // only figures the inputs fix.
  const nlohmann::json m = nlohmann::json::parse(fa.at("manifest.json"));
  for (const char* section : {"colour_svm", "position_regressor"}) {
    EXPECT_EQ(m.at(section).at("training_data").at("path"), "data/train/train.h5") << section;
  }
  std::vector<std::string> svm_metrics;
  for (const auto& [key, value] : m.at("colour_svm").at("metrics").items()) {
    svm_metrics.push_back(key);
  }
  EXPECT_EQ(svm_metrics, std::vector<std::string>{"cv_accuracy"});
  EXPECT_EQ(fa.at("manifest.json").find(a.string()), std::string::npos);

  // The times were told to the progress line instead.
  bool told = false;
  for (const std::string& what : ta.progress) told |= what.find(" s, refit ") != std::string::npos;
  EXPECT_TRUE(told);

  // So the tables fitted on them are the same bytes (model.manifest_hash).
  ASSERT_FALSE(ta.table.empty());
  EXPECT_TRUE(ta.table == tb.table) << "the two table.ptab files differ";
}

TEST(ModelDirectoryTest, WithoutANameTheManifestRecordsThePathAsGiven) {
  testing::TempDir dir;
  const std::string data = dir.File("train.h5");
  datagen::WriteDataset(data, testing::DatasetOf(testing::Synthetic(120, 3), 3));
  train::ModelDirectoryOptions o;
  o.data_path = data;
  o.out_dir = dir.File("models");
  o.type_names = core::Catalog::Default().Names();
  o.search_samples = 100;
  train::TrainModelDirectory(o);
  const nlohmann::json m =
      nlohmann::json::parse(testing::ReadFile(dir.File("models/manifest.json")));
  EXPECT_EQ(m.at("colour_svm").at("training_data").at("path"), data);

  o.type_names = {"only_one"};
  EXPECT_THROW(train::TrainModelDirectory(o), InputError);
}

}  // namespace
}  // namespace actsee
