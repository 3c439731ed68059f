# Minimal configurations of the types this plugin registers, one entry per registered type
# name: for an optimiser, the `optimizer:` map of an optimisation file
# (configs/optimize/README.md). The conformance suite (tests/conformance/README.md) builds
# each one and minimises a small bowl with it: a finite result inside the box, bitwise the
# same twice and on two threads at once, and a NaN start reported naming the type.
box_complex: {optimizer: {type: box_complex}}
