// ColourSvm: accuracy on separable synthetic histograms, probabilities that
// are distributions, exact save/load round trips, byte-identical models for a
// seed, thread-safe prediction, and every malformed model file rejected.
#include "models/colour_svm.h"

#include <gtest/gtest.h>
#include <libsvm/svm.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "models/manifest.h"
#include "tests/models/synthetic.h"
#include "tests/support/error_of.h"
#include "tests/support/temp_dir.h"

namespace actsee::models {
namespace {

namespace fs = std::filesystem;
using testing::Synthetic;

std::vector<std::string> Names(int n) {
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) names.push_back("type" + std::to_string(i));
  return names;
}

ColourSvmOptions Opts(SvmKernel kernel, double log2_c, double log2_gamma) {
  ColourSvmOptions o;
  o.kernel = kernel;
  o.log2_c = log2_c;
  o.log2_gamma = log2_gamma;
  return o;
}

ColourSvm FitTable(const datagen::ClusterTable& t, const ColourSvmOptions& o, int num_types = 6) {
  return ColourSvm::Fit(t.histogram, t.spec.histogram_size(), t.type, num_types, o);
}

double Accuracy(const ColourSvm& svm, const datagen::ClusterTable& t) {
  int correct = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    correct += svm.Predict(t.histogram.data() + r * svm.width()) == t.type[r];
  }
  return static_cast<double>(correct) / t.rows();
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteAll(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

using ::actsee::testing::ErrorOf;

class ColourSvmTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = ::actsee::testing::MakeTempDirectory("actsee_svm_test"); }
  void TearDown() override { fs::remove_all(dir_); }

  ModelProvenance Provenance(const datagen::ClusterTable& t) {
    ModelProvenance p;
    p.feature_spec = t.spec;
    p.type_names = Names(6);
    p.training_data = {"synthetic.h5", t.rows(), "hash-of-synthetic"};
    p.metrics = {{"cv_accuracy", 0.99}};
    return p;
  }

  fs::path dir_;
};

TEST_F(ColourSvmTest, SeparableHistogramsAreClassifiedAndProbabilitiesSumToOne) {
  const auto train = Synthetic(240, 1);
  const auto test = Synthetic(600, 2);
  const ColourSvm svm = FitTable(train, {});
  EXPECT_GE(Accuracy(svm, test), 0.98);
  ASSERT_TRUE(svm.has_probability());
  int argmax_agrees = 0;
  const std::vector<double> p = svm.PredictProba(test);
  ASSERT_EQ(p.size(), test.rows() * 6);
  for (std::size_t r = 0; r < test.rows(); ++r) {
    double sum = 0;
    for (int k = 0; k < 6; ++k) {
      EXPECT_GE(p[r * 6 + k], 0.0);
      sum += p[r * 6 + k];
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
    const int argmax = static_cast<int>(std::max_element(p.begin() + r * 6, p.begin() + r * 6 + 6) -
                                        (p.begin() + r * 6));
    argmax_agrees += argmax == test.type[r];
  }
  EXPECT_GE(argmax_agrees, 0.97 * test.rows());
}

TEST_F(ColourSvmTest, EveryKernelLearnsTheSeparableProblem) {
  const auto train = Synthetic(240, 3);
  const auto test = Synthetic(300, 4);
  for (SvmKernel kernel : {SvmKernel::kRbf, SvmKernel::kLinear, SvmKernel::kRbfSqrt}) {
    ColourSvmOptions o;
    o.kernel = kernel;
    o.log2_c = 3;
    o.probability = false;
    const ColourSvm svm = FitTable(train, o);
    EXPECT_GE(Accuracy(svm, test), 0.97) << SvmKernelName(kernel);
    EXPECT_FALSE(svm.has_probability());
    EXPECT_EQ(ParseSvmKernel(SvmKernelName(kernel)), kernel);
  }
  EXPECT_FALSE(ParseSvmKernel("poly").has_value());
}

TEST_F(ColourSvmTest, UnscaledHistogramsKeepTheirValuesAndRoundTrip) {
  const auto train = Synthetic(240, 14, 0.4);
  const auto test = Synthetic(300, 15, 0.4);
  ColourSvmOptions o = Opts(SvmKernel::kRbf, 5, 2);
  o.min_max_scaling = false;
  const ColourSvm svm = FitTable(train, o);
  EXPECT_EQ(svm.scaling().min, std::vector<double>(32, 0.0));
  EXPECT_EQ(svm.scaling().max, std::vector<double>(32, 1.0));
  EXPECT_GE(Accuracy(svm, test), 0.97);
  svm.Save(dir_.string(), Provenance(train));
  const ColourSvm loaded = ColourSvm::Load(dir_.string());
  EXPECT_FALSE(loaded.options().min_max_scaling);
  EXPECT_EQ(loaded.PredictProba(test), svm.PredictProba(test));
  // Min-max scaling differs: it maps each bin's training range onto [0, 1].
  const ColourSvm scaled = FitTable(train, Opts(SvmKernel::kRbf, 5, 2));
  EXPECT_NE(scaled.scaling().max, svm.scaling().max);
}

TEST_F(ColourSvmTest, TypesAbsentFromTrainingGetProbabilityZero) {
  const auto train = Synthetic(150, 5, 0.25, std::vector<int>{0, 1, 3});
  const ColourSvm svm = FitTable(train, {});
  EXPECT_EQ(svm.trained_types().size(), 3u);
  const auto p = svm.PredictProba(train.histogram.data());
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[2], 0.0);
  EXPECT_EQ(p[4], 0.0);
  EXPECT_EQ(p[5], 0.0);
  EXPECT_NEAR(p[0] + p[1] + p[3], 1.0, 1e-12);
}

