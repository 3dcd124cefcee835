g3 1 1 0	# problem unknown
 8 4 1 1 1 	# vars, constraints, objectives, ranges, eqns
 4 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 7 8 7 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 12 8 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o54
3
o44
v0
o42
v6
o39
v1
C1
o54
3
o37
v2
o40
v3
o45
v4
C2
o0
o49
v5
o3
o47
o0
v0
n-0.2
v1
C3
o0
o2
v0
v1
o16
o5
v2
n1.5
O0 1
o54
10
o16
o5
o0
v0
n-0.3
n2
o16
o5
o0
o41
v1
n-0.5
n2
o2
n-0.1
o5
o46
v2
n2
o16
o5
o0
o38
v3
n-0.2
n2
o16
o5
o0
o51
v4
n-0.4
n2
o16
o5
o0
o53
v5
n-1.0
n2
o16
o5
o0
o52
v6
n-1.2
n2
o16
o5
o0
o50
v7
n-0.1
n2
o2
n-0.01
o15
o0
v7
n-0.2
o2
n0.1
o43
v6
x8
0 0.5
1 0.5
2 0.5
3 0.5
4 0.5
5 0.5
6 2
7 0.3
r
1 3
2 1.2
4 0.6
0 0.1 2
b
0 0.1 0.9
0 0.1 0.9
0 0.1 0.9
0 0.1 0.9
0 0.1 0.9
0 0.1 0.9
0 1.5 4
3
k7
3
6
8
9
10
11
12
J0 3
0 0
1 0
6 0
J1 3
2 0
3 0
4 0
J2 3
0 0
1 0
5 0
J3 3
0 0
1 0
2 0
G0 8
0 0
1 0
2 0
3 0
4 0
5 0
6 0
7 0
