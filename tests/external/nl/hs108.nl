g3 1 1 0	# problem unknown
 9 13 1 0 0 	# vars, constraints, objectives, ranges, eqns
 13 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 9 9 9 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 39 9 	# nonzeros in Jacobian, obj. gradient
 5 4	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#c[1]
o0	#+
o16	#-
o5	#^
v2	#x[3]
n2
o16	#-
o5	#^
v3	#x[4]
n2
C1	#c[2]
o0	#+
o16	#-
o5	#^
v4	#x[5]
n2
o16	#-
o5	#^
v5	#x[6]
n2
C2	#c[3]
o16	#-
o5	#^
v8	#x[9]
n2
C3	#c[4]
o0	#+
o16	#-
o5	#^
v0	#x[1]
n2
o16	#-
o5	#^
o0	#+
v1	#x[2]
o2	#*
n-1
v8	#x[9]
n2
C4	#c[5]
o0	#+
o16	#-
o5	#^
o0	#+
v0	#x[1]
o2	#*
n-1
v4	#x[5]
n2
o16	#-
o5	#^
o0	#+
v1	#x[2]
o2	#*
n-1
v5	#x[6]
n2
C5	#c[6]
o0	#+
o16	#-
o5	#^
o0	#+
v0	#x[1]
o2	#*
n-1
v6	#x[7]
n2
o16	#-
o5	#^
o0	#+
v1	#x[2]
o2	#*
n-1
v7	#x[8]
n2
C6	#c[7]
o0	#+
o16	#-
o5	#^
o0	#+
v2	#x[3]
o2	#*
n-1
v6	#x[7]
n2
o16	#-
o5	#^
o0	#+
v3	#x[4]
o2	#*
n-1
v7	#x[8]
n2
C7	#c[8]
o0	#+
o16	#-
o5	#^
o0	#+
v2	#x[3]
o2	#*
n-1
v4	#x[5]
n2
o16	#-
o5	#^
o0	#+
v3	#x[4]
o2	#*
n-1
v5	#x[6]
n2
C8	#c[9]
o0	#+
o16	#-
o5	#^
v6	#x[7]
n2
o16	#-
o5	#^
o0	#+
v7	#x[8]
o2	#*
n-1
v8	#x[9]
n2
C9	#c[10]
o0	#+
o2	#*
v0	#x[1]
v3	#x[4]
o16	#-
o2	#*
v1	#x[2]
v2	#x[3]
C10	#c[11]
o2	#*
v2	#x[3]
v8	#x[9]
C11	#c[12]
o2	#*
o2	#*
n-1
v4	#x[5]
v8	#x[9]
C12	#c[13]
o0	#+
o2	#*
v4	#x[5]
v7	#x[8]
o16	#-
o2	#*
v5	#x[6]
v6	#x[7]
O0 0	#obj
o2	#*
n-0.5
o54	# sumlist
6	# (n)
o2	#*
v0	#x[1]
v3	#x[4]
o16	#-
o2	#*
v1	#x[2]
v2	#x[3]
o2	#*
v2	#x[3]
v8	#x[9]
o16	#-
o2	#*
v4	#x[5]
v8	#x[9]
o2	#*
v4	#x[5]
v7	#x[8]
o16	#-
o2	#*
v5	#x[6]
v6	#x[7]
x9	# initial guess
0 1.0	#x[1]
1 1.0	#x[2]
2 1.0	#x[3]
3 1.0	#x[4]
4 1.0	#x[5]
5 1.0	#x[6]
6 1.0	#x[7]
7 1.0	#x[8]
8 1.0	#x[9]
r	#13 ranges (rhs's)
2 -1	#c[1]
2 -1	#c[2]
2 -1	#c[3]
2 -1	#c[4]
2 -1	#c[5]
2 -1	#c[6]
2 -1	#c[7]
2 -1	#c[8]
2 -1	#c[9]
2 0	#c[10]
2 0	#c[11]
2 0	#c[12]
2 0	#c[13]
b	#9 bounds (on variables)
3	#x[1]
3	#x[2]
3	#x[3]
3	#x[4]
3	#x[5]
3	#x[6]
3	#x[7]
3	#x[8]
2 0	#x[9]
k8	#intermediate Jacobian column lengths
4
8
13
17
22
26
30
34
J0 2	#c[1]
2 0
3 0
J1 2	#c[2]
4 0
5 0
J2 1	#c[3]
8 0
J3 3	#c[4]
0 0
1 0
8 0
J4 4	#c[5]
0 0
1 0
4 0
5 0
J5 4	#c[6]
0 0
1 0
6 0
7 0
J6 4	#c[7]
2 0
3 0
6 0
7 0
J7 4	#c[8]
2 0
3 0
4 0
5 0
J8 3	#c[9]
6 0
7 0
8 0
J9 4	#c[10]
0 0
1 0
2 0
3 0
J10 2	#c[11]
2 0
8 0
J11 2	#c[12]
4 0
8 0
J12 4	#c[13]
4 0
5 0
6 0
7 0
G0 9	#obj
0 0
1 0
2 0
3 0
4 0
5 0
6 0
7 0
8 0
