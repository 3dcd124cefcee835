g3 1 1 0	# problem unknown
 9 10 1 0 6 	# vars, constraints, objectives, ranges, eqns
 8 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 9 2 2 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 42 2 	# nonzeros in Jacobian, obj. gradient
 3 4	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#C3
o0	#+
o16	#-
o5	#^
v0	#x[1]
n2
o16	#-
o5	#^
v7	#x[8]
n2
C1	#C4
o0	#+
o16	#-
o5	#^
v1	#x[2]
n2
o16	#-
o5	#^
v8	#x[9]
n2
C2	#C5
o54	# sumlist
3	# (n)
o2	#*
o2	#*
v4	#x[5]
v5	#x[6]
o41	#sin
o0	#+
o2	#*
n-1
v2	#x[3]
n-0.25
o2	#*
o2	#*
v4	#x[5]
v6	#x[7]
o41	#sin
o0	#+
o2	#*
n-1
v3	#x[4]
n-0.25
o2	#*
n0.4948079185090459
o5	#^
v4	#x[5]
n2
C3	#C6
o54	# sumlist
3	# (n)
o2	#*
o2	#*
v4	#x[5]
v5	#x[6]
o41	#sin
o0	#+
v2	#x[3]
n-0.25
o2	#*
o2	#*
v5	#x[6]
v6	#x[7]
o41	#sin
o54	# sumlist
3	# (n)
v2	#x[3]
o2	#*
n-1
v3	#x[4]
n-0.25
o2	#*
n0.4948079185090459
o5	#^
v5	#x[6]
n2
C4	#C7
o54	# sumlist
3	# (n)
o2	#*
o2	#*
v4	#x[5]
v6	#x[7]
o41	#sin
o0	#+
v3	#x[4]
n-0.25
o2	#*
o2	#*
v5	#x[6]
v6	#x[7]
o41	#sin
o54	# sumlist
3	# (n)
v3	#x[4]
o2	#*
n-1
v2	#x[3]
n-0.25
o2	#*
n0.4948079185090459
o5	#^
v6	#x[7]
n2
C5	#C8
o54	# sumlist
4	# (n)
o2	#*
o2	#*
v4	#x[5]
v5	#x[6]
o46	#cos
o0	#+
o2	#*
n-1
v2	#x[3]
n-0.25
o2	#*
o2	#*
v4	#x[5]
v6	#x[7]
o46	#cos
o0	#+
o2	#*
n-1
v3	#x[4]
n-0.25
o2	#*
n-1.9378248434212895
o5	#^
v4	#x[5]
n2
o2	#*
n0.0377975808
o5	#^
v4	#x[5]
n2
C6	#C9
o54	# sumlist
4	# (n)
o2	#*
o2	#*
v4	#x[5]
v5	#x[6]
o46	#cos
o0	#+
v2	#x[3]
n-0.25
o2	#*
o2	#*
v5	#x[6]
v6	#x[7]
o46	#cos
o54	# sumlist
3	# (n)
v2	#x[3]
o2	#*
n-1
v3	#x[4]
n-0.25
o2	#*
n-1.9378248434212895
o5	#^
v5	#x[6]
n2
o2	#*
n0.0377975808
o5	#^
v5	#x[6]
n2
C7	#C10
o54	# sumlist
4	# (n)
o2	#*
o2	#*
v4	#x[5]
v6	#x[7]
o46	#cos
o0	#+
v3	#x[4]
n-0.25
o2	#*
o2	#*
v5	#x[6]
v6	#x[7]
o46	#cos
o54	# sumlist
3	# (n)
v3	#x[4]
o2	#*
n-1
v2	#x[3]
n-0.25
o2	#*
n-1.9378248434212895
o5	#^
v6	#x[7]
n2
o2	#*
n0.0377975808
o5	#^
v6	#x[7]
n2
C8	#C1
n0
C9	#C2
n0
O0 0	#obj
o0	#+
o2	#*
n1e-06
o5	#^
v0	#x[1]
n3
o2	#*
n5.22074e-07
o5	#^
v1	#x[2]
n3
x9	# initial guess
0 0.0	#x[1]
1 0.0	#x[2]
2 0.0	#x[3]
3 0.0	#x[4]
4 0.0	#x[5]
5 0.0	#x[6]
6 0.0	#x[7]
7 0.0	#x[8]
8 0.0	#x[9]
r	#10 ranges (rhs's)
2 -2250000	#C3
2 -2250000	#C4
4 -20070.4	#C5
4 -20070.4	#C6
4 -44244.143104	#C7
4 10035.2	#C8
4 10035.2	#C9
4 -1150.937088	#C10
2 -0.55	#C1
2 -0.55	#C2
b	#9 bounds (on variables)
2 0	#x[1]
2 0	#x[2]
0 -0.55 0.55	#x[3]
0 -0.55 0.55	#x[4]
0 196 252	#x[5]
0 196 252	#x[6]
0 196 252	#x[7]
0 -400 800	#x[8]
0 -400 800	#x[9]
k8	#intermediate Jacobian column lengths
2
4
12
20
26
32
38
40
J0 2	#C3
0 0
7 0
J1 2	#C4
1 0
8 0
J2 6	#C5
0 -50.176
2 0
3 0
4 0
5 0
6 0
J3 6	#C6
1 -50.176
2 0
3 0
4 0
5 0
6 0
J4 5	#C7
2 0
3 0
4 0
5 0
6 0
J5 6	#C8
2 0
3 0
4 0
5 0
6 0
7 50.176
J6 6	#C9
2 0
3 0
4 0
5 0
6 0
8 50.176
J7 5	#C10
2 0
3 0
4 0
5 0
6 0
J8 2	#C1
2 -1
3 1
J9 2	#C2
2 1
3 -1
G0 2	#obj
0 3
1 2
