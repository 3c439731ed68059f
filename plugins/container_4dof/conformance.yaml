# Minimal configurations of the types this plugin registers, one entry per registered type
# name: a scenario fragment (vessels, interactions, guidance, events, monitors, optionally
# time) in which the type appears, with paths relative to this file. The conformance suite
# (tests/conformance/README.md) builds each one and checks the type: finite derivatives at
# rest and perturbed, no trace of const calls, identical results on two threads, NaN inputs
# reported with the vessel, component and type.
container_4dof:            # the Son-Nomoto container ship with its default equipment
  time: {integrator: rk4, dt_T: 0.02, t_end_T: 2.0}
  vessels:
    - {name: A, hull: ../../hulls/container_4dof/container_4dof.yaml, commands: {shaft_rpm: 70.0, rudder_deg: 5.0}}
container_4dof_shaft:
  time: {integrator: rk4, dt_T: 0.02, t_end_T: 2.0}
  vessels:
    - {name: A, hull: ../../hulls/container_4dof/container_4dof.yaml, commands: {shaft_rpm: 70.0}}
