helmsman_add_plugin(linear_3dof linear_3dof.cpp)
# No SLP vectorisation: the integrator writes the stage state element by element, and a
# 16-byte load of two of its elements (v and r, which SLP makes) cannot be forwarded from
# two 8-byte stores: it waits for them to reach the cache, on the critical path of every
# evaluation (tools/bench/README.md, seventh pass: -1 % of the time).
target_compile_options(linear_3dof PRIVATE -fno-tree-slp-vectorize)
