# Minimal configurations of the types this plugin registers, one entry per registered type
# name: a scenario fragment (vessels, interactions, guidance, events, monitors, optionally
# time) in which the type appears, with paths relative to this file. The conformance suite
# (tests/conformance/README.md) builds each one and checks the type: finite derivatives at
# rest and perturbed, no trace of const calls, identical results on two threads, NaN inputs
# reported with the vessel, component and type.
nonlinear_3dof:
  vessels:
    - {name: A, hull: ../../hulls/mariner_nonlinear/mariner_nonlinear.yaml, actuators: [{type: rudder_servo}]}
