g3 1 1 0	# problem unknown
 4 0 1 0 0 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 4 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 0 4 	# nonzeros in Jacobian, obj. gradient
 1 1	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
O0 0	#f
o54	# sumlist
31	# (n)
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-3.2003886153690004
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n3.2003886153690004
v3	#D
n78.596218
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-3.046173318241
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n3.046173318241
v3	#D
n65.77963
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-2.749172911969
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n2.749172911969
v3	#D
n43.96947
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-2.4674000736160004
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n2.4674000736160004
v3	#D
n27.038816
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-2.2008612609
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n2.2008612609
v3	#D
n14.6126
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-1.949550365169
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n1.949550365169
v3	#D
n6.2614
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-1.7134731460089998
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n1.7134731460089998
v3	#D
n1.53833
n2
o5	#^
o16	#-
o0	#+
o2	#*
n1.485015206544
v0	#A
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n1.485015206544
v3	#D
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-1.2870085672959999
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n1.2870085672959999
v3	#D
n1.188045
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-1.0966236512040002
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n1.0966236512040002
v3	#D
n4.6841
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-0.7615442022250001
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n0.7615442022250001
v3	#D
n16.9321
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-0.487388289424
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n0.487388289424
v3	#D
n33.6988
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-0.27415591280100005
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n0.27415591280100005
v3	#D
n52.3664
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-0.121847072356
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n0.121847072356
v3	#D
n70.163
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-0.030461768089
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n0.030461768089
v3	#D
n83.4221
n2
o5	#^
o0	#+
o16	#-
o3	# /
v1	#B
v2	#C
n88.3995
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-3.2003886153690004
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n3.2003886153690004
v3	#D
n78.596218
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-3.046173318241
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n3.046173318241
v3	#D
n65.77963
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-2.749172911969
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n2.749172911969
v3	#D
n43.96947
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-2.4674000736160004
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n2.4674000736160004
v3	#D
n27.038816
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-2.2008612609
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n2.2008612609
v3	#D
n14.6126
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-1.949550365169
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n1.949550365169
v3	#D
n6.2614
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-1.7134731460089998
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n1.7134731460089998
v3	#D
n1.53833
n2
o5	#^
o16	#-
o0	#+
o2	#*
n1.485015206544
v0	#A
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n1.485015206544
v3	#D
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-1.2870085672959999
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n1.2870085672959999
v3	#D
n1.188045
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-1.0966236512040002
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n1.0966236512040002
v3	#D
n4.6841
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-0.7615442022250001
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n0.7615442022250001
v3	#D
n16.9321
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-0.487388289424
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n0.487388289424
v3	#D
n33.6988
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-0.27415591280100005
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n0.27415591280100005
v3	#D
n52.3664
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-0.121847072356
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n0.121847072356
v3	#D
n70.163
n2
o5	#^
o54	# sumlist
3	# (n)
o2	#*
n-0.030461768089
v0	#A
o16	#-
o3	# /
v1	#B
o0	#+
v2	#C
o3	# /
n0.030461768089
v3	#D
n83.4221
n2
x4	# initial guess
0 1.0	#A
1 1.0	#B
2 1.0	#C
3 1.0	#D
r	#0 ranges (rhs's)
b	#4 bounds (on variables)
3	#A
2 1e-05	#B
2 1e-05	#C
2 1e-05	#D
k3	#intermediate Jacobian column lengths
0
0
0
G0 4	#f
0 0
1 0
2 0
3 0
