g3 1 1 0	# problem unknown
 3 0 1 0 0 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 3 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 0 3 	# nonzeros in Jacobian, obj. gradient
 1 2	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
O0 0	#f
o54	# sumlist
12	# (n)
o5	#^
o0	#+
o2	#*
v0	#u1
o5	#^
n8.0
o0	#+
v1	#u2
o2	#*
n2.0794415416798357
v2	#u3
n-8.0
n2
o5	#^
o0	#+
o2	#*
v0	#u1
o5	#^
n9.0
o0	#+
v1	#u2
o2	#*
n2.1972245773362196
v2	#u3
n-8.4305
n2
o5	#^
o0	#+
o2	#*
v0	#u1
o5	#^
n10.0
o0	#+
v1	#u2
o2	#*
n2.302585092994046
v2	#u3
n-9.5294
n2
o5	#^
o0	#+
o2	#*
v0	#u1
o5	#^
n11.0
o0	#+
v1	#u2
o2	#*
n2.3978952727983707
v2	#u3
n-10.4627
n2
o5	#^
o0	#+
o2	#*
v0	#u1
o5	#^
n12.0
o0	#+
v1	#u2
o2	#*
n2.4849066497880004
v2	#u3
n-12.0
n2
o5	#^
o0	#+
o2	#*
v0	#u1
o5	#^
n13.0
o0	#+
v1	#u2
o2	#*
n2.5649493574615367
v2	#u3
n-13.0205
n2
o5	#^
o0	#+
o2	#*
v0	#u1
o5	#^
n14.0
o0	#+
v1	#u2
o2	#*
n2.6390573296152584
v2	#u3
n-14.5949
n2
o5	#^
o0	#+
o2	#*
v0	#u1
o5	#^
n15.0
o0	#+
v1	#u2
o2	#*
n2.70805020110221
v2	#u3
n-16.1078
n2
o5	#^
o0	#+
o2	#*
v0	#u1
o5	#^
n16.0
o0	#+
v1	#u2
o2	#*
n2.772588722239781
v2	#u3
n-18.0596
n2
o5	#^
o0	#+
o2	#*
v0	#u1
o5	#^
n18.0
o0	#+
v1	#u2
o2	#*
n2.8903717578961645
v2	#u3
n-20.4569
n2
o5	#^
o0	#+
o2	#*
v0	#u1
o5	#^
n20.0
o0	#+
v1	#u2
o2	#*
n2.995732273553991
v2	#u3
n-24.25
n2
o5	#^
o0	#+
o2	#*
v0	#u1
o5	#^
n25.0
o0	#+
v1	#u2
o2	#*
n3.2188758248682006
v2	#u3
n-32.9863
n2
x1	# initial guess
0 100.0	#u1
r	#0 ranges (rhs's)
b	#3 bounds (on variables)
3	#u1
3	#u2
3	#u3
k2	#intermediate Jacobian column lengths
0
0
G0 3	#f
0 0
1 0
2 0
