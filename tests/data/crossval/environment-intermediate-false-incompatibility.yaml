# mtmr crossval --seed 1, case 1381: exact/graph/numeric = compatible/incompatible/realized
# Shows: a false incompatibility. G(v4) is derived twice with footprints {R(v2,t1), M(t2,t1,v4)}
# and {M(t2,t1,v4), R(v3,t2)}; their intersection {M(t2,t1,v4)} with the environment does infer
# G(v4), but only through C2(t2, t1), an instance over targets alone the default graph never builds.
# Fixed: environment instances (here C2(t2, t1)) are now built as environment leaves
# (graph_environment_nodes=true, the default) and the intersection test is semantic.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
targets:
  - {id: t1}
  - {id: t2}
tasks:
  - {id: k1, type: monitor, robot: v2, target: t1}
  - {id: k2, type: relay, robot: v4, between: [t2, t1]}
  - {id: k3, type: monitor, robot: v3, target: t2}
