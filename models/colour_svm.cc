// ColourSvm on libsvm 3.24. The trained model's arrays are copied into
// vectors this object owns (libsvm's own model points into the training
// problem's memory), and the model text is written and parsed here, so that
// a malformed file is an InputError rather than a crash inside libsvm.
#include "models/colour_svm.h"

#include <fmt/format.h>
#include <libsvm/svm.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <set>

#include "core/error.h"

namespace actsee::models {
namespace {

void SilentPrint(const char*) {}

// libsvm prints through one global hook and shuffles its probability fit with
// the C library's rand(): both are process-wide, so every training that may
// call rand() holds this mutex around srand() + svm_train().
std::mutex& LibsvmRandMutex() {
  static std::mutex mutex;
  return mutex;
}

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

bool IsRbf(SvmKernel kernel) { return kernel != SvmKernel::kLinear; }

double Transform(SvmKernel kernel, float value) {
  const double v = static_cast<double>(value);
  return kernel == SvmKernel::kRbfSqrt ? std::sqrt(std::max(0.0, v)) : v;
}

// Splits a line on blanks.
std::vector<std::string_view> Tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

bool ParseDouble(std::string_view s, double* out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(*out);
}

bool ParseInt(std::string_view s, int* out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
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

// Why the model text is written and read here rather than by libsvm's
// svm_save_model / svm_load_model: svm_save_model prints the
// coefficients with %.16g and the support vectors' values with %.8g, so a
// reloaded model would not predict exactly what the trained one did; and
// svm_load_model returns null on a fault without saying which line or field,
// and cannot check the model against the manifest (kernel, gamma, types,
// input width). Tested in tests/models/colour_svm_test.cc:
// SaveThenLoadPredictsIdenticallyOnAThousandInputs,
// MalformedModelTextIsRejectedWithTheLine, and LibsvmItselfReadsTheModelFile
// (the format stays libsvm's).

// The parts of a libsvm model, as read from its text.
struct ParsedModel {
  int nr_class = 0;
  int total_sv = 0;
  std::vector<double> rho, prob_a, prob_b, sv_coef;  // sv_coef [nr_class - 1][total_sv]
  std::vector<int> label, n_sv;
  std::vector<svm_node> sv_nodes;
  std::vector<std::size_t> sv_offsets;
};

void CheckModelInputs(const std::string& file, int width, int num_types,
                      const ColourSvmOptions& options, const FeatureScaling& scaling) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(file + ": " + why);
  if (width <= 0 || num_types < 2) {
    throw InputError(
        fmt::format("{}: input_width {} / types {}: expected > 0 / >= 2", file, width, num_types));
  }
  if (static_cast<int>(scaling.min.size()) != width ||
      static_cast<int>(scaling.max.size()) != width) {
    throw InputError(fmt::format("{}: scaling: expected {} min and max values, got {} and {}", file,
                                 width, scaling.min.size(), scaling.max.size()));
  }
  for (int c = 0; c < width; ++c) {
    if (!std::isfinite(scaling.min[c]) || !std::isfinite(scaling.max[c]) ||
        scaling.max[c] < scaling.min[c]) {
      throw InputError(fmt::format("{}: scaling[{}]: expected finite min <= max, got {} and {}",
                                   file, c, scaling.min[c], scaling.max[c]));
    }
  }
}

std::vector<std::string_view> SplitLines(std::string_view all) {
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start < all.size();) {
    std::size_t end = all.find('\n', start);
    if (end == std::string_view::npos) end = all.size();
    lines.push_back(all.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

// One header line's tokens, with the checks every field shares.
struct HeaderLine {
  const std::string& file;
  std::size_t n;  // 0-based line
  std::vector<std::string_view> tok;
  std::string key;

  InputError Bad(const std::string& what) const {
    return InputError(fmt::format("{}: line {}: {}", file, n + 1, what));
  }
  void Count(std::size_t expected) const {
    if (tok.size() != expected + 1)
      throw Bad(fmt::format("{}: expected {} values, got {}", key, expected, tok.size() - 1));
  }
  void Ints(std::size_t expected, std::vector<int>* out) const {
    Count(expected);
    out->clear();
    for (std::size_t i = 1; i < tok.size(); ++i) {
      int v = 0;
      if (!ParseInt(tok[i], &v)) throw Bad(fmt::format("{}: not an integer: '{}'", key, tok[i]));
      out->push_back(v);
    }
  }
  void Doubles(std::size_t expected, std::vector<double>* out) const {
    Count(expected);
    out->clear();
    for (std::size_t i = 1; i < tok.size(); ++i) {
      double v = 0;
      if (!ParseDouble(tok[i], &v))
        throw Bad(fmt::format("{}: not a finite number: '{}'", key, tok[i]));
      out->push_back(v);
    }
  }
};

// The model text of one file, read against what the manifest says.
struct ModelTextReader {
  const std::string& file;
  std::vector<std::string_view> lines;
  int num_types;
  const ColourSvmOptions& options;

  InputError Bad(std::size_t line, const std::string& what) const {
    return InputError(fmt::format("{}: line {}: {}", file, line + 1, what));
  }

  // Reads the header into m; returns the line of "SV".
  std::size_t Header(ParsedModel* m) const {
    std::set<std::string> seen;
    std::size_t n = 0;
    for (; n < lines.size(); ++n) {
      HeaderLine h{file, n, Tokens(lines[n]), ""};
      if (h.tok.empty()) throw h.Bad("empty line in the header");
      h.key = std::string(h.tok[0]);
      if (h.key == "SV") break;
      if (!seen.insert(h.key).second) throw h.Bad(h.key + ": given twice");
      Field(h, m);
    }
    if (n == lines.size())
      throw InputError(file + ": no 'SV' line: the file is truncated or not a libsvm model");
    for (const char* key :
         {"svm_type", "kernel_type", "nr_class", "total_sv", "rho", "label", "nr_sv"}) {
      if (seen.count(key) == 0)
        throw InputError(fmt::format("{}: header field '{}' is missing", file, key));
    }
    if (IsRbf(options.kernel) && seen.count("gamma") == 0)
      throw InputError(file + ": header field 'gamma' is missing");
    if (seen.count("probA") != seen.count("probB"))
      throw InputError(file + ": probA and probB must come together");
    long sum = 0;
    for (int v : m->n_sv) sum += v;
    if (sum != m->total_sv) {
      throw InputError(
          fmt::format("{}: nr_sv: the counts sum to {}, total_sv says {}", file, sum, m->total_sv));
    }
    return n;
  }

  void Field(const HeaderLine& h, ParsedModel* m) const {
    const std::string& key = h.key;
    if (key == "svm_type") {
      h.Count(1);
      if (h.tok[1] != "c_svc")
        throw h.Bad(fmt::format("svm_type: expected c_svc, got '{}'", h.tok[1]));
    } else if (key == "kernel_type") {
      h.Count(1);
      const char* expected = IsRbf(options.kernel) ? "rbf" : "linear";
      if (h.tok[1] != expected) {
        throw h.Bad(fmt::format("kernel_type: the manifest's kernel {} needs {}, got '{}'",
                                SvmKernelName(options.kernel), expected, h.tok[1]));
      }
    } else if (key == "gamma") {
      h.Count(1);
      double g = 0;
      if (!ParseDouble(h.tok[1], &g) || g <= 0)
        throw h.Bad(fmt::format("gamma: expected a number > 0, got '{}'", h.tok[1]));
      if (IsRbf(options.kernel) && g != std::exp2(options.log2_gamma)) {
        throw h.Bad(fmt::format("gamma: {} differs from the manifest's 2^log2_gamma = {}", g,
                                std::exp2(options.log2_gamma)));
      }
    } else if (key == "nr_class") {
      h.Count(1);
      if (!ParseInt(h.tok[1], &m->nr_class) || m->nr_class < 2 || m->nr_class > num_types) {
        throw h.Bad(
            fmt::format("nr_class: expected an integer in [2, {}], got '{}'", num_types, h.tok[1]));
      }
    } else if (key == "total_sv") {
      h.Count(1);
      if (!ParseInt(h.tok[1], &m->total_sv) || m->total_sv < 1 || m->total_sv > 100000000) {
        throw h.Bad(fmt::format("total_sv: expected a positive integer, got '{}'", h.tok[1]));
      }
    } else if (key == "rho" || key == "probA" || key == "probB" || key == "label" ||
               key == "nr_sv") {
      PerClassField(h, m);
    } else {
      throw h.Bad(fmt::format("unknown header field '{}'", key));
    }
  }

  // rho, probA, probB (one value per pair of classes), label, nr_sv (one per class).
  void PerClassField(const HeaderLine& h, ParsedModel* m) const {
    if (m->nr_class == 0) throw h.Bad(h.key + ": given before nr_class");
    const std::size_t pairs = static_cast<std::size_t>(m->nr_class * (m->nr_class - 1) / 2);
    const std::size_t classes = static_cast<std::size_t>(m->nr_class);
    if (h.key == "rho") {
      h.Doubles(pairs, &m->rho);
    } else if (h.key == "probA") {
      h.Doubles(pairs, &m->prob_a);
    } else if (h.key == "probB") {
      h.Doubles(pairs, &m->prob_b);
    } else if (h.key == "label") {
      h.Ints(classes, &m->label);
      std::set<int> distinct;
      for (int v : m->label) {
        if (v < 0 || v >= num_types || !distinct.insert(v).second) {
          throw h.Bad(
              fmt::format("label: expected distinct type ids in [0, {}), got {}", num_types, v));
        }
      }
    } else {
      h.Ints(classes, &m->n_sv);
      for (int v : m->n_sv) {
        if (v < 0) throw h.Bad(fmt::format("nr_sv: expected counts >= 0, got {}", v));
      }
    }
  }

  // The total_sv lines from `line` on: nr_class - 1 coefficients, then
  // index:value pairs with increasing indices in [1, kept]; nothing after.
  void SupportVectors(std::size_t line, int kept, ParsedModel* m) const {
    m->sv_coef.assign(static_cast<std::size_t>(m->nr_class - 1) * m->total_sv, 0.0);
    for (int i = 0; i < m->total_sv; ++i, ++line) {
      if (line >= lines.size() || Tokens(lines[line]).empty()) {
        throw InputError(
            fmt::format("{}: support vector {} of {} is missing: the file is truncated", file,
                        i + 1, m->total_sv));
      }
      SupportVector(line, i, kept, m);
    }
    for (; line < lines.size(); ++line) {
      if (!Tokens(lines[line]).empty()) throw Bad(line, "text after the last support vector");
    }
  }

  void SupportVector(std::size_t line, int i, int kept, ParsedModel* m) const {
    const auto tok = Tokens(lines[line]);
    if (static_cast<int>(tok.size()) < m->nr_class - 1) {
      throw Bad(line, fmt::format("expected {} coefficients", m->nr_class - 1));
    }
    for (int j = 0; j + 1 < m->nr_class; ++j) {
      double v = 0;
      if (!ParseDouble(tok[j], &v))
        throw Bad(line, fmt::format("coefficient {}: not a finite number: '{}'", j + 1, tok[j]));
      m->sv_coef[static_cast<std::size_t>(j) * m->total_sv + i] = v;
    }
    m->sv_offsets.push_back(m->sv_nodes.size());
    int last = 0;
    for (std::size_t t = m->nr_class - 1; t < tok.size(); ++t) {
      const std::size_t colon = tok[t].find(':');
      int index = 0;
      double value = 0;
      if (colon == std::string_view::npos || !ParseInt(tok[t].substr(0, colon), &index) ||
          !ParseDouble(tok[t].substr(colon + 1), &value)) {
        throw Bad(line, fmt::format("expected index:value, got '{}'", tok[t]));
      }
      if (index <= last || index > kept) {
        throw Bad(line, fmt::format("feature index {}: expected increasing indices in [1, {}]",
                                    index, kept));
      }
      last = index;
      m->sv_nodes.push_back(svm_node{index, value});
    }
    m->sv_nodes.push_back(svm_node{-1, 0.0});
  }
};

}  // namespace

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

struct ColourSvm::Impl {
  ColourSvmOptions options;
  FeatureScaling scaling;
  int width = 0;
  int num_types = 0;
  std::vector<int> kept_columns;  // input column of libsvm index i+1

  // Model storage; `model` points into it (Bind()).
  int nr_class = 0;
  int total_sv = 0;
  std::vector<svm_node> sv_nodes;
  std::vector<std::size_t> sv_offsets;
  std::vector<svm_node*> sv_ptrs;
  std::vector<double> sv_coef;  // [nr_class - 1][total_sv]
  std::vector<double*> sv_coef_ptrs;
  std::vector<double> rho, prob_a, prob_b;
  std::vector<int> label, n_sv;
  svm_model model{};

  void KeepColumns() {
    kept_columns.clear();
    for (int c = 0; c < width; ++c) {
      if (scaling.max[c] > scaling.min[c]) kept_columns.push_back(c);
    }
  }

  void Bind() {
    model = svm_model{};
    model.param.svm_type = C_SVC;
    model.param.kernel_type = IsRbf(options.kernel) ? RBF : LINEAR;
    model.param.gamma = IsRbf(options.kernel) ? std::exp2(options.log2_gamma) : 0.0;
    model.nr_class = nr_class;
    model.l = total_sv;
    sv_ptrs.resize(total_sv);
    for (int i = 0; i < total_sv; ++i) sv_ptrs[i] = sv_nodes.data() + sv_offsets[i];
    sv_coef_ptrs.resize(std::max(0, nr_class - 1));
    for (int j = 0; j + 1 < nr_class; ++j) {
      sv_coef_ptrs[j] = sv_coef.data() + static_cast<std::size_t>(j) * total_sv;
    }
    model.SV = sv_ptrs.data();
    model.sv_coef = sv_coef_ptrs.data();
    model.rho = rho.data();
    model.probA = prob_a.empty() ? nullptr : prob_a.data();
    model.probB = prob_b.empty() ? nullptr : prob_b.data();
    model.sv_indices = nullptr;
    model.label = label.data();
    model.nSV = n_sv.data();
    model.free_sv = 0;
  }

  void CopyFrom(const svm_model& m) {
    nr_class = m.nr_class;
    total_sv = m.l;
    sv_nodes.clear();
    sv_offsets.clear();
    for (int i = 0; i < m.l; ++i) {
      sv_offsets.push_back(sv_nodes.size());
      const svm_node* p = m.SV[i];
      while (p->index != -1) sv_nodes.push_back(*p++);
      sv_nodes.push_back(*p);
    }
    sv_coef.clear();
    for (int j = 0; j + 1 < m.nr_class; ++j)
      sv_coef.insert(sv_coef.end(), m.sv_coef[j], m.sv_coef[j] + m.l);
    const int pairs = m.nr_class * (m.nr_class - 1) / 2;
    rho.assign(m.rho, m.rho + pairs);
    prob_a.clear();
    prob_b.clear();
    if (m.probA != nullptr && m.probB != nullptr) {
      prob_a.assign(m.probA, m.probA + pairs);
      prob_b.assign(m.probB, m.probB + pairs);
    }
    label.assign(m.label, m.label + m.nr_class);
    n_sv.assign(m.nSV, m.nSV + m.nr_class);
    Bind();
  }

  // Scaled sparse libsvm row of one histogram (zeros left out, -1 ends it).
  void Nodes(const float* histogram, std::vector<svm_node>* out) const {
    out->clear();
    for (std::size_t k = 0; k < kept_columns.size(); ++k) {
      const int c = kept_columns[k];
      const double v = (Transform(options.kernel, histogram[c]) - scaling.min[c]) /
                       (scaling.max[c] - scaling.min[c]);
      if (v != 0.0) out->push_back(svm_node{static_cast<int>(k) + 1, v});
    }
    out->push_back(svm_node{-1, 0.0});
  }
};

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

std::string ColourSvm::ModelText() const {
  ACTSEE_DEMAND(impl_ != nullptr, "ColourSvm is not trained");
  const Impl& m = *impl_;
  std::string s = "svm_type c_svc\n";
  s += fmt::format("kernel_type {}\n", IsRbf(m.options.kernel) ? "rbf" : "linear");
  if (IsRbf(m.options.kernel)) s += fmt::format("gamma {:.17g}\n", m.model.param.gamma);
  s += fmt::format("nr_class {}\ntotal_sv {}\nrho", m.nr_class, m.total_sv);
  for (double v : m.rho) s += fmt::format(" {:.17g}", v);
  s += "\nlabel";
  for (int v : m.label) s += fmt::format(" {}", v);
  if (!m.prob_a.empty()) {
    s += "\nprobA";
    for (double v : m.prob_a) s += fmt::format(" {:.17g}", v);
    s += "\nprobB";
    for (double v : m.prob_b) s += fmt::format(" {:.17g}", v);
  }
  s += "\nnr_sv";
  for (int v : m.n_sv) s += fmt::format(" {}", v);
  s += "\nSV\n";
  for (int i = 0; i < m.total_sv; ++i) {
    for (int j = 0; j + 1 < m.nr_class; ++j)
      s += fmt::format("{:.17g} ", m.sv_coef[static_cast<std::size_t>(j) * m.total_sv + i]);
    for (const svm_node* p = m.sv_ptrs[i]; p->index != -1; ++p)
      s += fmt::format("{}:{:.17g} ", p->index, p->value);
    s += "\n";
  }
  return s;
}

ColourSvm ColourSvm::FromModelText(const std::string& text, const std::string& file, int width,
                                   int num_types, const ColourSvmOptions& options,
                                   const FeatureScaling& scaling) {
  CheckModelInputs(file, width, num_types, options, scaling);
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->scaling = scaling;
  impl->width = width;
  impl->num_types = num_types;
  impl->KeepColumns();
  const ModelTextReader reader{file, SplitLines(text), num_types, options};
  ParsedModel m;
  const std::size_t sv_line = reader.Header(&m);
  reader.SupportVectors(sv_line + 1, static_cast<int>(impl->kept_columns.size()), &m);
  impl->nr_class = m.nr_class;
  impl->total_sv = m.total_sv;
  impl->rho = std::move(m.rho);
  impl->prob_a = std::move(m.prob_a);
  impl->prob_b = std::move(m.prob_b);
  impl->label = std::move(m.label);
  impl->n_sv = std::move(m.n_sv);
  impl->sv_coef = std::move(m.sv_coef);
  impl->sv_nodes = std::move(m.sv_nodes);
  impl->sv_offsets = std::move(m.sv_offsets);
  impl->Bind();
  SilenceLibsvm();
  ColourSvm svm;
  svm.impl_ = std::move(impl);
  return svm;
}

}  // namespace actsee::models
