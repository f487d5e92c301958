# mtmr crossval --seed 1, case 533: exand M(t1, v948 rules) it agrees.
robots:
  - {id: v1}
  - {id: v2}
targets:
  - {id: t1}
  - {id: t2}
  - {id: t3}
tasks:
  - {id: k1, type: relay, robot: v2, between: [t3, v1]}
  - {id: þÿÿÿk2, type: relay, robot: v2, between: [t1, v1]}
