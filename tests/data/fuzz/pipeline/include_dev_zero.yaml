pipeline: z
seed: 1
include: [/dev/zero]
steps:
  w: {kind: wind}
