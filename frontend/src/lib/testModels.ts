// Models as GET /api/models gives them, for the unit tests (not part of the app).

import type { ModelPublic } from "../api/models";

/** three-types as GET /api/models gives it (the contract's ModelPublic). */
export const THREE: ModelPublic = {
  name: "three-types",
  preset: true,
  digest: "abc",
  n_types: 3,
  n_agents: 24,
  genome_length: 14,
  n_sensors: 1,
  type_letters: ["A", "B", "C"],
  type_colours: ["#d55e00", "#0072b2", "#009e73"],
  title: "three behaviour types of 24 agents",
  definition: {},
  gene_names: [...[0, 1, 2].flatMap((t) => [0, 1].flatMap((s) => [`t${t}_s${s}_left`, `t${t}_s${s}_right`])), "t0_fraction", "t1_fraction"],
  wheel_range: [-1, 1],
  splits: [[8, 8, 8]],
  angle_values: [],
  representations: [
    { name: "handcrafted-aware", available: true, reason: null },
    { name: "learned", available: false, reason: "trained on two-type captures" },
  ],
};