TEST_F(ColourSvmTest, SaveThenLoadPredictsIdenticallyOnAThousandInputs) {
  const auto train = Synthetic(240, 6, 0.6);
  const auto probe = Synthetic(1000, 7, 0.6);
  const ColourSvm svm = FitTable(train, Opts(SvmKernel::kRbfSqrt, 2, -1));
  svm.Save(dir_.string(), Provenance(train));
  ModelProvenance p;
  const ColourSvm loaded = ColourSvm::Load(dir_.string(), train.spec, &p);
  EXPECT_EQ(p.training_data.rows, train.rows());
  EXPECT_EQ(p.type_names, Names(6));
  EXPECT_EQ(loaded.options().kernel, SvmKernel::kRbfSqrt);
  EXPECT_EQ(loaded.num_support_vectors(), svm.num_support_vectors());
  EXPECT_EQ(loaded.ModelText(), svm.ModelText());
  const auto a = svm.PredictProba(probe);
  const auto b = loaded.PredictProba(probe);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
  for (std::size_t r = 0; r < probe.rows(); ++r) {
    ASSERT_EQ(svm.Predict(probe.histogram.data() + r * 32),
              loaded.Predict(probe.histogram.data() + r * 32));
  }
}

TEST_F(ColourSvmTest, LibsvmItselfReadsTheModelFile) {
  const auto train = Synthetic(200, 16, 0.6);
  const ColourSvm svm = FitTable(train, {});
  svm.Save(dir_.string(), Provenance(train));
  svm_model* model = svm_load_model((dir_ / "colour_svm.model").string().c_str());
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(svm_get_nr_class(model), 6);
  EXPECT_EQ(svm_get_nr_sv(model), svm.num_support_vectors());
  EXPECT_EQ(svm_check_probability_model(model), 1);
  svm_free_and_destroy_model(&model);
}

TEST_F(ColourSvmTest, SameSeedGivesAByteIdenticalModelFile) {
  const auto train = Synthetic(200, 8, 0.6);
  ColourSvmOptions o;
  o.seed = 77;
  FitTable(train, o).Save((dir_ / "a").string(), Provenance(train));
  FitTable(train, o).Save((dir_ / "b").string(), Provenance(train));
  o.seed = 78;
  FitTable(train, o).Save((dir_ / "c").string(), Provenance(train));
  const std::string a = ReadAll((dir_ / "a" / "colour_svm.model").string());
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, ReadAll((dir_ / "b" / "colour_svm.model").string()));
  EXPECT_EQ(ReadAll((dir_ / "a" / "manifest.json").string()),
            ReadAll((dir_ / "b" / "manifest.json").string()));
  // The seed reaches libsvm's probability fit: another seed, other probA/B.
  EXPECT_NE(a, ReadAll((dir_ / "c" / "colour_svm.model").string()));
}

