// ColourSvm on libsvm 3.24: training, prediction and the options. The
// trained model's arrays are copied into vectors this object owns (libsvm's
// own model points into the training problem's memory; colour_svm_impl.h);
// the model text is written and parsed in colour_svm_text.cc.
#include "models/colour_svm.h"

#include <fmt/format.h>
#include <libsvm/svm.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <set>

#include "core/error.h"
#include "models/colour_svm_impl.h"

namespace actsee::models {
namespace {

using internal::IsRbf;
using internal::SilenceLibsvm;
using internal::Transform;

void SilentPrint(const char*) {}

// libsvm prints through one global hook and shuffles its probability fit with
// the C library's rand(): both are process-wide, so every training that may
// call rand() holds this mutex around srand() + svm_train().
std::mutex& LibsvmRandMutex() {
  static std::mutex mutex;
  return mutex;
}

// Fit's checks of its input; returns the types present.
std::set<int> CheckTrainingInput(const std::vector<float>& histograms, int width,
                                 const std::vector<std::int32_t>& types, int num_types,
                                 const ColourSvmOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("colour SVM options: " + why);
  if (width <= 0)
    throw InputError(fmt::format("colour SVM: histogram width must be > 0, got {}", width));
  if (num_types < 2)
    throw InputError(fmt::format("colour SVM: num_types must be >= 2, got {}", num_types));
  if (!options.class_weights.empty() &&
      static_cast<int>(options.class_weights.size()) != num_types) {
    throw InputError(fmt::format("colour SVM options: class_weights: expected {} entries, got {}",
                                 num_types, options.class_weights.size()));
  }
  const std::size_t rows = types.size();
  if (rows == 0) throw InputError("colour SVM: no training rows");
  if (histograms.size() != rows * static_cast<std::size_t>(width)) {
    throw InputError(fmt::format("colour SVM: histogram: expected {} x {} values, got {}", rows,
                                 width, histograms.size()));
  }
  std::set<int> present;
  for (std::size_t r = 0; r < rows; ++r) {
    if (types[r] < 0 || types[r] >= num_types) {
      throw InputError(
          fmt::format("colour SVM: type[{}]: must be in [0, {}), got {}", r, num_types, types[r]));
    }
    present.insert(types[r]);
  }
  if (present.size() < 2) {
    throw InputError(fmt::format(
        "colour SVM: the training rows hold one class only (type {}); need at least two",
        *present.begin()));
  }
  for (std::size_t i = 0; i < histograms.size(); ++i) {
    if (!std::isfinite(histograms[i])) {
      throw InputError(
          fmt::format("colour SVM: histogram[{}][{}]: not a finite number", i / width, i % width));
    }
  }
  return present;
}

// Per column, the min and max of the transformed training values
// (min_max_scaling), or [0, 1] (values kept as they are).
FeatureScaling ScalingOf(const std::vector<float>& histograms, int width,
                         const ColourSvmOptions& options) {
  FeatureScaling scaling;
  if (!options.min_max_scaling) {
    scaling.min.assign(width, 0.0);
    scaling.max.assign(width, 1.0);
    return scaling;
  }
  scaling.min.assign(width, 0.0);
  scaling.max.assign(width, 0.0);
  const std::size_t rows = histograms.size() / static_cast<std::size_t>(width);
  for (std::size_t r = 0; r < rows; ++r) {
    const float* h = histograms.data() + r * width;
    for (int c = 0; c < width; ++c) {
      const double v = Transform(options.kernel, h[c]);
      if (r == 0 || v < scaling.min[c]) scaling.min[c] = v;
      if (r == 0 || v > scaling.max[c]) scaling.max[c] = v;
    }
  }
  return scaling;
}

// libsvm's parameters for the options, with the class weights of the types
// present (param points into weight_label and weight).
struct LibsvmParameter {
  std::vector<int> weight_label;
  std::vector<double> weight;
  svm_parameter param{};

