g3 1 1 0	# problem unknown
 2 0 1 0 0 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 2 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 0 2 	# nonzeros in Jacobian, obj. gradient
 1 4	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
O0 0	#f
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v0	#x[1]
n-1000000.0
n2
o5	#^
o0	#+
v1	#x[2]
n-2e-06
n2
o5	#^
o0	#+
o2	#*
v0	#x[1]
v1	#x[2]
n-2.0
n2
x2	# initial guess
0 1.0	#x[1]
1 1.0	#x[2]
r	#0 ranges (rhs's)
b	#2 bounds (on variables)
3	#x[1]
3	#x[2]
k1	#intermediate Jacobian column lengths
0
G0 2	#f
0 0
1 0
