g3 1 1 0	# problem unknown
 3 5 1 0 1 	# vars, constraints, objectives, ranges, eqns
 4 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 3 2 2 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 9 2 	# nonzeros in Jacobian, obj. gradient
 7 4	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#c1
o5	#^
v0	#x
n2
C1	#c2
o0	#+
o5	#^
o0	#+
v0	#x
n-1
n2
o5	#^
o0	#+
v1	#y
n-1
n2
C2	#c3.ve
o16	#-
o16	#-
o5	#^
v0	#x
n2
C3	#c3.ccon
o2	#*
v1	#y
v2	#c3.v
C4	#c3.c
n0
O0 0	#o
o5	#^
o54	# sumlist
3	# (n)
v0	#x
o2	#*
n-1
v1	#y
n-1
n2
x0	# initial guess
r	#5 ranges (rhs's)
1 2	#c1
1 3	#c2
4 1	#c3.ve
1 0.0	#c3.ccon
2 0	#c3.c
b	#3 bounds (on variables)
0 -1 2	#x
3	#y
2 0	#c3.v
k2	#intermediate Jacobian column lengths
3
7
J0 1	#c1
0 0
J1 2	#c2
0 0
1 0
J2 3	#c3.ve
0 0
1 -1
2 1
J3 2	#c3.ccon
1 0
2 0
J4 1	#c3.c
1 1
G0 2	#o
0 0
1 0
