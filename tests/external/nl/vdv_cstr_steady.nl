g3 1 1 0	# problem unknown
 6 4 1 0 4 	# vars, constraints, objectives, ranges, eqns
 3 0 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 4 0 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 15 1 	# nonzeros in Jacobian, obj. gradient
 5 2	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#ss[1]
o54	# sumlist
3	# (n)
o2	#*
v1	#F
o0	#+
o2	#*
n-1
v2	#Ca
n5.1
o16	#-
o2	#*
o2	#*
n1287000000000.0
o44	#exp
o3	# /
n-9758.3
o0	#+
v3	#TR
n273.15
v2	#Ca
o16	#-
o2	#*
o2	#*
n9043000000.0
o44	#exp
o3	# /
n-8560.0
o0	#+
v3	#TR
n273.15
o5	#^
v2	#Ca
n2
C1	#ss[2]
o54	# sumlist
3	# (n)
o2	#*
o2	#*
n-1
v1	#F
v0	#Cb
o2	#*
o2	#*
n1287000000000.0
o44	#exp
o3	# /
n-9758.3
o0	#+
v3	#TR
n273.15
v2	#Ca
o16	#-
o2	#*
o2	#*
n1287000000000.0
o44	#exp
o3	# /
n-9758.3
o0	#+
v3	#TR
n273.15
v0	#Cb
C2	#ss[3]
o0	#+
o2	#*
n-0.35562611177613196
o54	# sumlist
3	# (n)
o2	#*
n4.2
o2	#*
o2	#*
n1287000000000.0
o44	#exp
o3	# /
n-9758.3
o0	#+
v3	#TR
n273.15
v2	#Ca
o2	#*
n-11.0
o2	#*
o2	#*
n1287000000000.0
o44	#exp
o3	# /
n-9758.3
o0	#+
v3	#TR
n273.15
v0	#Cb
o2	#*
n-41.85
o2	#*
o2	#*
n9043000000.0
o44	#exp
o3	# /
n-8560.0
o0	#+
v3	#TR
n273.15
o5	#^
v2	#Ca
n2
o2	#*
v1	#F
o0	#+
o2	#*
n-1
v3	#TR
n130.0
C3	#ss[4]
n0
O0 0	#obj
n0
x6	# initial guess
0 0.5	#Cb
1 18.83	#F
2 0.8	#Ca
3 134.14	#TR
4 130.0	#TK
5 -4495.7	#Q
r	#4 ranges (rhs's)
4 0	#ss[1]
4 0	#ss[2]
4 0.0	#ss[3]
4 0.0	#ss[4]
b	#6 bounds (on variables)
0 0.1 2.0	#Cb
0 5.0 100.0	#F
0 0.1 2.0	#Ca
0 50.0 140.0	#TR
0 50.0 140.0	#TK
0 -8500.0 0.0	#Q
k5	#intermediate Jacobian column lengths
2
5
8
12
14
J0 3	#ss[1]
1 0
2 0
3 0
J1 4	#ss[2]
0 0
1 0
2 0
3 0
J2 5	#ss[3]
0 0
1 0
2 0
3 -30.797718658990338
4 30.797718658990338
J3 3	#ss[4]
3 86.688
4 -86.688
5 0.1
G0 1	#obj
0 -1
