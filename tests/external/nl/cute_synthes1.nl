g3 1 1 0	# problem unknown
 6 6 1 0 0 	# vars, constraints, objectives, ranges, eqns
 2 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 2 2 2 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 16 6 	# nonzeros in Jacobian, obj. gradient
 3 2	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#n1
o0	#+
o2	#*
n0.8
o43	#log
o0	#+
v0	#x2
n1.0
o2	#*
n0.96
o43	#log
o54	# sumlist
3	# (n)
v1	#x1
o2	#*
n-1
v0	#x2
n1.0
C1	#n2
o0	#+
o43	#log
o0	#+
v0	#x2
n1.0
o2	#*
n1.2
o43	#log
o54	# sumlist
3	# (n)
v1	#x1
o2	#*
n-1
v0	#x2
n1.0
C2	#l3
n0
C3	#l4
n0
C4	#l5
n0
C5	#l6
n0
O0 0	#obj
o0	#+
o0	#+
o2	#*
n-18.0
o43	#log
o0	#+
v0	#x2
n1.0
o2	#*
n-19.2
o43	#log
o54	# sumlist
3	# (n)
v1	#x1
o2	#*
n-1
v0	#x2
n1.0
n10.0
x0	# initial guess
r	#6 ranges (rhs's)
2 0.0	#n1
2 -2.0	#n2
1 0	#l3
1 0	#l4
1 0	#l5
1 1.0	#l6
b	#6 bounds (on variables)
0 0.0 2.0	#x2
0 0.0 2.0	#x1
0 0.0 1.0	#y1
0 0.0 1.0	#y2
0 0.0 1.0	#y3
0 0.0 1.0	#x3
k5	#intermediate Jacobian column lengths
5
9
11
13
14
J0 3	#n1
0 0
1 0
5 -0.8
J1 4	#n2
0 0
1 0
4 -2.0
5 -1
J2 2	#l3
0 1
1 -1
J3 2	#l4
0 1
2 -2.0
J4 3	#l5
0 -1
1 1
3 -2.0
J5 2	#l6
2 1
3 1
G0 6	#obj
0 0
1 10.0
2 5.0
3 6.0
4 8.0
5 -7.0
