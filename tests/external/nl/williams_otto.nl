g3 1 1 0	# problem unknown
 8 6 1 0 6 	# vars, constraints, objectives, ranges, eqns
 6 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 8 3 3 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 30 3 	# nonzeros in Jacobian, obj. gradient
 6 4	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#bal_A
o0	#+
o16	#-
o2	#*
o0	#+
v2	#FB
n1.8275
v3	#X[A]
o2	#*
n-2105.0
o2	#*
o2	#*
o2	#*
n1659900.0
o44	#exp
o3	# /
n-6666.7
o0	#+
v7	#TR
n273.15
v3	#X[A]
v4	#X[B]
C1	#bal_B
o54	# sumlist
3	# (n)
o16	#-
o2	#*
o0	#+
v2	#FB
n1.8275
v4	#X[B]
o2	#*
n-2105.0
o2	#*
o2	#*
o2	#*
n1659900.0
o44	#exp
o3	# /
n-6666.7
o0	#+
v7	#TR
n273.15
v3	#X[A]
v4	#X[B]
o2	#*
n-2105.0
o2	#*
o2	#*
o2	#*
n721170000.0
o44	#exp
o3	# /
n-8333.3
o0	#+
v7	#TR
n273.15
v4	#X[B]
v5	#X[C]
C2	#bal_C
o54	# sumlist
4	# (n)
o2	#*
o16	#-
o0	#+
v2	#FB
n1.8275
v5	#X[C]
o2	#*
n4210.0
o2	#*
o2	#*
o2	#*
n1659900.0
o44	#exp
o3	# /
n-6666.7
o0	#+
v7	#TR
n273.15
v3	#X[A]
v4	#X[B]
o2	#*
n-4210.0
o2	#*
o2	#*
o2	#*
n721170000.0
o44	#exp
o3	# /
n-8333.3
o0	#+
v7	#TR
n273.15
v4	#X[B]
v5	#X[C]
o2	#*
n-2105.0
o2	#*
o2	#*
o2	#*
n2674500000000.0
o44	#exp
o3	# /
n-11111.0
o0	#+
v7	#TR
n273.15
v5	#X[C]
v1	#X[P]
C3	#bal_E
o0	#+
o2	#*
o16	#-
o0	#+
v2	#FB
n1.8275
v0	#X[E]
o2	#*
n4210.0
o2	#*
o2	#*
o2	#*
n721170000.0
o44	#exp
o3	# /
n-8333.3
o0	#+
v7	#TR
n273.15
v4	#X[B]
v5	#X[C]
C4	#bal_G
o0	#+
o2	#*
o16	#-
o0	#+
v2	#FB
n1.8275
v6	#X[G]
o2	#*
n3157.5
o2	#*
o2	#*
o2	#*
n2674500000000.0
o44	#exp
o3	# /
n-11111.0
o0	#+
v7	#TR
n273.15
v5	#X[C]
v1	#X[P]
C5	#bal_P
o54	# sumlist
3	# (n)
o2	#*
o16	#-
o0	#+
v2	#FB
n1.8275
v1	#X[P]
o2	#*
n2105.0
o2	#*
o2	#*
o2	#*
n721170000.0
o44	#exp
o3	# /
n-8333.3
o0	#+
v7	#TR
n273.15
v4	#X[B]
v5	#X[C]
o2	#*
n-1052.5
o2	#*
o2	#*
o2	#*
n2674500000000.0
o44	#exp
o3	# /
n-11111.0
o0	#+
v7	#TR
n273.15
v5	#X[C]
v1	#X[P]
O0 1	#profit
o0	#+
o0	#+
o2	#*
o2	#*
n1143.38
v1	#X[P]
o0	#+
v2	#FB
n1.8275
o2	#*
o2	#*
n25.92
v0	#X[E]
o0	#+
v2	#FB
n1.8275
n-139.310325
x8	# initial guess
0 0.3	#X[E]
1 0.1	#X[P]
2 4.0	#FB
3 0.1	#X[A]
4 0.4	#X[B]
5 0.02	#X[C]
6 0.05	#X[G]
7 80.0	#TR
r	#6 ranges (rhs's)
4 -1.8275	#bal_A
4 0.0	#bal_B
4 0.0	#bal_C
4 0.0	#bal_E
4 0.0	#bal_G
4 0.0	#bal_P
b	#8 bounds (on variables)
0 0.0 1.0	#X[E]
0 0.0 1.0	#X[P]
0 3.0 6.0	#FB
0 0.0 1.0	#X[A]
0 0.0 1.0	#X[B]
0 0.0 1.0	#X[C]
0 0.0 1.0	#X[G]
0 70.0 100.0	#TR
k7	#intermediate Jacobian column lengths
1
4
10
13
18
23
24
J0 4	#bal_A
2 0
3 0
4 0
7 0
J1 5	#bal_B
2 1
3 0
4 0
5 0
7 0
J2 6	#bal_C
1 0
2 0
3 0
4 0
5 0
7 0
J3 5	#bal_E
0 0
2 0
4 0
5 0
7 0
J4 5	#bal_G
1 0
2 0
5 0
6 0
7 0
J5 5	#bal_P
1 0
2 0
4 0
5 0
7 0
G0 3	#profit
0 0
1 0
2 -114.34
