g3 1 1 0	# problem unknown
 2 1 1 0 0 	# vars, constraints, objectives, ranges, eqns
 1 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 2 2 2 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 1 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 2 2 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
S4 1 scaling_factor
0 2.0
S5 1 scaling_factor
0 0.5
S6 1 scaling_factor
0 10.0
C0
o2
v0
v1
O0 0
o0
o5
o0
v0
n-2
n2
o5
o0
v1
n-3.2
n2
d1
0 0.25
x2
0 1.5
1 2
r
2 4
b
0 0 10
0 0 5
k1
1
J0 2
0 0
1 0
G0 2
0 0
1 0