  LibsvmParameter(const ColourSvmOptions& options, const std::set<int>& present) {
    for (int t : present) {
      if (!options.class_weights.empty() && options.class_weights[t] != 1.0) {
        weight_label.push_back(t);
        weight.push_back(options.class_weights[t]);
      }
    }
    param.svm_type = C_SVC;
    param.kernel_type = IsRbf(options.kernel) ? RBF : LINEAR;
    param.gamma = IsRbf(options.kernel) ? std::exp2(options.log2_gamma) : 0.0;
    param.cache_size = options.cache_mb;
    param.eps = options.tolerance;
    param.C = std::exp2(options.log2_c);
    param.nr_weight = static_cast<int>(weight.size());
    param.weight_label = weight_label.empty() ? nullptr : weight_label.data();
    param.weight = weight.empty() ? nullptr : weight.data();
    param.shrinking = 1;
    param.probability = options.probability ? 1 : 0;
  }
  LibsvmParameter(const LibsvmParameter&) = delete;
  LibsvmParameter& operator=(const LibsvmParameter&) = delete;
};

}  // namespace

namespace internal {

void SilenceLibsvm() {
  static std::once_flag once;
  std::call_once(once, [] {
    // PCL's libpcl_ml exports an older libsvm under the same names; calling
    // it with 3.24's struct layout crashes (models/CMakeLists.txt).
    ACTSEE_DEMAND(
        libsvm_version == LIBSVM_VERSION,
        "libsvm symbols resolve to another libsvm (PCL's libpcl_ml?): link libsvm.a whole");
    svm_set_print_string_function(&SilentPrint);
  });
}

}  // namespace internal

const char* SvmKernelName(SvmKernel kernel) {
  switch (kernel) {
    case SvmKernel::kRbf:
      return "rbf";
    case SvmKernel::kLinear:
      return "linear";
    case SvmKernel::kRbfSqrt:
      return "rbf-sqrt";
  }
  return "?";
}

std::optional<SvmKernel> ParseSvmKernel(const std::string& name) {
  for (SvmKernel k : {SvmKernel::kRbf, SvmKernel::kLinear, SvmKernel::kRbfSqrt}) {
    if (name == SvmKernelName(k)) return k;
  }
  return std::nullopt;
}

bool ColourSvmOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (!std::isfinite(log2_c) || log2_c < -30 || log2_c > 30) {
    return fail(fmt::format("log2_c: must be in [-30, 30], got {}", log2_c));
  }
  if (!std::isfinite(log2_gamma) || log2_gamma < -30 || log2_gamma > 30) {
    return fail(fmt::format("log2_gamma: must be in [-30, 30], got {}", log2_gamma));
  }
  for (std::size_t i = 0; i < class_weights.size(); ++i) {
    if (!std::isfinite(class_weights[i]) || class_weights[i] <= 0) {
      return fail(fmt::format("class_weights[{}]: must be > 0, got {}", i, class_weights[i]));
    }
  }
  if (!std::isfinite(tolerance) || tolerance <= 0) {
    return fail(fmt::format("tolerance: must be > 0, got {}", tolerance));
  }
  if (!std::isfinite(cache_mb) || cache_mb <= 0) {
    return fail(fmt::format("cache_mb: must be > 0, got {}", cache_mb));
  }
  return true;
}

ColourSvm::ColourSvm() = default;
ColourSvm::~ColourSvm() = default;
ColourSvm::ColourSvm(ColourSvm&&) noexcept = default;
ColourSvm& ColourSvm::operator=(ColourSvm&&) noexcept = default;

