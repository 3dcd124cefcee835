g3 1 1 0	# problem unknown
 10 3 1 0 3 	# vars, constraints, objectives, ranges, eqns
 3 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 10 10 10 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 14 10 	# nonzeros in Jacobian, obj. gradient
 5 5	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#cons1
o54	# sumlist
5	# (n)
o44	#exp
v0	#x[1]
o2	#*
n2
o44	#exp
v1	#x[2]
o2	#*
n2
o44	#exp
v2	#x[3]
o44	#exp
v5	#x[6]
o44	#exp
v9	#x[10]
C1	#cons2
o54	# sumlist
4	# (n)
o44	#exp
v3	#x[4]
o2	#*
n2
o44	#exp
v4	#x[5]
o44	#exp
v5	#x[6]
o44	#exp
v6	#x[7]
C2	#cons3
o54	# sumlist
5	# (n)
o44	#exp
v2	#x[3]
o44	#exp
v6	#x[7]
o44	#exp
v7	#x[8]
o2	#*
n2
o44	#exp
v8	#x[9]
o44	#exp
v9	#x[10]
O0 0	#obj
o54	# sumlist
10	# (n)
o2	#*
o44	#exp
v0	#x[1]
o54	# sumlist
3	# (n)
v0	#x[1]
o16	#-
o43	#log
o54	# sumlist
10	# (n)
o44	#exp
v0	#x[1]
o44	#exp
v1	#x[2]
o44	#exp
v2	#x[3]
o44	#exp
v3	#x[4]
o44	#exp
v4	#x[5]
o44	#exp
v5	#x[6]
o44	#exp
v6	#x[7]
o44	#exp
v7	#x[8]
o44	#exp
v8	#x[9]
o44	#exp
v9	#x[10]
n-6.089
o2	#*
o44	#exp
v1	#x[2]
o54	# sumlist
3	# (n)
v1	#x[2]
o16	#-
o43	#log
o54	# sumlist
10	# (n)
o44	#exp
v0	#x[1]
o44	#exp
v1	#x[2]
o44	#exp
v2	#x[3]
o44	#exp
v3	#x[4]
o44	#exp
v4	#x[5]
o44	#exp
v5	#x[6]
o44	#exp
v6	#x[7]
o44	#exp
v7	#x[8]
o44	#exp
v8	#x[9]
o44	#exp
v9	#x[10]
n-17.164
o2	#*
o44	#exp
v2	#x[3]
o54	# sumlist
3	# (n)
v2	#x[3]
o16	#-
o43	#log
o54	# sumlist
10	# (n)
o44	#exp
v0	#x[1]
o44	#exp
v1	#x[2]
o44	#exp
v2	#x[3]
o44	#exp
v3	#x[4]
o44	#exp
v4	#x[5]
o44	#exp
v5	#x[6]
o44	#exp
v6	#x[7]
o44	#exp
v7	#x[8]
o44	#exp
v8	#x[9]
o44	#exp
v9	#x[10]
n-34.054
o2	#*
o44	#exp
v3	#x[4]
o54	# sumlist
3	# (n)
v3	#x[4]
o16	#-
o43	#log
o54	# sumlist
10	# (n)
o44	#exp
v0	#x[1]
o44	#exp
v1	#x[2]
o44	#exp
v2	#x[3]
o44	#exp
v3	#x[4]
o44	#exp
v4	#x[5]
o44	#exp
v5	#x[6]
o44	#exp
v6	#x[7]
o44	#exp
v7	#x[8]
o44	#exp
v8	#x[9]
o44	#exp
v9	#x[10]
n-5.914
o2	#*
o44	#exp
v4	#x[5]
o54	# sumlist
3	# (n)
v4	#x[5]
o16	#-
o43	#log
o54	# sumlist
10	# (n)
o44	#exp
v0	#x[1]
o44	#exp
v1	#x[2]
o44	#exp
v2	#x[3]
o44	#exp
v3	#x[4]
o44	#exp
v4	#x[5]
o44	#exp
v5	#x[6]
o44	#exp
v6	#x[7]
o44	#exp
v7	#x[8]
o44	#exp
v8	#x[9]
o44	#exp
v9	#x[10]
n-24.721
o2	#*
o44	#exp
v5	#x[6]
o54	# sumlist
3	# (n)
v5	#x[6]
o16	#-
o43	#log
o54	# sumlist
10	# (n)
o44	#exp
v0	#x[1]
o44	#exp
v1	#x[2]
o44	#exp
v2	#x[3]
o44	#exp
v3	#x[4]
o44	#exp
v4	#x[5]
o44	#exp
v5	#x[6]
o44	#exp
v6	#x[7]
o44	#exp
v7	#x[8]
o44	#exp
v8	#x[9]
o44	#exp
v9	#x[10]
n-14.986
o2	#*
o44	#exp
v6	#x[7]
o54	# sumlist
3	# (n)
v6	#x[7]
o16	#-
o43	#log
o54	# sumlist
10	# (n)
o44	#exp
v0	#x[1]
o44	#exp
v1	#x[2]
o44	#exp
v2	#x[3]
o44	#exp
v3	#x[4]
o44	#exp
v4	#x[5]
o44	#exp
v5	#x[6]
o44	#exp
v6	#x[7]
o44	#exp
v7	#x[8]
o44	#exp
v8	#x[9]
o44	#exp
v9	#x[10]
n-24.1
o2	#*
o44	#exp
v7	#x[8]
o54	# sumlist
3	# (n)
v7	#x[8]
o16	#-
o43	#log
o54	# sumlist
10	# (n)
o44	#exp
v0	#x[1]
o44	#exp
v1	#x[2]
o44	#exp
v2	#x[3]
o44	#exp
v3	#x[4]
o44	#exp
v4	#x[5]
o44	#exp
v5	#x[6]
o44	#exp
v6	#x[7]
o44	#exp
v7	#x[8]
o44	#exp
v8	#x[9]
o44	#exp
v9	#x[10]
n-10.708
o2	#*
o44	#exp
v8	#x[9]
o54	# sumlist
3	# (n)
v8	#x[9]
o16	#-
o43	#log
o54	# sumlist
10	# (n)
o44	#exp
v0	#x[1]
o44	#exp
v1	#x[2]
o44	#exp
v2	#x[3]
o44	#exp
v3	#x[4]
o44	#exp
v4	#x[5]
o44	#exp
v5	#x[6]
o44	#exp
v6	#x[7]
o44	#exp
v7	#x[8]
o44	#exp
v8	#x[9]
o44	#exp
v9	#x[10]
n-26.662
o2	#*
o44	#exp
v9	#x[10]
o54	# sumlist
3	# (n)
v9	#x[10]
o16	#-
o43	#log
o54	# sumlist
10	# (n)
o44	#exp
v0	#x[1]
o44	#exp
v1	#x[2]
o44	#exp
v2	#x[3]
o44	#exp
v3	#x[4]
o44	#exp
v4	#x[5]
o44	#exp
v5	#x[6]
o44	#exp
v6	#x[7]
o44	#exp
v7	#x[8]
o44	#exp
v8	#x[9]
o44	#exp
v9	#x[10]
n-22.179
x10	# initial guess
0 -2.3	#x[1]
1 -2.3	#x[2]
2 -2.3	#x[3]
3 -2.3	#x[4]
4 -2.3	#x[5]
5 -2.3	#x[6]
6 -2.3	#x[7]
7 -2.3	#x[8]
8 -2.3	#x[9]
9 -2.3	#x[10]
r	#3 ranges (rhs's)
4 2	#cons1
4 1	#cons2
4 1	#cons3
b	#10 bounds (on variables)
0 -100 100	#x[1]
0 -100 100	#x[2]
0 -100 100	#x[3]
0 -100 100	#x[4]
0 -100 100	#x[5]
0 -100 100	#x[6]
0 -100 100	#x[7]
0 -100 100	#x[8]
0 -100 100	#x[9]
0 -100 100	#x[10]
k9	#intermediate Jacobian column lengths
1
2
4
5
6
8
10
11
12
J0 5	#cons1
0 0
1 0
2 0
5 0
9 0
J1 4	#cons2
3 0
4 0
5 0
6 0
J2 5	#cons3
2 0
6 0
7 0
8 0
9 0
G0 10	#obj
0 0
1 0
2 0
3 0
4 0
5 0
6 0
7 0
8 0
9 0
