g3 1 1 0	# problem unknown
 3 2 1 0 2 	# vars, constraints, objectives, ranges, eqns
 2 0 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 3 0 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 6 3 	# nonzeros in Jacobian, obj. gradient
 5 4	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#cons1
o54	# sumlist
3	# (n)
o5	#^
v0	#x[1]
n2
o5	#^
v1	#x[2]
n2
o5	#^
v2	#x[3]
n2
C1	#cons2
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v0	#x[1]
n-1.0
n2
o5	#^
v1	#x[2]
n2
o5	#^
v2	#x[3]
n2
O0 0	#f
n0
x3	# initial guess
0 5.0	#x[1]
1 0.0001	#x[2]
2 -0.0001	#x[3]
r	#2 ranges (rhs's)
4 9.0	#cons1
4 9.0	#cons2
b	#3 bounds (on variables)
3	#x[1]
3	#x[2]
3	#x[3]
k2	#intermediate Jacobian column lengths
2
4
J0 3	#cons1
0 0
1 0
2 0
J1 3	#cons2
0 0
1 0
2 0
G0 3	#f
0 -1
1 -1
2 -1
