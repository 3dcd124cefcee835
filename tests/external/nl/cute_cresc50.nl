g3 1 1 0	# problem unknown
 6 100 1 0 0 	# vars, constraints, objectives, ranges, eqns
 100 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 6 3 3 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 550 3 	# nonzeros in Jacobian, obj. gradient
 9 2	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#cons1[1]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.514
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.176
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C1	#cons1[2]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.948
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.172
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C2	#cons1[3]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.702
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.226
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C3	#cons1[4]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.495
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.125
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C4	#cons1[5]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.823
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.152
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C5	#cons1[6]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.625
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.315
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C6	#cons1[7]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.347
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.917
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C7	#cons1[8]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.52
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.401
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C8	#cons1[9]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.607
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.785
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C9	#cons1[10]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.758
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.582
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C10	#cons1[11]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.2
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.827
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C11	#cons1[12]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.416
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.464
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C12	#cons1[13]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.979
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.126
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C13	#cons1[14]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.213
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.958
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C14	#cons1[15]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.737
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.409
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C15	#cons1[16]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.957
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.028
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C16	#cons1[17]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.319
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.757
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C17	#cons1[18]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.572
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.119
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C18	#cons1[19]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.57
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.252
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C19	#cons1[20]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.496
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.237
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C20	#cons1[21]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.477
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.406
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C21	#cons1[22]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.873
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.427
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C22	#cons1[23]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.522
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.697
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C23	#cons1[24]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.773
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.245
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C24	#cons1[25]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.887
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.037
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C25	#cons1[26]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.651
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.399
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C26	#cons1[27]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.676
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.733
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C27	#cons1[28]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.938
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.233
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C28	#cons1[29]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.779
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.431
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C29	#cons1[30]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.75
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.208
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C30	#cons1[31]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.803
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.219
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C31	#cons1[32]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.563
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.716
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C32	#cons1[33]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.653
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.604
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C33	#cons1[34]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.79
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.079
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C34	#cons1[35]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.246
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.945
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C35	#cons1[36]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.477
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.8
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C36	#cons1[37]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.744
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.381
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C37	#cons1[38]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.48
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.527
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C38	#cons1[39]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.446
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.705
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C39	#cons1[40]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.095
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.963
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C40	#cons1[41]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.551
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.74
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C41	#cons1[42]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.579
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.638
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C42	#cons1[43]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.782
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.188
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C43	#cons1[44]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.684
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.293
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C44	#cons1[45]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.565
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.418
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C45	#cons1[46]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.566
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.488
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C46	#cons1[47]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.607
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.416
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C47	#cons1[48]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.036
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.977
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C48	#cons1[49]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.647
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.35
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C49	#cons1[50]
o54	# sumlist
3	# (n)
o5	#^
o54	# sumlist
3	# (n)
v3	#v1
o2	#*
o2	#*
v2	#a
v0	#d
o46	#cos
v4	#t
n-0.553
n2
o5	#^
o54	# sumlist
3	# (n)
v5	#w1
o2	#*
o2	#*
v2	#a
v0	#d
o41	#sin
v4	#t
n-0.358
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
C50	#cons2[1]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.514
n2
o5	#^
o0	#+
v5	#w1
n-0.176
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C51	#cons2[2]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.948
n2
o5	#^
o0	#+
v5	#w1
n-0.172
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C52	#cons2[3]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.702
n2
o5	#^
o0	#+
v5	#w1
n-0.226
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C53	#cons2[4]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.495
n2
o5	#^
o0	#+
v5	#w1
n-0.125
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C54	#cons2[5]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.823
n2
o5	#^
o0	#+
v5	#w1
n-0.152
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C55	#cons2[6]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.625
n2
o5	#^
o0	#+
v5	#w1
n-0.315
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C56	#cons2[7]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.347
n2
o5	#^
o0	#+
v5	#w1
n-0.917
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C57	#cons2[8]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.52
n2
o5	#^
o0	#+
v5	#w1
n-0.401
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C58	#cons2[9]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.607
n2
o5	#^
o0	#+
v5	#w1
n-0.785
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C59	#cons2[10]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.758
n2
o5	#^
o0	#+
v5	#w1
n-0.582
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C60	#cons2[11]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.2
n2
o5	#^
o0	#+
v5	#w1
n-0.827
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C61	#cons2[12]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.416
n2
o5	#^
o0	#+
v5	#w1
n-0.464
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C62	#cons2[13]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.979
n2
o5	#^
o0	#+
v5	#w1
n-0.126
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C63	#cons2[14]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.213
n2
o5	#^
o0	#+
v5	#w1
n-0.958
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C64	#cons2[15]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.737
n2
o5	#^
o0	#+
v5	#w1
n-0.409
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C65	#cons2[16]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.957
n2
o5	#^
o0	#+
v5	#w1
n-0.028
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C66	#cons2[17]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.319
n2
o5	#^
o0	#+
v5	#w1
n-0.757
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C67	#cons2[18]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.572
n2
o5	#^
o0	#+
v5	#w1
n-0.119
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C68	#cons2[19]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.57
n2
o5	#^
o0	#+
v5	#w1
n-0.252
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C69	#cons2[20]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.496
n2
o5	#^
o0	#+
v5	#w1
n-0.237
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C70	#cons2[21]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.477
n2
o5	#^
o0	#+
v5	#w1
n-0.406
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C71	#cons2[22]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.873
n2
o5	#^
o0	#+
v5	#w1
n-0.427
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C72	#cons2[23]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.522
n2
o5	#^
o0	#+
v5	#w1
n-0.697
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C73	#cons2[24]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.773
n2
o5	#^
o0	#+
v5	#w1
n-0.245
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C74	#cons2[25]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.887
n2
o5	#^
o0	#+
v5	#w1
n-0.037
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C75	#cons2[26]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.651
n2
o5	#^
o0	#+
v5	#w1
n-0.399
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C76	#cons2[27]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.676
n2
o5	#^
o0	#+
v5	#w1
n-0.733
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C77	#cons2[28]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.938
n2
o5	#^
o0	#+
v5	#w1
n-0.233
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C78	#cons2[29]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.779
n2
o5	#^
o0	#+
v5	#w1
n-0.431
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C79	#cons2[30]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.75
n2
o5	#^
o0	#+
v5	#w1
n-0.208
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C80	#cons2[31]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.803
n2
o5	#^
o0	#+
v5	#w1
n-0.219
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C81	#cons2[32]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.563
n2
o5	#^
o0	#+
v5	#w1
n-0.716
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C82	#cons2[33]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.653
n2
o5	#^
o0	#+
v5	#w1
n-0.604
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C83	#cons2[34]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.79
n2
o5	#^
o0	#+
v5	#w1
n-0.079
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C84	#cons2[35]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.246
n2
o5	#^
o0	#+
v5	#w1
n-0.945
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C85	#cons2[36]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.477
n2
o5	#^
o0	#+
v5	#w1
n-0.8
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C86	#cons2[37]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.744
n2
o5	#^
o0	#+
v5	#w1
n-0.381
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C87	#cons2[38]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.48
n2
o5	#^
o0	#+
v5	#w1
n-0.527
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C88	#cons2[39]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.446
n2
o5	#^
o0	#+
v5	#w1
n-0.705
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C89	#cons2[40]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.095
n2
o5	#^
o0	#+
v5	#w1
n-0.963
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C90	#cons2[41]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.551
n2
o5	#^
o0	#+
v5	#w1
n-0.74
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C91	#cons2[42]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.579
n2
o5	#^
o0	#+
v5	#w1
n-0.638
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C92	#cons2[43]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.782
n2
o5	#^
o0	#+
v5	#w1
n-0.188
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C93	#cons2[44]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.684
n2
o5	#^
o0	#+
v5	#w1
n-0.293
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C94	#cons2[45]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.565
n2
o5	#^
o0	#+
v5	#w1
n-0.418
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C95	#cons2[46]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.566
n2
o5	#^
o0	#+
v5	#w1
n-0.488
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C96	#cons2[47]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.607
n2
o5	#^
o0	#+
v5	#w1
n-0.416
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C97	#cons2[48]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.036
n2
o5	#^
o0	#+
v5	#w1
n-0.977
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C98	#cons2[49]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.647
n2
o5	#^
o0	#+
v5	#w1
n-0.35
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
C99	#cons2[50]
o54	# sumlist
3	# (n)
o5	#^
o0	#+
v3	#v1
n-0.553
n2
o5	#^
o0	#+
v5	#w1
n-0.358
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
O0 0	#f
o54	# sumlist
3	# (n)
o2	#*
o5	#^
o0	#+
v0	#d
v1	#r
n2
o53	#acos
o3	# /
o16	#-
o54	# sumlist
3	# (n)
o5	#^
o2	#*
v2	#a
v0	#d
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
o5	#^
o0	#+
v0	#d
v1	#r
n2
o2	#*
o2	#*
o2	#*
n2
o0	#+
v0	#d
v1	#r
v2	#a
v0	#d
o16	#-
o2	#*
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
o53	#acos
o3	# /
o54	# sumlist
3	# (n)
o5	#^
o2	#*
v2	#a
v0	#d
n2
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
o16	#-
o5	#^
o0	#+
v0	#d
v1	#r
n2
o2	#*
o2	#*
o2	#*
n2
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
v2	#a
v0	#d
o2	#*
o2	#*
o2	#*
o0	#+
v0	#d
v1	#r
v2	#a
v0	#d
o41	#sin
o53	#acos
o3	# /
o16	#-
o54	# sumlist
3	# (n)
o5	#^
o2	#*
v2	#a
v0	#d
n2
o16	#-
o5	#^
o0	#+
v1	#r
o2	#*
v2	#a
v0	#d
n2
o5	#^
o0	#+
v0	#d
v1	#r
n2
o2	#*
o2	#*
o2	#*
n2
o0	#+
v0	#d
v1	#r
v2	#a
v0	#d
x6	# initial guess
0 1.0	#d
1 0.75	#r
2 2.0	#a
3 -40.0	#v1
4 1.5	#t
5 5.0	#w1
r	#100 ranges (rhs's)
1 0.0	#cons1[1]
1 0.0	#cons1[2]
1 0.0	#cons1[3]
1 0.0	#cons1[4]
1 0.0	#cons1[5]
1 0.0	#cons1[6]
1 0.0	#cons1[7]
1 0.0	#cons1[8]
1 0.0	#cons1[9]
1 0.0	#cons1[10]
1 0.0	#cons1[11]
1 0.0	#cons1[12]
1 0.0	#cons1[13]
1 0.0	#cons1[14]
1 0.0	#cons1[15]
1 0.0	#cons1[16]
1 0.0	#cons1[17]
1 0.0	#cons1[18]
1 0.0	#cons1[19]
1 0.0	#cons1[20]
1 0.0	#cons1[21]
1 0.0	#cons1[22]
1 0.0	#cons1[23]
1 0.0	#cons1[24]
1 0.0	#cons1[25]
1 0.0	#cons1[26]
1 0.0	#cons1[27]
1 0.0	#cons1[28]
1 0.0	#cons1[29]
1 0.0	#cons1[30]
1 0.0	#cons1[31]
1 0.0	#cons1[32]
1 0.0	#cons1[33]
1 0.0	#cons1[34]
1 0.0	#cons1[35]
1 0.0	#cons1[36]
1 0.0	#cons1[37]
1 0.0	#cons1[38]
1 0.0	#cons1[39]
1 0.0	#cons1[40]
1 0.0	#cons1[41]
1 0.0	#cons1[42]
1 0.0	#cons1[43]
1 0.0	#cons1[44]
1 0.0	#cons1[45]
1 0.0	#cons1[46]
1 0.0	#cons1[47]
1 0.0	#cons1[48]
1 0.0	#cons1[49]
1 0.0	#cons1[50]
2 0.0	#cons2[1]
2 0.0	#cons2[2]
2 0.0	#cons2[3]
2 0.0	#cons2[4]
2 0.0	#cons2[5]
2 0.0	#cons2[6]
2 0.0	#cons2[7]
2 0.0	#cons2[8]
2 0.0	#cons2[9]
2 0.0	#cons2[10]
2 0.0	#cons2[11]
2 0.0	#cons2[12]
2 0.0	#cons2[13]
2 0.0	#cons2[14]
2 0.0	#cons2[15]
2 0.0	#cons2[16]
2 0.0	#cons2[17]
2 0.0	#cons2[18]
2 0.0	#cons2[19]
2 0.0	#cons2[20]
2 0.0	#cons2[21]
2 0.0	#cons2[22]
2 0.0	#cons2[23]
2 0.0	#cons2[24]
2 0.0	#cons2[25]
2 0.0	#cons2[26]
2 0.0	#cons2[27]
2 0.0	#cons2[28]
2 0.0	#cons2[29]
2 0.0	#cons2[30]
2 0.0	#cons2[31]
2 0.0	#cons2[32]
2 0.0	#cons2[33]
2 0.0	#cons2[34]
2 0.0	#cons2[35]
2 0.0	#cons2[36]
2 0.0	#cons2[37]
2 0.0	#cons2[38]
2 0.0	#cons2[39]
2 0.0	#cons2[40]
2 0.0	#cons2[41]
2 0.0	#cons2[42]
2 0.0	#cons2[43]
2 0.0	#cons2[44]
2 0.0	#cons2[45]
2 0.0	#cons2[46]
2 0.0	#cons2[47]
2 0.0	#cons2[48]
2 0.0	#cons2[49]
2 0.0	#cons2[50]
b	#6 bounds (on variables)
2 1e-08	#d
2 0.39	#r
2 1.0	#a
3	#v1
0 0.0 6.2831852	#t
3	#w1
k5	#intermediate Jacobian column lengths
100
200
300
400
450
J0 6	#cons1[1]
0 0
1 0
2 0
3 0
4 0
5 0
J1 6	#cons1[2]
0 0
1 0
2 0
3 0
4 0
5 0
J2 6	#cons1[3]
0 0
1 0
2 0
3 0
4 0
5 0
J3 6	#cons1[4]
0 0
1 0
2 0
3 0
4 0
5 0
J4 6	#cons1[5]
0 0
1 0
2 0
3 0
4 0
5 0
J5 6	#cons1[6]
0 0
1 0
2 0
3 0
4 0
5 0
J6 6	#cons1[7]
0 0
1 0
2 0
3 0
4 0
5 0
J7 6	#cons1[8]
0 0
1 0
2 0
3 0
4 0
5 0
J8 6	#cons1[9]
0 0
1 0
2 0
3 0
4 0
5 0
J9 6	#cons1[10]
0 0
1 0
2 0
3 0
4 0
5 0
J10 6	#cons1[11]
0 0
1 0
2 0
3 0
4 0
5 0
J11 6	#cons1[12]
0 0
1 0
2 0
3 0
4 0
5 0
J12 6	#cons1[13]
0 0
1 0
2 0
3 0
4 0
5 0
J13 6	#cons1[14]
0 0
1 0
2 0
3 0
4 0
5 0
J14 6	#cons1[15]
0 0
1 0
2 0
3 0
4 0
5 0
J15 6	#cons1[16]
0 0
1 0
2 0
3 0
4 0
5 0
J16 6	#cons1[17]
0 0
1 0
2 0
3 0
4 0
5 0
J17 6	#cons1[18]
0 0
1 0
2 0
3 0
4 0
5 0
J18 6	#cons1[19]
0 0
1 0
2 0
3 0
4 0
5 0
J19 6	#cons1[20]
0 0
1 0
2 0
3 0
4 0
5 0
J20 6	#cons1[21]
0 0
1 0
2 0
3 0
4 0
5 0
J21 6	#cons1[22]
0 0
1 0
2 0
3 0
4 0
5 0
J22 6	#cons1[23]
0 0
1 0
2 0
3 0
4 0
5 0
J23 6	#cons1[24]
0 0
1 0
2 0
3 0
4 0
5 0
J24 6	#cons1[25]
0 0
1 0
2 0
3 0
4 0
5 0
J25 6	#cons1[26]
0 0
1 0
2 0
3 0
4 0
5 0
J26 6	#cons1[27]
0 0
1 0
2 0
3 0
4 0
5 0
J27 6	#cons1[28]
0 0
1 0
2 0
3 0
4 0
5 0
J28 6	#cons1[29]
0 0
1 0
2 0
3 0
4 0
5 0
J29 6	#cons1[30]
0 0
1 0
2 0
3 0
4 0
5 0
J30 6	#cons1[31]
0 0
1 0
2 0
3 0
4 0
5 0
J31 6	#cons1[32]
0 0
1 0
2 0
3 0
4 0
5 0
J32 6	#cons1[33]
0 0
1 0
2 0
3 0
4 0
5 0
J33 6	#cons1[34]
0 0
1 0
2 0
3 0
4 0
5 0
J34 6	#cons1[35]
0 0
1 0
2 0
3 0
4 0
5 0
J35 6	#cons1[36]
0 0
1 0
2 0
3 0
4 0
5 0
J36 6	#cons1[37]
0 0
1 0
2 0
3 0
4 0
5 0
J37 6	#cons1[38]
0 0
1 0
2 0
3 0
4 0
5 0
J38 6	#cons1[39]
0 0
1 0
2 0
3 0
4 0
5 0
J39 6	#cons1[40]
0 0
1 0
2 0
3 0
4 0
5 0
J40 6	#cons1[41]
0 0
1 0
2 0
3 0
4 0
5 0
J41 6	#cons1[42]
0 0
1 0
2 0
3 0
4 0
5 0
J42 6	#cons1[43]
0 0
1 0
2 0
3 0
4 0
5 0
J43 6	#cons1[44]
0 0
1 0
2 0
3 0
4 0
5 0
J44 6	#cons1[45]
0 0
1 0
2 0
3 0
4 0
5 0
J45 6	#cons1[46]
0 0
1 0
2 0
3 0
4 0
5 0
J46 6	#cons1[47]
0 0
1 0
2 0
3 0
4 0
5 0
J47 6	#cons1[48]
0 0
1 0
2 0
3 0
4 0
5 0
J48 6	#cons1[49]
0 0
1 0
2 0
3 0
4 0
5 0
J49 6	#cons1[50]
0 0
1 0
2 0
3 0
4 0
5 0
J50 5	#cons2[1]
0 0
1 0
2 0
3 0
5 0
J51 5	#cons2[2]
0 0
1 0
2 0
3 0
5 0
J52 5	#cons2[3]
0 0
1 0
2 0
3 0
5 0
J53 5	#cons2[4]
0 0
1 0
2 0
3 0
5 0
J54 5	#cons2[5]
0 0
1 0
2 0
3 0
5 0
J55 5	#cons2[6]
0 0
1 0
2 0
3 0
5 0
J56 5	#cons2[7]
0 0
1 0
2 0
3 0
5 0
J57 5	#cons2[8]
0 0
1 0
2 0
3 0
5 0
J58 5	#cons2[9]
0 0
1 0
2 0
3 0
5 0
J59 5	#cons2[10]
0 0
1 0
2 0
3 0
5 0
J60 5	#cons2[11]
0 0
1 0
2 0
3 0
5 0
J61 5	#cons2[12]
0 0
1 0
2 0
3 0
5 0
J62 5	#cons2[13]
0 0
1 0
2 0
3 0
5 0
J63 5	#cons2[14]
0 0
1 0
2 0
3 0
5 0
J64 5	#cons2[15]
0 0
1 0
2 0
3 0
5 0
J65 5	#cons2[16]
0 0
1 0
2 0
3 0
5 0
J66 5	#cons2[17]
0 0
1 0
2 0
3 0
5 0
J67 5	#cons2[18]
0 0
1 0
2 0
3 0
5 0
J68 5	#cons2[19]
0 0
1 0
2 0
3 0
5 0
J69 5	#cons2[20]
0 0
1 0
2 0
3 0
5 0
J70 5	#cons2[21]
0 0
1 0
2 0
3 0
5 0
J71 5	#cons2[22]
0 0
1 0
2 0
3 0
5 0
J72 5	#cons2[23]
0 0
1 0
2 0
3 0
5 0
J73 5	#cons2[24]
0 0
1 0
2 0
3 0
5 0
J74 5	#cons2[25]
0 0
1 0
2 0
3 0
5 0
J75 5	#cons2[26]
0 0
1 0
2 0
3 0
5 0
J76 5	#cons2[27]
0 0
1 0
2 0
3 0
5 0
J77 5	#cons2[28]
0 0
1 0
2 0
3 0
5 0
J78 5	#cons2[29]
0 0
1 0
2 0
3 0
5 0
J79 5	#cons2[30]
0 0
1 0
2 0
3 0
5 0
J80 5	#cons2[31]
0 0
1 0
2 0
3 0
5 0
J81 5	#cons2[32]
0 0
1 0
2 0
3 0
5 0
J82 5	#cons2[33]
0 0
1 0
2 0
3 0
5 0
J83 5	#cons2[34]
0 0
1 0
2 0
3 0
5 0
J84 5	#cons2[35]
0 0
1 0
2 0
3 0
5 0
J85 5	#cons2[36]
0 0
1 0
2 0
3 0
5 0
J86 5	#cons2[37]
0 0
1 0
2 0
3 0
5 0
J87 5	#cons2[38]
0 0
1 0
2 0
3 0
5 0
J88 5	#cons2[39]
0 0
1 0
2 0
3 0
5 0
J89 5	#cons2[40]
0 0
1 0
2 0
3 0
5 0
J90 5	#cons2[41]
0 0
1 0
2 0
3 0
5 0
J91 5	#cons2[42]
0 0
1 0
2 0
3 0
5 0
J92 5	#cons2[43]
0 0
1 0
2 0
3 0
5 0
J93 5	#cons2[44]
0 0
1 0
2 0
3 0
5 0
J94 5	#cons2[45]
0 0
1 0
2 0
3 0
5 0
J95 5	#cons2[46]
0 0
1 0
2 0
3 0
5 0
J96 5	#cons2[47]
0 0
1 0
2 0
3 0
5 0
J97 5	#cons2[48]
0 0
1 0
2 0
3 0
5 0
J98 5	#cons2[49]
0 0
1 0
2 0
3 0
5 0
J99 5	#cons2[50]
0 0
1 0
2 0
3 0
5 0
G0 3	#f
0 0
1 0
2 0
