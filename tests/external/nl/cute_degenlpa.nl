g3 1 1 0	# problem unknown
 20 14 1 0 14 	# vars, constraints, objectives, ranges, eqns
 0 0 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 0 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 78 9 	# nonzeros in Jacobian, obj. gradient
 8 5	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#cons[1]
n0
C1	#cons[2]
n0
C2	#cons[3]
n0
C3	#cons[4]
n0
C4	#cons[5]
n0
C5	#cons[6]
n0
C6	#cons[7]
n0
C7	#cons[8]
n0
C8	#cons[9]
n0
C9	#cons[10]
n0
C10	#cons[11]
n0
C11	#cons[12]
n0
C12	#cons[13]
n0
C13	#cons[14]
n0
O0 0	#f
n0
x20	# initial guess
0 1.0	#x[1]
1 1.0	#x[2]
2 1.0	#x[3]
3 1.0	#x[4]
4 1.0	#x[5]
5 1.0	#x[6]
6 1.0	#x[7]
7 1.0	#x[8]
8 1.0	#x[9]
9 1.0	#x[10]
10 1.0	#x[11]
11 1.0	#x[12]
12 1.0	#x[13]
13 1.0	#x[14]
14 1.0	#x[15]
15 1.0	#x[16]
16 1.0	#x[17]
17 1.0	#x[18]
18 1.0	#x[19]
19 1.0	#x[20]
r	#14 ranges (rhs's)
4 0.70785	#cons[1]
4 0	#cons[2]
4 0	#cons[3]
4 0	#cons[4]
4 0	#cons[5]
4 0	#cons[6]
4 0	#cons[7]
4 0	#cons[8]
4 0	#cons[9]
4 0	#cons[10]
4 0	#cons[11]
4 0	#cons[12]
4 0	#cons[13]
4 0	#cons[14]
b	#20 bounds (on variables)
0 0.0 1.0	#x[1]
0 0.0 1.0	#x[2]
0 0.0 1.0	#x[3]
0 0.0 1.0	#x[4]
0 0.0 1.0	#x[5]
0 0.0 1.0	#x[6]
0 0.0 1.0	#x[7]
0 0.0 1.0	#x[8]
0 0.0 1.0	#x[9]
0 0.0 1.0	#x[10]
0 0.0 1.0	#x[11]
0 0.0 1.0	#x[12]
0 0.0 1.0	#x[13]
0 0.0 1.0	#x[14]
0 0.0 1.0	#x[15]
0 0.0 1.0	#x[16]
0 0.0 1.0	#x[17]
0 0.0 1.0	#x[18]
0 0.0 1.0	#x[19]
0 0.0 1.0	#x[20]
k19	#intermediate Jacobian column lengths
4
9
14
19
22
26
30
33
37
40
44
49
54
58
62
67
69
71
76
J0 10	#cons[1]
0 1
1 2
2 2
3 2
4 1
5 2
6 2
7 1
8 2
9 1
J1 5	#cons[2]
0 0.326
1 -101
4 200
5 0.06
6 0.02
J2 5	#cons[3]
0 0.0066667
2 -1.03
5 200
7 0.06
8 0.02
J3 5	#cons[4]
0 0.00066667
3 -1.01
6 200
8 0.06
9 0.02
J4 5	#cons[5]
1 0.978
4 -201
10 100
11 0.03
12 0.01
J5 6	#cons[6]
1 0.01
2 0.489
5 -101.03
11 100
13 0.03
14 0.01
J6 6	#cons[7]
1 0.001
3 0.489
6 -101.03
12 100
14 0.03
15 0.01
J7 6	#cons[8]
2 0.001
3 0.01
8 -1.04
14 100
17 0.03
18 0.01
J8 5	#cons[9]
2 0.02
7 -1.06
13 100
16 0.03
18 0.01
J9 5	#cons[10]
3 0.002
9 -1.02
15 100
18 0.03
19 0.01
J10 4	#cons[11]
10 -2.5742e-06
12 0.00252
15 -0.61975
19 1.03
J11 4	#cons[12]
10 -0.00257
11 0.25221
13 -6.2
16 1.09
J12 6	#cons[13]
10 0.00629
11 -0.20555
12 -4.1106
14 101.04
15 505.1
18 -256.72
J13 6	#cons[14]
11 0.00841
12 -0.08406
13 -0.20667
15 20.658
17 1.07
18 -10.5
G0 9	#f
1 0.01
2 33.333
3 100.0
4 0.01
5 33.343
6 100.01
7 33.333
8 133.33
9 100.0
