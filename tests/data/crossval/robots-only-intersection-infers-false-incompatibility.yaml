# mtmr crossval --seed 1, case 27874: exact/graph/numeric = compatible/incompatible/realized
# Shows: a false incompatibility with robots only (no environment involved). M(v4, v5, v1) is
# derived twice; the intersection of the footprints {R(v1,v6), R(v2,v3), C3(v6,v2,v1), C3(v5,v3,v4)}
# does infer it linearly (-1/2, 1/2, -3/2, 3/2), but no chain of rules reaches it, so the graph
# checker's "intersection does not infer F" test is wrong. Still wrong with environment nodes and
# with the 16,948 three-premise rules: the intersection test needs the linear (rank) semantics.
# Fixed: the graph checker's intersection test is now semantic (CheckOptions::
# InferenceTest::kSemantic, the paper's definition of inference); kRuleClosure still errs here.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
  - {id: v6}
targets:
  []
tasks:
  - {id: k1, constraints: ["R(v1, v6)", "R(v2, v3)", "R(v5, v6)"]}
  - {id: k2, constraints: ["R(v1, v2)", "C3(v6, v2, v1)", "C3(v5, v3, v4)"]}