TEST_F(ColourSvmTest, PredictionFromSeveralThreadsMatchesOneThread) {
  const auto train = Synthetic(200, 9, 0.6);
  const auto probe = Synthetic(400, 10, 0.6);
  const ColourSvm svm = FitTable(train, {});
  const std::vector<double> expected = svm.PredictProba(probe);
  std::vector<std::vector<double>> got(4);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&, k] { got[k] = svm.PredictProba(probe); });
  }
  for (auto& t : threads) t.join();
  for (const auto& g : got) EXPECT_EQ(g, expected);
}

TEST_F(ColourSvmTest, BadTrainingInputIsAnInputError) {
  auto t = Synthetic(60, 11);
  EXPECT_NE(ErrorOf([&] {
              ColourSvm::Fit(t.histogram, 31, t.type, 6, {});
            }).find("histogram: expected 60 x 31"),
            std::string::npos);
  const auto one = Synthetic(30, 12, 0.25, std::vector<int>{2});
  EXPECT_NE(ErrorOf([&] { FitTable(one, {}); }).find("one class only (type 2)"), std::string::npos);
  auto nan = t;
  nan.histogram[5] = std::nanf("");
  EXPECT_NE(ErrorOf([&] { FitTable(nan, {}); }).find("histogram[0][5]: not a finite number"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              FitTable(t, Opts(SvmKernel::kRbf, 99, 0));
            }).find("log2_c: must be in [-30, 30], got 99"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { FitTable(t, {}, 3); }).find("must be in [0, 3), got"), std::string::npos);
  auto big = t;
  big.spec.hue_bins = 16;
  const ColourSvm svm = FitTable(t, {});
  EXPECT_NE(
      ErrorOf([&] { svm.PredictProba(big); }).find("expects 32 bins per row, the table has 64"),
      std::string::npos);
}

class ColourSvmFileTest : public ColourSvmTest {
 protected:
  void SetUp() override {
    ColourSvmTest::SetUp();
    train_ = Synthetic(120, 13);
    FitTable(train_, {}).Save(dir_.string(), Provenance(train_));
    model_ = (dir_ / "colour_svm.model").string();
    manifest_ = (dir_ / "manifest.json").string();
  }
  std::string LoadError() const {
    return ErrorOf([&] { ColourSvm::Load(dir_.string(), train_.spec); });
  }
  datagen::ClusterTable train_;
  std::string model_, manifest_;
};

TEST_F(ColourSvmFileTest, TheSavedDirectoryLoads) { EXPECT_EQ(LoadError(), "(no InputError)"); }

TEST_F(ColourSvmFileTest, MissingFilesAreNamed) {
  fs::remove(model_);
  EXPECT_NE(LoadError().find("colour_svm.model: missing"), std::string::npos) << LoadError();
  fs::remove(manifest_);
  EXPECT_NE(LoadError().find("manifest.json: missing"), std::string::npos) << LoadError();
}

TEST_F(ColourSvmFileTest, ATruncatedOrEditedModelFileFailsItsHash) {
  const std::string bytes = ReadAll(model_);
  WriteAll(model_, bytes.substr(0, bytes.size() / 2));
  EXPECT_NE(LoadError().find("the file is corrupt or was replaced"), std::string::npos)
      << LoadError();
}

TEST_F(ColourSvmFileTest, MalformedModelTextIsRejectedWithTheLine) {
  const ColourSvm svm = ColourSvm::Load(dir_.string());
  const std::string text = svm.ModelText();
  auto parse = [&](const std::string& t) {
    return ErrorOf([&] {
      ColourSvm::FromModelText(t, "m.model", svm.width(), 6, svm.options(), svm.scaling());
    });
  };
  EXPECT_EQ(parse(text), "(no InputError)");
  const std::size_t two_thirds = text.find('\n', text.size() * 2 / 3) + 1;
  EXPECT_NE(parse(text.substr(0, two_thirds)).find("is missing: the file is truncated"),
            std::string::npos);
  const std::size_t header = text.find("label");
  EXPECT_NE(parse(text.substr(0, header)).find("no 'SV' line"), std::string::npos)
      << parse(text.substr(0, header));
  // Every cut before the last support vector's line is an InputError.
  const std::size_t last_line = text.rfind('\n', text.size() - 2) + 1;
  for (std::size_t cut = 0; cut < last_line; cut += 7) {
    ASSERT_NE(parse(text.substr(0, cut)), "(no InputError)") << "cut at " << cut;
  }
  std::string bad = text;
  bad.replace(bad.find("svm_type c_svc"), 14, "svm_type nu_svc");
  EXPECT_NE(parse(bad).find("m.model: line 1: svm_type: expected c_svc"), std::string::npos);
  bad = text;
  bad.replace(bad.find("nr_class 6"), 10, "nr_class x");
  EXPECT_NE(parse(bad).find("nr_class: expected an integer"), std::string::npos) << parse(bad);
  bad = text;
  const std::size_t sv = bad.find("SV\n") + 3;
  bad.insert(sv, "1e999 ");
  EXPECT_NE(parse(bad).find("not a finite number"), std::string::npos) << parse(bad);
  bad = text + "3:0.5\n";
  EXPECT_NE(parse(bad).find("text after the last support vector"), std::string::npos) << parse(bad);
  EXPECT_NE(parse("").find("no 'SV' line"), std::string::npos);
}

