g3 1 1 0	# problem unknown
 19 8 1 0 8 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 19 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 28 19 	# nonzeros in Jacobian, obj. gradient
 10 11	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#balance[1]
n0
C1	#balance[2]
n0
C2	#balance[3]
n0
C3	#balance[4]
n0
C4	#balance[5]
n0
C5	#balance[6]
n0
C6	#balance[7]
n0
C7	#balance[8]
n0
O0 0	#f
o54	# sumlist
19	# (n)
o2	#*
n5.0
o5	#^
o0	#+
v0	#s[Feed]
n-31
n2
o5	#^
o0	#+
v1	#s[Effluent]
n-36
n2
o5	#^
o0	#+
v2	#s[MF_ohd]
n-20
n2
o2	#*
n3.0000000300000003
o5	#^
o0	#+
v3	#s[HCN]
n-3
n2
o2	#*
n3.0000000300000003
o5	#^
o0	#+
v4	#s[LCO]
n-5
n2
o2	#*
n3.0000000300000003
o5	#^
o0	#+
v5	#s[HCO]
n-3.5
n2
o5	#^
o0	#+
v6	#s[MF_btms]
n-4.2
n2
o5	#^
o0	#+
v7	#s[Decant]
n-0.9
n2
o5	#^
o0	#+
v8	#s[Dec_recy]
n-3.9
n2
o5	#^
o0	#+
v9	#s[Off_gas]
n-2.2
n2
o5	#^
o0	#+
v10	#s[DC4_feed]
n-22.8
n2
o5	#^
o0	#+
v11	#s[DC3_feed]
n-6.8
n2
o5	#^
o0	#+
v12	#s[DC4_btms]
n-19
n2
o5	#^
o0	#+
v13	#s[Lean_oil]
n-8.5
n2
o2	#*
n3.0000000300000003
o5	#^
o0	#+
v14	#s[Propane]
n-2.2
n2
o2	#*
n3.0000000300000003
o5	#^
o0	#+
v15	#s[Butane]
n-2.5
n2
o5	#^
o0	#+
v16	#s[C8spl_fd]
n-10.8
n2
o2	#*
n3.0000000300000003
o5	#^
o0	#+
v17	#s[LCN]
n-6.5
n2
o2	#*
n3.0000000300000003
o5	#^
o0	#+
v18	#s[MCN]
n-6.5
n2
x19	# initial guess
0 1.0	#s[Feed]
1 1.0	#s[Effluent]
2 1.0	#s[MF_ohd]
3 1.0	#s[HCN]
4 1.0	#s[LCO]
5 1.0	#s[HCO]
6 1.0	#s[MF_btms]
7 1.0	#s[Decant]
8 1.0	#s[Dec_recy]
9 1.0	#s[Off_gas]
10 1.0	#s[DC4_feed]
11 1.0	#s[DC3_feed]
12 1.0	#s[DC4_btms]
13 1.0	#s[Lean_oil]
14 1.0	#s[Propane]
15 1.0	#s[Butane]
16 1.0	#s[C8spl_fd]
17 1.0	#s[LCN]
18 1.0	#s[MCN]
r	#8 ranges (rhs's)
4 0	#balance[1]
4 0	#balance[2]
4 0	#balance[3]
4 0	#balance[4]
4 0	#balance[5]
4 0	#balance[6]
4 0	#balance[7]
4 0	#balance[8]
b	#19 bounds (on variables)
3	#s[Feed]
3	#s[Effluent]
3	#s[MF_ohd]
3	#s[HCN]
3	#s[LCO]
3	#s[HCO]
3	#s[MF_btms]
3	#s[Decant]
3	#s[Dec_recy]
3	#s[Off_gas]
3	#s[DC4_feed]
3	#s[DC3_feed]
3	#s[DC4_btms]
3	#s[Lean_oil]
3	#s[Propane]
3	#s[Butane]
3	#s[C8spl_fd]
3	#s[LCN]
3	#s[MCN]
k18	#intermediate Jacobian column lengths
1
3
5
6
7
8
10
11
13
14
16
18
20
22
23
24
26
27
J0 3	#balance[1]
0 1
1 -1
8 1
J1 6	#balance[2]
1 1
2 -1
3 -1
4 -1
5 -1
6 -1
J2 3	#balance[3]
6 1
7 -1
8 -1
J3 4	#balance[4]
2 1
9 -1
10 -1
13 1
J4 3	#balance[5]
10 1
11 -1
12 -1
J5 3	#balance[6]
12 1
13 -1
16 -1
J6 3	#balance[7]
11 1
14 -1
15 -1
J7 3	#balance[8]
16 1
17 -1
18 -1
G0 19	#f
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
10 0
11 0
12 0
13 0
14 0
15 0
16 0
17 0
18 0
