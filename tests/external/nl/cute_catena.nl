g3 1 1 0	# problem unknown
 32 11 1 0 11 	# vars, constraints, objectives, ranges, eqns
 11 0 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 32 0 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 62 11 	# nonzeros in Jacobian, obj. gradient
 9 5	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#cons1[1]
o54	# sumlist
3	# (n)
o5	#^
v11	#x[1]
n2
o5	#^
v0	#y[1]
n2
o5	#^
v21	#z[1]
n2
C1	#cons1[2]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v12	#x[2]
o2	#*
n-1
v11	#x[1]
n2
o5	#^
o0	#+
v1	#y[2]
o2	#*
n-1
v0	#y[1]
n2
o5	#^
o0	#+
v22	#z[2]
o2	#*
n-1
v21	#z[1]
n2
C2	#cons1[3]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v13	#x[3]
o2	#*
n-1
v12	#x[2]
n2
o5	#^
o0	#+
v2	#y[3]
o2	#*
n-1
v1	#y[2]
n2
o5	#^
o0	#+
v23	#z[3]
o2	#*
n-1
v22	#z[2]
n2
C3	#cons1[4]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v14	#x[4]
o2	#*
n-1
v13	#x[3]
n2
o5	#^
o0	#+
v3	#y[4]
o2	#*
n-1
v2	#y[3]
n2
o5	#^
o0	#+
v24	#z[4]
o2	#*
n-1
v23	#z[3]
n2
C4	#cons1[5]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v15	#x[5]
o2	#*
n-1
v14	#x[4]
n2
o5	#^
o0	#+
v4	#y[5]
o2	#*
n-1
v3	#y[4]
n2
o5	#^
o0	#+
v25	#z[5]
o2	#*
n-1
v24	#z[4]
n2
C5	#cons1[6]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v16	#x[6]
o2	#*
n-1
v15	#x[5]
n2
o5	#^
o0	#+
v5	#y[6]
o2	#*
n-1
v4	#y[5]
n2
o5	#^
o0	#+
v26	#z[6]
o2	#*
n-1
v25	#z[5]
n2
C6	#cons1[7]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v17	#x[7]
o2	#*
n-1
v16	#x[6]
n2
o5	#^
o0	#+
v6	#y[7]
o2	#*
n-1
v5	#y[6]
n2
o5	#^
o0	#+
v27	#z[7]
o2	#*
n-1
v26	#z[6]
n2
C7	#cons1[8]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v18	#x[8]
o2	#*
n-1
v17	#x[7]
n2
o5	#^
o0	#+
v7	#y[8]
o2	#*
n-1
v6	#y[7]
n2
o5	#^
o0	#+
v28	#z[8]
o2	#*
n-1
v27	#z[7]
n2
C8	#cons1[9]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v19	#x[9]
o2	#*
n-1
v18	#x[8]
n2
o5	#^
o0	#+
v8	#y[9]
o2	#*
n-1
v7	#y[8]
n2
o5	#^
o0	#+
v29	#z[9]
o2	#*
n-1
v28	#z[8]
n2
C9	#cons1[10]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v20	#x[10]
o2	#*
n-1
v19	#x[9]
n2
o5	#^
o0	#+
v9	#y[10]
o2	#*
n-1
v8	#y[9]
n2
o5	#^
o0	#+
v30	#z[10]
o2	#*
n-1
v29	#z[9]
n2
C10	#cons1[11]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
o2	#*
n-1
v20	#x[10]
n6.6
n2
o5	#^
o0	#+
v10	#y[11]
o2	#*
n-1
v9	#y[10]
n2
o5	#^
o0	#+
v31	#z[11]
o2	#*
n-1
v30	#z[10]
n2
O0 0	#f
n0.0
x32	# initial guess
0 -0.6	#y[1]
1 -1.2	#y[2]
2 -1.7999999999999998	#y[3]
3 -2.4	#y[4]
4 -3.0	#y[5]
5 -3.5999999999999996	#y[6]
6 -4.199999999999999	#y[7]
7 -4.8	#y[8]
8 -5.3999999999999995	#y[9]
9 -6.0	#y[10]
10 -6.6	#y[11]
11 0.6	#x[1]
12 1.2	#x[2]
13 1.7999999999999998	#x[3]
14 2.4	#x[4]
15 3.0	#x[5]
16 3.5999999999999996	#x[6]
17 4.199999999999999	#x[7]
18 4.8	#x[8]
19 5.3999999999999995	#x[9]
20 6.0	#x[10]
21 0.0	#z[1]
22 0.0	#z[2]
23 0.0	#z[3]
24 0.0	#z[4]
25 0.0	#z[5]
26 0.0	#z[6]
27 0.0	#z[7]
28 0.0	#z[8]
29 0.0	#z[9]
30 0.0	#z[10]
31 0.0	#z[11]
r	#11 ranges (rhs's)
4 1.0	#cons1[1]
4 1.0	#cons1[2]
4 1.0	#cons1[3]
4 1.0	#cons1[4]
4 1.0	#cons1[5]
4 1.0	#cons1[6]
4 1.0	#cons1[7]
4 1.0	#cons1[8]
4 1.0	#cons1[9]
4 1.0	#cons1[10]
4 1.0	#cons1[11]
b	#32 bounds (on variables)
3	#y[1]
3	#y[2]
3	#y[3]
3	#y[4]
3	#y[5]
3	#y[6]
3	#y[7]
3	#y[8]
3	#y[9]
3	#y[10]
3	#y[11]
3	#x[1]
3	#x[2]
3	#x[3]
3	#x[4]
3	#x[5]
3	#x[6]
3	#x[7]
3	#x[8]
3	#x[9]
3	#x[10]
3	#z[1]
3	#z[2]
3	#z[3]
3	#z[4]
3	#z[5]
3	#z[6]
3	#z[7]
3	#z[8]
3	#z[9]
3	#z[10]
3	#z[11]
k31	#intermediate Jacobian column lengths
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
21
23
25
27
29
31
33
35
37
39
41
43
45
47
49
51
53
55
57
59
61
J0 3	#cons1[1]
0 0
11 0
21 0
J1 6	#cons1[2]
0 0
1 0
11 0
12 0
21 0
22 0
J2 6	#cons1[3]
1 0
2 0
12 0
13 0
22 0
23 0
J3 6	#cons1[4]
2 0
3 0
13 0
14 0
23 0
24 0
J4 6	#cons1[5]
3 0
4 0
14 0
15 0
24 0
25 0
J5 6	#cons1[6]
4 0
5 0
15 0
16 0
25 0
26 0
J6 6	#cons1[7]
5 0
6 0
16 0
17 0
26 0
27 0
J7 6	#cons1[8]
6 0
7 0
17 0
18 0
27 0
28 0
J8 6	#cons1[9]
7 0
8 0
18 0
19 0
28 0
29 0
J9 6	#cons1[10]
8 0
9 0
19 0
20 0
29 0
30 0
J10 5	#cons1[11]
9 0
10 0
20 0
30 0
31 0
G0 11	#f
0 445.90909090909093
1 445.90909090909093
2 445.90909090909093
3 445.90909090909093
4 445.90909090909093
5 445.90909090909093
6 445.90909090909093
7 445.90909090909093
8 445.90909090909093
9 445.90909090909093
10 222.95454545454547
