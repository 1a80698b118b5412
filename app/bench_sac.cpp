// `semdp bench sac`: SAC updates per second at the reference's sizes, against the machine's own
// matrix-multiply throughput measured in the same run.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/bench.h"
#include "app/cli/cli.h"
#include "engine/core/clock.h"
#include "engine/core/json.h"
#include "engine/env/env.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/gemm.h"
#include "engine/learn/sac.h"

namespace semdp::app {
namespace {

// Multiply-adds of one dense layer pass (forward), times 2 for flops.
double LayerFlops(int in, int out, int batch) {
  return 2.0 * in * out * batch;
}

double NetFlops(const std::vector<int>& sizes, int batch) {
  double f = 0;
  for (size_t i = 0; i + 1 < sizes.size(); ++i) f += LayerFlops(sizes[i], sizes[i + 1], batch);
  return f;
}

}  // namespace

int BenchSac(const Args& args) {
  cli::Command cmd(
      "bench sac",
      "SAC updates per second (twin critics, actor, temperature, targets) at the\n"
      "PointPush1 observation size, on one thread and with the twin critics on two (train\n"
      "--threads 2), and the float GEMM rate of this machine in the same run as the baseline.",
      {},
      {{"batch", "B", "minibatch size (1..65536)", "256"},
       {"hidden", "H", "hidden units per layer, two layers (1..4096)", "256"},
       {"updates", "N", "updates to time after 20 warm-up updates (1..1000000)", "300"},
       {"json", "", "print {updates_per_s, batch, hidden, ...} as JSON", ""}});
  if (!cmd.Parse(args)) return 0;
  learn::SacConfig c;
  c.obs_dim = Env(ParseEnvName("PointPush1")).obs_dim();
  c.act_dim = 2;
  c.batch = cmd.GetInt("batch", 1, static_cast<int>(learn::kMaxBatch));
  c.hidden = cmd.GetInt("hidden", 1, static_cast<int>(learn::kMaxHidden));
  const int n = cmd.GetInt("updates", 1, 1000000);
  learn::ReplayBuffer buf(c.obs_dim, c.act_dim, 20000);
  Rng rng(2);
  for (int i = 0; i < 20000; ++i) {
    std::vector<double> o(c.obs_dim), o2(c.obs_dim), a(c.act_dim);
    for (double& v : o) v = rng.Uniform(-1, 1);
    for (double& v : o2) v = rng.Uniform(-1, 1);
    for (double& v : a) v = rng.Uniform(-1, 1);
    buf.Add(o, a, rng.Uniform(-1, 1), o2, false);
  }
  // Median seconds per update with the twin critics on `threads` threads; the same batches
  // for both (the sampler's seed is reset).
  auto seconds_per_update = [&](int threads) {
    learn::SacAgent agent(c, 1, threads);
    Rng sampler(3);
    for (int i = 0; i < 20; ++i) agent.Update(buf.Sample(c.batch, &sampler));
    std::vector<double> per_update;
    const double t0 = NowSeconds();
    for (int i = 0; i < n; ++i) {
      const learn::Batch b = buf.Sample(c.batch, &sampler);
      const double t = NowSeconds();
      agent.Update(b);
      per_update.push_back(NowSeconds() - t);
      if ((i + 1) % 50 == 0)
        std::fprintf(stderr, "\rbench sac: %d thread%s, %d/%d updates, ETA %.0f s   ", threads,
                     threads == 1 ? "" : "s", i + 1, n,
                     (NowSeconds() - t0) / (i + 1) * (n - i - 1));
    }
    return Median(per_update);
  };
  const double ups = 1.0 / seconds_per_update(1);
  const double ups2 = 1.0 / seconds_per_update(2);
  std::fprintf(stderr, "\n");

  // Flops per update: target actor + 2 target critics forward; 2 critics forward + backward
  // (x3); actor forward + backward (x3) and 2 critics forward + backward through the action.
  const int B = c.batch, H = c.hidden;
  const double actor = NetFlops({c.obs_dim, H, H, 2 * c.act_dim}, B);
  const double critic = NetFlops({c.obs_dim + c.act_dim, H, H, 1}, B);
  const double flops = actor + 2 * critic + 2 * 3 * critic + 3 * actor + 2 * 3 * critic;

  // Baseline: the same-shaped float GEMM (H x H times H x B), as fast as Eigen goes here.
  learn::Mat<float> W = learn::Mat<float>::Random(H, H), X = learn::Mat<float>::Random(H, B), Y;
  std::vector<double> gemm;
  for (int i = 0; i < 200; ++i) {
    const double t = NowSeconds();
    Y.noalias() = W * X;
    gemm.push_back(NowSeconds() - t);
  }
  volatile float sink = Y.sum();  // keeps the baseline product from being optimised away
  (void)sink;
  const double gemm_gflops = 2.0 * H * H * B / Median(gemm) / 1e9;
  const double achieved = flops * ups / 1e9;
  // OpenBLAS picks its kernels by CPU at load time (OPENBLAS_CORETYPE overrides it) and its
  // thread count from OPENBLAS_NUM_THREADS: both change the result, so both are reported.
  const std::string blas_core = learn::BlasKernels();
  const int blas_threads = learn::BlasThreads();
  if (cmd.Has("json")) {
    Json j = Json::Object();
    j.Set("updates_per_s", ups)
        .Set("batch", B)
        .Set("hidden", H)
        .Set("updates_per_s_2_threads", ups2)
        .Set("two_threads_ratio", ups2 / ups)
        .Set("gflop_per_update", flops / 1e9)
        .Set("achieved_gflops", achieved)
        .Set("gemm_gflops", gemm_gflops)
        .Set("blas_core", blas_core)
        .Set("blas_threads", blas_threads);
    std::printf("%s\n", j.Dump().c_str());
  } else {
    std::printf("bench sac: obs %d, action %d, batch %d, hidden %d (%s)\n", c.obs_dim, c.act_dim, B,
                H, learn::BlasSummary().c_str());
    std::printf("  updates/s (median)         %8.1f\n", ups);
    std::printf("  updates/s, twin critics on 2 threads %8.1f (%.2fx; the same results)\n", ups2,
                ups2 / ups);
    std::printf("  flop per update            %8.3f G\n", flops / 1e9);
    std::printf("  achieved                   %8.1f GFLOPS\n", achieved);
    std::printf("  baseline: Eigen %dx%d x %dx%d GEMM %6.1f GFLOPS (ratio %.2f)\n", H, H, H, B,
                gemm_gflops, achieved / gemm_gflops);
    // A machine-wide OPENBLAS_CORETYPE can pin an AVX-512 CPU to older kernels (this project's
    // own machine sets Haswell, which measured 1.4-1.6x slower than SkylakeX here).
    const char* forced = std::getenv("OPENBLAS_CORETYPE");
    const bool avx512_kernels =
        blas_core == "SkylakeX" || blas_core == "Cooperlake" || blas_core == "SapphireRapids";
    if (forced != nullptr && __builtin_cpu_supports("avx512f") && !avx512_kernels)
      std::printf(
          "  note: this CPU has AVX-512 but OPENBLAS_CORETYPE=%s pins OpenBLAS to older\n"
          "        kernels; try OPENBLAS_CORETYPE=SkylakeX\n",
          forced);
  }
  return 0;
}

}  // namespace semdp::app
