#include "rl/sac_fused.h"

#include <ATen/Parallel.h>
#include <c10/util/string_utils.h>

#include <Eigen/Core>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <cmath>
#include <stdexcept>

namespace cassie_irl::rl::fused {

Activation activationOf(const std::string& name) {
  if (name == "relu") return Activation::relu;
  if (name == "tanh") return Activation::tanh;
  if (name == "elu") return Activation::elu;
  throw std::invalid_argument("the fused SAC update has no activation '" + name + "'");
}

namespace {

// elementwise loops split over the torch threads (one chunk below this size)
constexpr long kGrain = 32768;

void activate(Activation act, torch::Tensor& h) {
  float* p = h.data_ptr<float>();
  at::parallel_for(0, h.numel(), kGrain, [&](long begin, long end) {
    switch (act) {
      case Activation::relu:
        for (long i = begin; i < end; ++i) p[i] = p[i] < 0.0f ? 0.0f : p[i];  // NaN stays NaN, as torch's relu
        break;
      case Activation::tanh:
        for (long i = begin; i < end; ++i) p[i] = std::tanh(p[i]);
        break;
      case Activation::elu:
        for (long i = begin; i < end; ++i) p[i] = p[i] > 0.0f ? p[i] : std::expm1(p[i]);
        break;
    }
  });
}

// d <- d * act'(.), from the activation's output h
void activationBackward(Activation act, const torch::Tensor& h, torch::Tensor& d) {
  const float* y = h.data_ptr<float>();
  float* g = d.data_ptr<float>();
  at::parallel_for(0, d.numel(), kGrain, [&](long begin, long end) {
    switch (act) {
      case Activation::relu:
        for (long i = begin; i < end; ++i) g[i] = y[i] <= 0.0f ? 0.0f : g[i];
        break;
      case Activation::tanh:
        for (long i = begin; i < end; ++i) g[i] *= 1.0f - y[i] * y[i];
        break;
      case Activation::elu:
        for (long i = begin; i < end; ++i) g[i] = y[i] > 0.0f ? g[i] : g[i] * (y[i] + 1.0f);
        break;
    }
  });
}

using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// a layer of one output (a critic's head), y = x w^T + b: Eigen's matrix-vector product, where
// sgemm with one column runs at a few GFLOP/s (39 us against 6 at batch 512, 256 wide)
torch::Tensor headForward(const torch::Tensor& x_in, const torch::Tensor& w, const torch::Tensor& b) {
  const torch::Tensor x = x_in.contiguous();
  const long batch = x.size(0), in = x.size(1);
  torch::Tensor y = torch::empty({batch, 1});
  Eigen::Map<const RowMajor> xs(x.data_ptr<float>(), batch, in);
  Eigen::Map<const Eigen::VectorXf> ws(w.data_ptr<float>(), in);
  Eigen::Map<Eigen::VectorXf> ys(y.data_ptr<float>(), batch);
  ys.noalias() = xs * ws;
  ys.array() += b.data_ptr<float>()[0];
  return y;
}

// dL/dw = dy^T x of such a layer (1 x in)
torch::Tensor headWeightGrad(const torch::Tensor& dy_in, const torch::Tensor& x_in) {
  const torch::Tensor dy = dy_in.contiguous(), x = x_in.contiguous();
  const long batch = x.size(0), in = x.size(1);
  torch::Tensor g = torch::empty({1, in});
  Eigen::Map<const RowMajor> xs(x.data_ptr<float>(), batch, in);
  Eigen::Map<const Eigen::VectorXf> ds(dy.data_ptr<float>(), batch);
  Eigen::Map<Eigen::RowVectorXf> gs(g.data_ptr<float>(), in);
  gs.noalias() = ds.transpose() * xs;
  return g;
}

}  // namespace

void tasks(int n, const std::function<void(int)>& task) {
  at::parallel_for(0, n, 1, [&](long begin, long end) {
    for (long i = begin; i < end; ++i) task(static_cast<int>(i));
  });
}

torch::Tensor forward(const Mlp& net, const torch::Tensor& x, Trace* trace) {
  torch::Tensor h = x;
  if (trace) {
    trace->out.clear();
    trace->out.push_back(x);
  }
  for (std::size_t l = 0; l < net.layers.size(); ++l) {
    const auto& [w, b] = net.layers[l];
    h = w.size(0) == 1 ? headForward(h, w, b) : at::addmm(b, h, w.t());
    if (l + 1 < net.layers.size()) activate(net.activation, h);
    if (trace) trace->out.push_back(h);
  }
  return h;
}

torch::Tensor backward(const Mlp& net, const Trace& trace, const torch::Tensor& dy, std::vector<torch::Tensor>* grads,
                       int c0, int c1) {
  torch::Tensor d = dy;
  for (std::size_t k = net.layers.size(); k-- > 0;) {
    const torch::Tensor& w = net.layers[k].first;
    torch::Tensor down;  // dL/d(this layer's input): the next d, or the returned columns
    tasks(grads ? 2 : 1, [&](int task) {
      if (task == 1) {
        (*grads)[2 * k] = w.size(0) == 1 ? headWeightGrad(d, trace.out[k]) : at::mm(d.t(), trace.out[k]);
        (*grads)[2 * k + 1] = d.sum(0);
      } else if (k > 0) {
        down = at::mm(d, w);
        activationBackward(net.activation, trace.out[k], down);
      } else if (c1 > c0) {
        down = at::mm(d, w.narrow(1, c0, c1 - c0));
      }
    });
    if (k == 0) return down;
    d = down;
  }
  return {};
}

#if defined(__x86_64__)
namespace {

// one Adam pass, 8 wide with AVX2 and FMA: the build targets plain x86-64, so this function alone is
// compiled for them, and called where the CPU has them (a third of the time of the portable pass)
__attribute__((target("avx2,fma"))) void adamAvx2(float* w, float* m, float* v, const float* g, long n,
                                                  const AdamConstants& k) {
  const __m256 b1 = _mm256_set1_ps(k.b1), c1 = _mm256_set1_ps(k.c1), b2 = _mm256_set1_ps(k.b2),
               c2 = _mm256_set1_ps(k.c2), sqrt_bias2 = _mm256_set1_ps(k.sqrt_bias2), eps = _mm256_set1_ps(k.eps),
               step = _mm256_set1_ps(k.step), decay = _mm256_set1_ps(k.decay);
  const bool decays = k.decay != 0.0f;
  long i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 wi = _mm256_loadu_ps(w + i);
    __m256 gi = _mm256_loadu_ps(g + i);
    if (decays) gi = _mm256_fmadd_ps(decay, wi, gi);
    const __m256 mi = _mm256_fmadd_ps(_mm256_loadu_ps(m + i), b1, _mm256_mul_ps(c1, gi));
    const __m256 vi = _mm256_fmadd_ps(_mm256_loadu_ps(v + i), b2, _mm256_mul_ps(c2, _mm256_mul_ps(gi, gi)));
    const __m256 denom = _mm256_add_ps(_mm256_div_ps(_mm256_sqrt_ps(vi), sqrt_bias2), eps);
    _mm256_storeu_ps(m + i, mi);
    _mm256_storeu_ps(v + i, vi);
    _mm256_storeu_ps(w + i, _mm256_fmadd_ps(step, _mm256_div_ps(mi, denom), wi));
  }
  if (i < n) adamPass(w + i, m + i, v + i, g + i, n - i, k, false);
}

}  // namespace