TEST_F(ColourSvmFileTest, MalformedManifestsNameTheField) {
  const std::string good = ReadAll(manifest_);
  WriteAll(manifest_, good.substr(0, good.size() / 2));
  EXPECT_NE(LoadError().find("manifest.json: not valid JSON"), std::string::npos) << LoadError();
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string m = good;
    const std::size_t at = m.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    m.replace(at, from.size(), to);
    WriteAll(manifest_, m);
  };
  edit("\"log2_c\": ", "\"log2_c\": \"big\", \"x\": ");
  EXPECT_NE(LoadError().find("manifest.json: colour_svm.log2_c: expected a number, got \"big\""),
            std::string::npos)
      << LoadError();
  edit("\"kernel\": \"rbf\"", "\"kernel\": \"poly\"");
  EXPECT_NE(LoadError().find("colour_svm.kernel: expected one of rbf, linear, rbf-sqrt"),
            std::string::npos)
      << LoadError();
  edit("\"input_width\": 32", "\"input_width\": 31");
  EXPECT_NE(
      LoadError().find("colour_svm.input_width: expected the feature spec's histogram size 32"),
      std::string::npos)
      << LoadError();
  edit("\"format_version\": 2", "\"format_version\": 7");
  EXPECT_NE(LoadError().find("format_version: expected 2, got 7"), std::string::npos)
      << LoadError();
  edit("\"format_version\": 2", "\"format_version\": 1");  // the nonstandard hash of version 1
  EXPECT_NE(
      LoadError().find(
          "format_version 1: written by an older actsee whose file hashes used a nonstandard"),
      std::string::npos)
      << LoadError();
  edit("\"occupancy_nz\": 2",
       "\"occupancy_nz\": 1000000");  // each field in [1, 1e6], yet out of bounds
  EXPECT_NE(LoadError().find(
                "feature_spec: expected a feature spec within its bounds (occupancy_nz: 1000000 "
                "outside 1..64)"),
            std::string::npos)
      << LoadError();
  edit("\"rows\": 120", "\"rows\": -4");
  EXPECT_NE(LoadError().find("colour_svm.training_data.rows: expected an integer >= 0"),
            std::string::npos)
      << LoadError();
}

TEST(ModelFileHash, IsTheStandardFnv1a64) {
  EXPECT_EQ(internal::ContentHash(""), "fnv1a64:cbf29ce484222325");
  EXPECT_EQ(internal::ContentHash("a"), "fnv1a64:af63dc4c8601ec8c");
}

TEST_F(ColourSvmFileTest, AFeatureSpecMismatchNamesTheField) {
  datagen::FeatureSpec other = train_.spec;
  other.hue_bins = 16;
  EXPECT_NE(ErrorOf([&] { ColourSvm::Load(dir_.string(), other); })
                .find("feature spec does not match the data: feature_spec.hue_bins: model has 8, "
                      "data has 16"),
            std::string::npos);
  other = train_.spec;
  other.occupancy_voxel_cm = 2.0;
  EXPECT_NE(ErrorOf([&] {
              ColourSvm::Load(dir_.string(), other);
            }).find("feature_spec.occupancy_voxel_cm: model has 1.5, data has 2"),
            std::string::npos);
  other = train_.spec;
  other.colour_space = "Lab";
  EXPECT_EQ(FeatureSpecDifference(train_.spec, other),
            "feature_spec.colour_space: model has HSV, data has Lab");
  EXPECT_EQ(FeatureSpecDifference(train_.spec, train_.spec), "");
}

}  // namespace
}  // namespace actsee::models
