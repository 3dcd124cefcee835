g3 1 1 0	# problem unknown
 23 18 1 0 18 	# vars, constraints, objectives, ranges, eqns
 14 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 7 7 7 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 53 7 	# nonzeros in Jacobian, obj. gradient
 10 4	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#constr5[2]
o16	#-
o2	#*
n312.5
o2	#*
n50
o41	#sin
v0	#x[1]
C1	#constr5[3]
o16	#-
o2	#*
n312.5
o2	#*
n50
o41	#sin
v1	#x[2]
C2	#constr5[4]
o16	#-
o2	#*
n1250.0
o2	#*
n75
o41	#sin
v2	#x[3]
C3	#constr5[5]
o16	#-
o2	#*
n1250.0
o2	#*
n75
o41	#sin
v3	#x[4]
C4	#constr5[6]
o16	#-
o2	#*
n1250.0
o2	#*
n75
o41	#sin
v4	#x[5]
C5	#constr5[7]
o16	#-
o2	#*
n4050.0
o2	#*
n100
o41	#sin
v5	#x[6]
C6	#constr5[8]
o16	#-
o2	#*
n4050.0
o2	#*
n100
o41	#sin
v6	#x[7]
C7	#constr6[2]
o16	#-
o2	#*
n25
o2	#*
n50
o41	#sin
v0	#x[1]
C8	#constr6[3]
o16	#-
o2	#*
n25
o2	#*
n50
o41	#sin
v1	#x[2]
C9	#constr6[4]
o16	#-
o2	#*
n50
o2	#*
n75
o41	#sin
v2	#x[3]
C10	#constr6[5]
o16	#-
o2	#*
n50
o2	#*
n75
o41	#sin
v3	#x[4]
C11	#constr6[6]
o16	#-
o2	#*
n50
o2	#*
n75
o41	#sin
v4	#x[5]
C12	#constr6[7]
o16	#-
o2	#*
n90
o2	#*
n100
o41	#sin
v5	#x[6]
C13	#constr6[8]
o16	#-
o2	#*
n90
o2	#*
n100
o41	#sin
v6	#x[7]
C14	#constr1
n0
C15	#constr2
n0
C16	#constr3
n0
C17	#constr4
n0
O0 0	#obj
o16	#-
o5	#^
o54	# sumlist
7	# (n)
o2	#*
n1250
o46	#cos
v0	#x[1]
o2	#*
n1250
o46	#cos
v1	#x[2]
o2	#*
n3750
o46	#cos
v2	#x[3]
o2	#*
n3750
o46	#cos
v3	#x[4]
o2	#*
n3750
o46	#cos
v4	#x[5]
o2	#*
n9000
o46	#cos
v5	#x[6]
o2	#*
n9000
o46	#cos
v6	#x[7]
n2
x7	# initial guess
0 0.5	#x[1]
1 0.5	#x[2]
2 0.5	#x[3]
3 0.5	#x[4]
4 0.5	#x[5]
5 0.5	#x[6]
6 0.5	#x[7]
r	#18 ranges (rhs's)
4 -10000.0	#constr5[2]
4 -10000.0	#constr5[3]
4 -40000.0	#constr5[4]
4 -40000.0	#constr5[5]
4 -40000.0	#constr5[6]
4 -129600.0	#constr5[7]
4 -129600.0	#constr5[8]
4 -800	#constr6[2]
4 -800	#constr6[3]
4 -1600	#constr6[4]
4 -1600	#constr6[5]
4 -1600	#constr6[6]
4 -2880	#constr6[7]
4 -2880	#constr6[8]
4 100000.0	#constr1
4 1000.0	#constr2
4 0	#constr3
4 0	#constr4
b	#23 bounds (on variables)
0 0 1.58	#x[1]
0 0 1.58	#x[2]
0 0 1.58	#x[3]
0 0 1.58	#x[4]
0 0 1.58	#x[5]
0 0 1.58	#x[6]
0 0 1.58	#x[7]
3	#q[1]
3	#q[2]
3	#q[3]
3	#q[4]
3	#q[5]
3	#q[6]
3	#q[7]
3	#q[8]
3	#s[1]
3	#s[2]
3	#s[3]
3	#s[4]
3	#s[5]
3	#s[6]
3	#s[7]
3	#s[8]
k22	#intermediate Jacobian column lengths
2
4
6
8
10
12
14
16
18
20
22
24
26
28
30
33
36
39
42
45
48
51
J0 4	#constr5[2]
0 0
7 -1
8 1
15 -25
J1 4	#constr5[3]
1 0
8 -1
9 1
16 -25
J2 4	#constr5[4]
2 0
9 -1
10 1
17 -50
J3 4	#constr5[5]
3 0
10 -1
11 1
18 -50
J4 4	#constr5[6]
4 0
11 -1
12 1
19 -50
J5 4	#constr5[7]
5 0
12 -1
13 1
20 -90
J6 4	#constr5[8]
6 0
13 -1
14 1
21 -90
J7 3	#constr6[2]
0 0
15 -1
16 1
J8 3	#constr6[3]
1 0
16 -1
17 1
J9 3	#constr6[4]
2 0
17 -1
18 1
J10 3	#constr6[5]
3 0
18 -1
19 1
J11 3	#constr6[6]
4 0
19 -1
20 1
J12 3	#constr6[7]
5 0
20 -1
21 1
J13 3	#constr6[8]
6 0
21 -1
22 1
J14 1	#constr1
14 1
J15 1	#constr2
22 1
J16 1	#constr3
7 1
J17 1	#constr4
15 1
G0 7	#obj
0 0
1 0
2 0
3 0
4 0
5 0
6 0
