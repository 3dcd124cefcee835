g3 1 1 0	# problem unknown
 8 10 1 0 4 	# vars, constraints, objectives, ranges, eqns
 3 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 6 8 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 23 2 	# nonzeros in Jacobian, obj. gradient
 10 7	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#lin_1.ccon
o2	#*
v0	#l[1]
v3	#lin_1.v
C1	#lin_2.ccon
o2	#*
v1	#l[2]
v4	#lin_2.v
C2	#lin_3.ccon
o2	#*
v2	#l[3]
v5	#lin_3.v
C3	#KKT
n0
C4	#lin_1.c
n0
C5	#lin_1.ve
n0
C6	#lin_2.c
n0
C7	#lin_2.ve
n0
C8	#lin_3.c
n0
C9	#lin_3.ve
n0
O0 0	#f
o0	#+
o5	#^
o0	#+
v6	#x
n-5
n2
o5	#^
o0	#+
o2	#*
n2
v7	#y
n1
n2
x0	# initial guess
r	#10 ranges (rhs's)
1 0.0	#lin_1.ccon
1 0.0	#lin_2.ccon
1 0.0	#lin_3.ccon
4 2	#KKT
2 0	#lin_1.c
4 -3	#lin_1.ve
2 0	#lin_2.c
4 4	#lin_2.ve
2 0	#lin_3.c
4 7	#lin_3.ve
b	#8 bounds (on variables)
3	#l[1]
3	#l[2]
3	#l[3]
2 0	#lin_1.v
2 0	#lin_2.v
2 0	#lin_3.v
2 0	#x
2 0	#y
k7	#intermediate Jacobian column lengths
3
6
9
11
13
15
19
J0 2	#lin_1.ccon
0 0
3 0
J1 2	#lin_2.ccon
1 0
4 0
J2 2	#lin_3.ccon
2 0
5 0
J3 5	#KKT
0 1
1 -0.5
2 1
6 -1.5
7 2
J4 1	#lin_1.c
0 1
J5 3	#lin_1.ve
3 1
6 -3
7 1
J6 1	#lin_2.c
1 1
J7 3	#lin_2.ve
4 1
6 1
7 -0.5
J8 1	#lin_3.c
2 1
J9 3	#lin_3.ve
5 1
6 1
7 1
G0 2	#f
6 0
7 0