const bool kWide = [] {
  __builtin_cpu_init();  // this runs among the library's constructors
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}();
#else
const bool kWide = false;  // the portable pass only
#endif

void adamPass(float* w, float* m, float* v, const float* g, long n, const AdamConstants& k, bool wide) {
#if defined(__x86_64__)
  if (wide) {
    adamAvx2(w, m, v, g, n, k);
    return;
  }
#endif
  // Eigen's array expressions: vectorised (a plain loop's sqrt keeps errno and stays scalar)
  Eigen::Map<Eigen::ArrayXf> ws(w, n), ms(m, n), vs(v, n);
  const Eigen::Map<const Eigen::ArrayXf> raw(g, n);
  auto update = [&](const auto& gj) {
    ms = ms * k.b1 + k.c1 * gj;
    vs = vs * k.b2 + k.c2 * gj.square();
    ws += k.step * (ms / (vs.sqrt() / k.sqrt_bias2 + k.eps));
  };
  if (k.decay != 0.0f)
    update((raw + k.decay * ws).eval());
  else
    update(raw);
}

void adamStep(torch::optim::Adam& optimizer, const std::vector<torch::Tensor>& params,
              const std::vector<torch::Tensor>& grads) {
  const auto& o = static_cast<const torch::optim::AdamOptions&>(optimizer.param_groups().at(0).options());
  if (o.amsgrad()) throw std::logic_error("the fused SAC update has no AMSGrad");
  const double beta1 = std::get<0>(o.betas()), beta2 = std::get<1>(o.betas());
  auto& states = optimizer.state();
  for (std::size_t i = 0; i < params.size(); ++i) {
    const torch::Tensor& p = params[i];
    const std::string key = c10::guts::to_string(p.unsafeGetTensorImpl());
    auto found = states.find(key);
    if (found == states.end()) {
      auto fresh = std::make_unique<torch::optim::AdamParamState>();
      fresh->step(0);
      fresh->exp_avg(torch::zeros_like(p, torch::MemoryFormat::Preserve));
      fresh->exp_avg_sq(torch::zeros_like(p, torch::MemoryFormat::Preserve));
      found = states.emplace(key, std::move(fresh)).first;
    }
    auto& st = static_cast<torch::optim::AdamParamState&>(*found->second);
    st.step(st.step() + 1);
    const double bias1 = 1.0 - std::pow(beta1, static_cast<double>(st.step()));
    const double bias2 = 1.0 - std::pow(beta2, static_cast<double>(st.step()));
    const float b1 = static_cast<float>(beta1), b2 = static_cast<float>(beta2);
    const float c1 = static_cast<float>(1.0 - beta1), c2 = static_cast<float>(1.0 - beta2);
    const float sqrt_bias2 = static_cast<float>(std::sqrt(bias2)), eps = static_cast<float>(o.eps());
    const float step = static_cast<float>(-o.lr() / bias1), decay = static_cast<float>(o.weight_decay());
    const torch::Tensor g = grads[i].contiguous();
    const AdamConstants k{b1, c1, b2, c2, sqrt_bias2, eps, step, decay};
    float* wp = p.data_ptr<float>();
    float* mp = st.exp_avg().data_ptr<float>();
    float* vp = st.exp_avg_sq().data_ptr<float>();
    const float* gp = g.data_ptr<float>();
    at::parallel_for(0, p.numel(), kGrain, [&](long begin, long end) {
      adamPass(wp + begin, mp + begin, vp + begin, gp + begin, end - begin, k, kWide);
    });
  }
}

void polyak(const std::vector<torch::Tensor>& target, const std::vector<torch::Tensor>& source, double tau) {
  const float keep = static_cast<float>(1.0 - tau), take = static_cast<float>(tau);
  for (std::size_t i = 0; i < target.size(); ++i) {
    float* t = target[i].data_ptr<float>();
    const float* s = source[i].data_ptr<float>();
    at::parallel_for(0, target[i].numel(), kGrain, [&](long begin, long end) {
      for (long j = begin; j < end; ++j) t[j] = t[j] * keep + take * s[j];
    });
  }
}

std::vector<torch::Tensor> parameters(const Mlp& net) {
  std::vector<torch::Tensor> out;
  for (const auto& [w, b] : net.layers) out.insert(out.end(), {w, b});
  return out;
}

}  // namespace cassie_irl::rl::fused
