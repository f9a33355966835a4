// The inside of ColourSvm shared by its two files (colour_svm.cc: training
// and prediction; colour_svm_text.cc: the model text): the model storage that
// libsvm's svm_model points into, and the helpers both use. Internal to models/.
#pragma once

#include <libsvm/svm.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "models/colour_svm.h"

namespace actsee::models {
namespace internal {

inline bool IsRbf(SvmKernel kernel) { return kernel != SvmKernel::kLinear; }

inline double Transform(SvmKernel kernel, float value) {
  const double v = static_cast<double>(value);
  return kernel == SvmKernel::kRbfSqrt ? std::sqrt(std::max(0.0, v)) : v;
}

// Sets libsvm's print hook to silence once per process and checks that its
// symbols are 3.24's.
void SilenceLibsvm();

}  // namespace internal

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
    model.param.kernel_type = internal::IsRbf(options.kernel) ? RBF : LINEAR;
    model.param.gamma = internal::IsRbf(options.kernel) ? std::exp2(options.log2_gamma) : 0.0;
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
      const double v = (internal::Transform(options.kernel, histogram[c]) - scaling.min[c]) /
                       (scaling.max[c] - scaling.min[c]);
      if (v != 0.0) out->push_back(svm_node{static_cast<int>(k) + 1, v});
    }
    out->push_back(svm_node{-1, 0.0});
  }
};

}  // namespace actsee::models
