// The cost of the geometric certificates (docs/realize.md, "Geometric
// certificates"), all in-process, models and obstacle maps built beforehand:
//   BM_GeometricStepsOnPlanted     disk_packing, region_packing, empty_region
//                                  and sight_separation steps on 200
//                                  planted-feasible scenarios (4-30 robots,
//                                  0-10 obstacles): what every Realize call
//                                  on a feasible scenario pays for them
//   BM_ProveInfeasibleOnPlanted    every step of ProveInfeasible, the same 200
//   BM_RegionWithoutWitnessOnPlanted  the CGAL region of every robot of the
//                                  same 200 with the witnesses skipped (the
//                                  cost when no witness point is found)
//   BM_EmptyRegionProof/<kind>     finder and verifier on the 12 cases of a
//                                  kind of realize/geometric_cases.h
//   BM_VerifyEmptyRegion/<kind>    the verifier alone on the same 12
//   BM_SeveralRobotProof/<kind>    ProveInfeasible (every step) on the 12
//                                  cases of packing, monitors_across_wall,
//                                  pocket_packing
// Items per second = scenarios (or robots, cases) per second.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "geometry/geometry.h"
#include "mtmr/realize.h"
#include "realize/geometric_cases.h"
#include "realize/model.h"
#include "realize/planted.h"
#include "realize/proofs.h"
#include "realize/region_verifier.h"
#include "realize/regions.h"

namespace mtmr {
namespace {

using realize_internal::Model;

struct Built {
  Model model;
  std::unique_ptr<geometry::ObstacleMap> map;
};

Built Build(const Scenario& scenario) {
  Built b;
  Error error;
  if (!realize_internal::BuildModel(scenario, RealizeOptions{}, &b.model, &error)) std::abort();
  b.map = std::make_unique<geometry::ObstacleMap>(b.model.polygons);
  return b;
}

const std::vector<Built>& Planted() {
  static const std::vector<Built> planted = [] {
    std::vector<Built> out;
    for (int i = 0; i < 200; ++i) out.push_back(Build(GeneratePlanted(PlantedMix(1, i)).scenario));
    return out;
  }();
  return planted;
}

void BM_GeometricStepsOnPlanted(benchmark::State& state) {
  const std::vector<Built>& planted = Planted();
  int proofs = 0;
  for (auto _ : state) {
    for (const Built& b : planted) {
      proofs += realize_internal::ProvePacking(b.model).proven();
      proofs += realize_internal::ProveRegionPacking(b.model, *b.map).proven();
      proofs += realize_internal::ProveEmptyRegions(b.model, *b.map).proven();
      proofs += realize_internal::ProveSightSeparation(b.model, *b.map).proven();
    }
  }
  state.SetItemsProcessed(state.iterations() * planted.size());
  state.counters["proofs"] = proofs;
}
BENCHMARK(BM_GeometricStepsOnPlanted)->Unit(benchmark::kMillisecond);

void BM_ProveInfeasibleOnPlanted(benchmark::State& state) {
  const std::vector<Built>& planted = Planted();
  int proofs = 0;
  for (auto _ : state) {
    for (const Built& b : planted) proofs += realize_internal::ProveInfeasible(b.model, *b.map).proven();
  }
  state.SetItemsProcessed(state.iterations() * planted.size());
  state.counters["proofs"] = proofs;
}
BENCHMARK(BM_ProveInfeasibleOnPlanted)->Unit(benchmark::kMillisecond);

void BM_RegionWithoutWitnessOnPlanted(benchmark::State& state) {
  const std::vector<Built>& planted = Planted();
  int robots = 0, empty = 0;
  for (auto _ : state) {
    robots = 0;
    for (const Built& b : planted) {
      for (int r = 0; r < static_cast<int>(b.model.ids.size()); ++r, ++robots) {
        empty += realize_internal::FindEmptyRegion(b.model, *b.map, r, false).has_value();
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * robots);
  state.counters["empty"] = empty;
}
BENCHMARK(BM_RegionWithoutWitnessOnPlanted)->Unit(benchmark::kMillisecond);

const std::vector<Built>& Cases(int kind) {
  static std::vector<std::vector<Built>> cases(kGeometricKindCount);
  if (cases[kind].empty()) {
    for (int seed = 0; seed < 12; ++seed) {
      cases[kind].push_back(Build(GenerateGeometricCase(static_cast<GeometricKind>(kind), seed).scenario));
    }
  }
  return cases[kind];
}

void BM_EmptyRegionProof(benchmark::State& state) {
  const std::vector<Built>& cases = Cases(static_cast<int>(state.range(0)));
  int proofs = 0;
  for (auto _ : state) {
    for (const Built& b : cases) proofs += realize_internal::ProveEmptyRegions(b.model, *b.map).proven();
  }
  state.SetItemsProcessed(state.iterations() * cases.size());
  state.counters["proven"] = static_cast<double>(proofs) / state.iterations();
  state.SetLabel(GeometricKindName(static_cast<GeometricKind>(state.range(0))));
}
BENCHMARK(BM_EmptyRegionProof)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

void BM_VerifyEmptyRegion(benchmark::State& state) {
  const std::vector<Built>& cases = Cases(static_cast<int>(state.range(0)));
  std::vector<realize_internal::RegionCertificate> found;
  for (const Built& b : cases) {
    if (auto c = realize_internal::FindEmptyRegion(b.model, *b.map, 0)) found.push_back(*c);
  }
  int accepted = 0;
  for (auto _ : state) {
    for (size_t k = 0; k < found.size(); ++k) {
      accepted += realize_internal::VerifyEmptyRegion(cases[k].model, found[k], nullptr);
    }
  }
  state.SetItemsProcessed(state.iterations() * found.size());
  state.counters["accepted"] = static_cast<double>(accepted) / state.iterations();
  state.SetLabel(GeometricKindName(static_cast<GeometricKind>(state.range(0))));
}
BENCHMARK(BM_VerifyEmptyRegion)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

void BM_SeveralRobotProof(benchmark::State& state) {
  const std::vector<Built>& cases = Cases(static_cast<int>(state.range(0)));
  int proofs = 0;
  for (auto _ : state) {
    for (const Built& b : cases) proofs += realize_internal::ProveInfeasible(b.model, *b.map).proven();
  }
  state.SetItemsProcessed(state.iterations() * cases.size());
  state.counters["proven"] = static_cast<double>(proofs) / state.iterations();
  state.SetLabel(GeometricKindName(static_cast<GeometricKind>(state.range(0))));
}
BENCHMARK(BM_SeveralRobotProof)
    ->Arg(static_cast<int>(GeometricKind::kPacking))
    ->Arg(static_cast<int>(GeometricKind::kMonitorsAcrossWall))
    ->Arg(static_cast<int>(GeometricKind::kPocketPacking))
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mtmr
