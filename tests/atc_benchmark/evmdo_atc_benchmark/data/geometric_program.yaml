# Kim (2001) geometric-programming ATC benchmark, as restated by Tosserams et al. (2006):
# minimise z1^2 + z2^2 over z1..z14 > 0 with g1..g6 <= 0 and h1..h4 = 0.
# Bounds are the benchmark's positivity made finite for the local optimizers.
variable_bounds: {lower: 0.1, upper: 10.0}
# Every element starts from z = 1 (the usual start for this benchmark).
start_value: 1.0
# All-in-one optimum (SLSQP, all six inequalities active).
known_optimum:
  objective: 17.58871
  z: {z1: 2.8354, z2: 3.0901, z3: 2.3559, z4: 0.7598, z5: 0.8704, z6: 2.8120, z7: 0.9402,
      z8: 0.9719, z9: 0.8651, z10: 0.7965, z11: 1.3012, z12: 0.8409, z13: 1.7627, z14: 1.5492}

elements:
  atc_gp_top:
    description: "Top element: z3..z7 and a copy of the shared z11; objective z1^2 + z2^2 through h1, h2; g1, g2."
    variables: [z3, z4, z5, z6, z7, z11]
    outputs: [z1, z2, z3, z6, z11]
    constraints: [g1, g2]
    # target name: the top's own output it is compared with (the child's response arrives as the value)
    targets: {z3_response: z3, z6_response: z6, z11_response_child1: z11, z11_response_child2: z11}
    example_targets: {z3_response: 2.3559, z6_response: 2.8120, z11_response_child1: 1.3012, z11_response_child2: 1.3012}
    # one copy of z11 cannot match two different responses
    impossible_targets: {z11_response_child1: 1.0, z11_response_child2: 2.0}
  atc_gp_child1:
    description: "Child 1: z8..z11; returns z3 through h3 and its z11; g3, g4."
    variables: [z8, z9, z10, z11]
    outputs: [z3, z11]
    constraints: [g3, g4]
    targets: {z3_target: z3, z11_target: z11}
    example_targets: {z3_target: 2.3559, z11_target: 1.3012}
    # g3, g4 and h3 imply z3^2 >= 4 + z9^-2, so z3 = 1.5 is out of reach
    impossible_targets: {z3_target: 1.5}
  atc_gp_child2:
    description: "Child 2: z11..z14; returns z6 through h4 and its z11; g5, g6."
    variables: [z11, z12, z13, z14]
    outputs: [z6, z11]
    constraints: [g5, g6]
    targets: {z6_target: z6, z11_target: z11}
    # z6 = 2.8120 sits on the edge of reach (z6_min(z11 = 1.3012) = 2.81208); ask a little more
    example_targets: {z6_target: 2.9, z11_target: 1.3}
    # g5, g6 and h4 imply z6^2 >= 2 sqrt(2) + 3 z11^2 > 2.8, so z6 = 1 is out of reach
    impossible_targets: {z6_target: 1.0}

# The link map: top target <-> child target (each target names the output it is matched to).
links:
  - {parent_target: z3_response, child: atc_gp_child1, child_target: z3_target}
  - {parent_target: z11_response_child1, child: atc_gp_child1, child_target: z11_target}
  - {parent_target: z6_response, child: atc_gp_child2, child_target: z6_target}
  - {parent_target: z11_response_child2, child: atc_gp_child2, child_target: z11_target}
