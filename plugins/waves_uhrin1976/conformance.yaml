# Minimal configurations of the types this plugin registers, one entry per registered type
# name: a scenario fragment (vessels, interactions, guidance, events, monitors, optionally
# time) in which the type appears, with paths relative to this file. The conformance suite
# (tests/conformance/README.md) builds each one and checks the type: finite derivatives at
# rest and perturbed, no trace of const calls, identical results on two threads, NaN inputs
# reported with the vessel, component and type.
waves_uhrin1976:
  vessels:
    - name: A
      hull: ../../hulls/mariner/mariner.yaml
      actuators: [{type: rudder_servo}]
      forces: [{type: waves_uhrin1976, WL: 1.0, WD_deg: -15.0, WS_kt: 5.0, WFMA: 0.05685}]
