g3 1 1 0	# problem unknown
 8 6 1 0 0 	# vars, constraints, objectives, ranges, eqns
 3 0 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 8 0 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 17 3 	# nonzeros in Jacobian, obj. gradient
 3 4	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#c4
o2	#*
v0	#x[1]
v5	#x[6]
C1	#c5
o0	#+
o2	#*
v1	#x[2]
v6	#x[7]
o16	#-
o2	#*
v1	#x[2]
v3	#x[4]
C2	#c6
o0	#+
o2	#*
v2	#x[3]
v7	#x[8]
o16	#-
o2	#*
v2	#x[3]
v4	#x[5]
C3	#c1
n0
C4	#c2
n0
C5	#c3
n0
O0 0	#obj
n0
x8	# initial guess
0 5000	#x[1]
1 5000	#x[2]
2 5000	#x[3]
3 200	#x[4]
4 350	#x[5]
5 150	#x[6]
6 225	#x[7]
7 425	#x[8]
r	#6 ranges (rhs's)
2 -83333.33	#c4
2 0	#c5
2 1250000	#c6
2 -1.0	#c1
2 -1.0	#c2
2 -1.0	#c3
b	#8 bounds (on variables)
0 100 10000	#x[1]
0 1000 10000	#x[2]
0 1000 10000	#x[3]
0 10 1000	#x[4]
0 10 1000	#x[5]
0 10 1000	#x[6]
0 10 1000	#x[7]
0 10 1000	#x[8]
k7	#intermediate Jacobian column lengths
1
2
3
7
11
13
15
J0 3	#c4
0 -100
3 -833.3325
5 0
J1 4	#c5
1 0
3 1250
4 -1250
6 0
J2 3	#c6
2 0
4 2500
7 0
J3 2	#c1
3 -0.0025
5 -0.0025
J4 3	#c2
3 0.0025
4 -0.0025
6 -0.0025
J5 2	#c3
4 0.01
7 -0.01
G0 3	#obj
0 1
1 1
2 1