ColourSvm ColourSvm::Fit(const std::vector<float>& histograms, int width,
                         const std::vector<std::int32_t>& types, int num_types,
                         const ColourSvmOptions& options) {
  const std::set<int> present = CheckTrainingInput(histograms, width, types, num_types, options);
  const std::size_t rows = types.size();
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->width = width;
  impl->num_types = num_types;
  impl->scaling = ScalingOf(histograms, width, options);
  impl->KeepColumns();

  std::vector<svm_node> storage;
  std::vector<std::size_t> offsets(rows);
  std::vector<svm_node> row;
  for (std::size_t r = 0; r < rows; ++r) {
    impl->Nodes(histograms.data() + r * width, &row);
    offsets[r] = storage.size();
    storage.insert(storage.end(), row.begin(), row.end());
  }
  std::vector<svm_node*> x(rows);
  std::vector<double> y(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    x[r] = storage.data() + offsets[r];
    y[r] = types[r];
  }
  svm_problem problem{};
  problem.l = static_cast<int>(rows);
  problem.y = y.data();
  problem.x = x.data();
  const LibsvmParameter parameter(options, present);
  if (const char* error = svm_check_parameter(&problem, &parameter.param)) {
    throw InputError(std::string("colour SVM: libsvm rejects the parameters: ") + error);
  }

  SilenceLibsvm();
  svm_model* trained = nullptr;
  if (options.probability) {
    std::lock_guard<std::mutex> lock(LibsvmRandMutex());
    std::srand(static_cast<unsigned>(options.seed ^ (options.seed >> 32)));
    trained = svm_train(&problem, &parameter.param);
  } else {
    trained = svm_train(&problem, &parameter.param);  // no rand() without probabilities
  }
  ACTSEE_DEMAND(trained != nullptr, "svm_train returned no model");
  impl->CopyFrom(*trained);
  svm_free_and_destroy_model(&trained);

  ColourSvm svm;
  svm.impl_ = std::move(impl);
  return svm;
}

bool ColourSvm::trained() const { return impl_ != nullptr; }
int ColourSvm::width() const { return impl_ ? impl_->width : 0; }
int ColourSvm::num_types() const { return impl_ ? impl_->num_types : 0; }
bool ColourSvm::has_probability() const { return impl_ && !impl_->prob_a.empty(); }
const ColourSvmOptions& ColourSvm::options() const {
  ACTSEE_DEMAND(impl_ != nullptr, "ColourSvm is not trained");
  return impl_->options;
}
const FeatureScaling& ColourSvm::scaling() const {
  ACTSEE_DEMAND(impl_ != nullptr, "ColourSvm is not trained");
  return impl_->scaling;
}
int ColourSvm::num_support_vectors() const { return impl_ ? impl_->total_sv : 0; }
std::vector<int> ColourSvm::trained_types() const {
  return impl_ ? impl_->label : std::vector<int>{};
}

int ColourSvm::Predict(const float* histogram) const {
  ACTSEE_DEMAND(impl_ != nullptr, "ColourSvm is not trained");
  std::vector<svm_node> x;
  impl_->Nodes(histogram, &x);
  return static_cast<int>(std::lround(svm_predict(&impl_->model, x.data())));
}

void ColourSvm::PredictProba(const float* histogram, double* out) const {
  ACTSEE_DEMAND(impl_ != nullptr, "ColourSvm is not trained");
  ACTSEE_DEMAND(has_probability(), "ColourSvm was trained without probability estimates");
  std::vector<svm_node> x;
  impl_->Nodes(histogram, &x);
  std::vector<double> p(impl_->nr_class);
  svm_predict_probability(&impl_->model, x.data(), p.data());
  std::fill(out, out + impl_->num_types, 0.0);
  double sum = 0.0;
  for (int k = 0; k < impl_->nr_class; ++k) sum += p[k];
  for (int k = 0; k < impl_->nr_class; ++k) out[impl_->label[k]] = p[k] / sum;
}

std::vector<double> ColourSvm::PredictProba(const float* histogram) const {
  std::vector<double> out(num_types());
  PredictProba(histogram, out.data());
  return out;
}

std::vector<double> ColourSvm::PredictProba(const datagen::ClusterTable& table) const {
  ACTSEE_DEMAND(impl_ != nullptr, "ColourSvm is not trained");
  const int w = table.spec.histogram_size();
  if (w != width() || table.histogram.size() != table.rows() * static_cast<std::size_t>(w)) {
    throw InputError(
        fmt::format("cluster table: histogram: the model expects {} bins per row, the table has {} "
                    "({} values for {} rows)",
                    width(), w, table.histogram.size(), table.rows()));
  }
  std::vector<double> out(table.rows() * num_types());
  for (std::size_t r = 0; r < table.rows(); ++r) {
    PredictProba(table.histogram.data() + r * w, out.data() + r * num_types());
  }
  return out;
}

}  // namespace actsee::models
