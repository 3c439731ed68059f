# Minimal configurations of the types this plugin registers, one entry per registered type
# name: for an optimiser, the `optimizer:` map of an optimisation file
# (configs/optimize/README.md). The conformance suite (tests/conformance/README.md) builds
# each one and minimises a small bowl with it: a finite result inside the box, bitwise the
# same twice and on two threads at once, and a NaN start reported naming the type.
# `refused:` marks a type this build lists but refuses at configuration, with the message
# part it must give (GN_AGS: Debian's NLopt 2.7.1 is built without it).
"nlopt:GN_DIRECT": {optimizer: {type: "nlopt:GN_DIRECT"}}
"nlopt:GN_DIRECT_L": {optimizer: {type: "nlopt:GN_DIRECT_L"}}
"nlopt:GN_DIRECT_L_RAND": {optimizer: {type: "nlopt:GN_DIRECT_L_RAND"}}
"nlopt:GN_DIRECT_NOSCAL": {optimizer: {type: "nlopt:GN_DIRECT_NOSCAL"}}
"nlopt:GN_DIRECT_L_NOSCAL": {optimizer: {type: "nlopt:GN_DIRECT_L_NOSCAL"}}
"nlopt:GN_DIRECT_L_RAND_NOSCAL": {optimizer: {type: "nlopt:GN_DIRECT_L_RAND_NOSCAL"}}
"nlopt:GN_ORIG_DIRECT": {optimizer: {type: "nlopt:GN_ORIG_DIRECT"}}
"nlopt:GN_ORIG_DIRECT_L": {optimizer: {type: "nlopt:GN_ORIG_DIRECT_L"}}
"nlopt:LN_PRAXIS": {optimizer: {type: "nlopt:LN_PRAXIS"}}
"nlopt:GN_CRS2_LM": {optimizer: {type: "nlopt:GN_CRS2_LM"}}
"nlopt:GN_MLSL": {optimizer: {type: "nlopt:GN_MLSL"}}
"nlopt:GN_MLSL_LDS": {optimizer: {type: "nlopt:GN_MLSL_LDS"}}
"nlopt:LN_COBYLA": {optimizer: {type: "nlopt:LN_COBYLA"}}
"nlopt:LN_NEWUOA": {optimizer: {type: "nlopt:LN_NEWUOA"}}
"nlopt:LN_NEWUOA_BOUND": {optimizer: {type: "nlopt:LN_NEWUOA_BOUND"}}
"nlopt:LN_NELDERMEAD": {optimizer: {type: "nlopt:LN_NELDERMEAD"}}
"nlopt:LN_SBPLX": {optimizer: {type: "nlopt:LN_SBPLX"}}
"nlopt:LN_AUGLAG": {optimizer: {type: "nlopt:LN_AUGLAG"}}
"nlopt:LN_AUGLAG_EQ": {optimizer: {type: "nlopt:LN_AUGLAG_EQ"}}
"nlopt:LN_BOBYQA": {optimizer: {type: "nlopt:LN_BOBYQA"}}
"nlopt:GN_ISRES": {optimizer: {type: "nlopt:GN_ISRES"}}
"nlopt:AUGLAG": {optimizer: {type: "nlopt:AUGLAG"}}
"nlopt:AUGLAG_EQ": {optimizer: {type: "nlopt:AUGLAG_EQ"}}
"nlopt:G_MLSL": {optimizer: {type: "nlopt:G_MLSL"}}
"nlopt:G_MLSL_LDS": {optimizer: {type: "nlopt:G_MLSL_LDS"}}
"nlopt:GN_ESCH": {optimizer: {type: "nlopt:GN_ESCH"}}
"nlopt:GN_AGS": {optimizer: {type: "nlopt:GN_AGS"}, refused: "is not available: the installed NLopt was built without it"}
