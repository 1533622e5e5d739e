# Level ground at z = 0 (docs/terrain.md).
terrain:
  type: flat
  height: 0.0
