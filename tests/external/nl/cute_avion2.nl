g3 1 1 0	# problem unknown
 49 15 1 0 15 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 37 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 43 37 	# nonzeros in Jacobian, obj. gradient
 6 8	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#cons1
n0
C1	#cons2
n0
C2	#cons3
n0
C3	#cons5
n0
C4	#cons11
n0
C5	#cons12
n0
C6	#cons15
n0
C7	#cons17
n0
C8	#cons19
n0
C9	#cons20
n0
C10	#cons21
n0
C11	#cons22
n0
C12	#cons23
n0
C13	#cons24
n0
C14	#cons25
n0
O0 0	#f
o54	# sumlist
17	# (n)
o5	#^
o0	#+
v0	#SK
o16	#-
o2	#*
o2	#*
n0.01
v1	#PK
v2	#SR
n2
o5	#^
o0	#+
v3	#CA
o16	#-
o3	# /
o54	# sumlist
3	# (n)
v4	#SS
o2	#*
n-1
v5	#SO
o16	#-
o2	#*
v6	#CB
v7	#LF
o5	#^
v7	#LF
n2
n2
o5	#^
o54	# sumlist
4	# (n)
o2	#*
n-2
v8	#AM
v5	#SO
v4	#SS
o3	# /
o2	#*
n0.01
v9	#EF
v7	#LF
n2
o5	#^
o0	#+
v8	#AM
o16	#-
o3	# /
o2	#*
o2	#*
n0.025
v5	#SO
o5	#^
v6	#CB
n2
v3	#CA
n2
o5	#^
o54	# sumlist
3	# (n)
v10	#IMPDER
o2	#*
n-27.5
v11	#SD
o2	#*
n-1.3
o5	#^
v11	#SD
n2
n2
o5	#^
o54	# sumlist
3	# (n)
v12	#IMPK
o2	#*
n-70
v0	#SK
o2	#*
n8.6
o5	#^
v0	#SK
n2
n2
o5	#^
o54	# sumlist
3	# (n)
v13	#QI
o2	#*
n4.1666666666666665e-05
o5	#^
v14	#MV
n2
n-1000.0
n2
o5	#^
o0	#+
o2	#*
n1000
v15	#PT
o16	#-
o2	#*
v16	#MD
v17	#PD
n2
o5	#^
o54	# sumlist
6	# (n)
v18	#VN
v19	#VS
o2	#*
n0.0012658227848101266
v20	#QF
o16	#-
o3	# /
v21	#MZ
v22	#CR
o2	#*
v23	#DV
v15	#PT
n2
n2
o5	#^
o54	# sumlist
3	# (n)
v24	#IMPMOT
o16	#-
o3	# /
o2	#*
n1000
v15	#PT
o0	#+
v25	#PM
n20
o2	#*
n-12
o39	#sqrt
v15	#PT
n2
o5	#^
o0	#+
v26	#ST
o16	#-
o2	#*
o2	#*
n1.25
v2	#SR
v27	#NM
n2
o5	#^
o0	#+
v2	#SR
o16	#-
o3	# /
v16	#MD
v28	#MS
n2
o5	#^
o0	#+
v29	#QV
o16	#-
o3	# /
o2	#*
o2	#*
o2	#*
n2.4
v30	#SX
o39	#sqrt
v30	#SX
v31	#EL
o39	#sqrt
v32	#LX
n2
o5	#^
o0	#+
v5	#SO
o16	#-
o2	#*
o2	#*
n0.785
o5	#^
v33	#DE
n2
v15	#PT
n2
o5	#^
o0	#+
v4	#SS
o16	#-
o2	#*
o2	#*
n0.785
o5	#^
v34	#DS
n2
v15	#PT
n2
o5	#^
o0	#+
v6	#CB
o16	#-
o3	# /
o2	#*
n2
o0	#+
v18	#VN
o16	#-
o2	#*
v3	#CA
o5	#^
v7	#LF
n3
o2	#*
o5	#^
v7	#LF
n2
o0	#+
o16	#-
o2	#*
v5	#SO
v7	#LF
n3
n2
o5	#^
o0	#+
v35	#IMPVOIL
o16	#-
o2	#*
o2	#*
o2	#*
n1.15
v30	#SX
o0	#+
o2	#*
n0.15
v30	#SX
n15
o0	#+
o5	#^
o3	# /
o2	#*
v36	#MC
v32	#LX
o2	#*
o2	#*
n50
v2	#SR
v31	#EL
n1.5
n8
n2
x49	# initial guess
0 4.0696	#SK
1 10.0	#PK
2 27.452	#SR
3 -0.14809	#CA
4 0.0	#SS
5 0.0	#SO
6 0.7598	#CB
7 5.1306	#LF
8 0.0	#AM
9 0.0	#EF
10 114.7	#IMPDER
11 3.5688	#SD
12 500.0	#IMPK
13 2325.6	#QI
14 14197.0	#MV
15 5.6788	#PT
16 28394.0	#MD
17 0.2	#PD
18 10.0	#VN
19 0.0	#VS
20 3140.5	#QF
21 500.0	#MZ
22 100.0	#CR
23 0.0	#DV
24 190.85	#IMPMOT
25 15.0	#PM
26 34.315	#ST
27 1.0	#NM
28 1000.0	#MS
29 814.9	#QV
30 19.217	#SX
31 4.9367	#EL
32 1.5	#LX
33 0.0	#DE
34 0.0	#DS
35 5000.0	#IMPVOIL
36 12589.0	#MC
37 1.5	#LR
38 88.025	#SF
39 1760.5	#IMPFUS
40 1945.0	#IMPTRAIN
41 35.0	#IMPNMOT
42 100.0	#IMPPET
43 200.0	#IMPPIL
44 1.0	#NP
45 120.0	#IMPCAN
46 1.0	#NG
47 700.0	#IMPSNA
48 1.0	#NS
r	#15 ranges (rhs's)
4 0	#cons1
4 0	#cons2
4 0	#cons3
4 0	#cons5
4 0	#cons11
4 0	#cons12
4 0	#cons15
4 0	#cons17
4 0	#cons19
4 0	#cons20
4 0	#cons21
4 0	#cons22
4 400	#cons23
4 380	#cons24
4 -290	#cons25
b	#49 bounds (on variables)
0 2 30	#SK
0 0 10	#PK
0 10 150	#SR
0 -0.2 -0.001	#CA
0 0 2	#SS
0 0 1	#SO
0 0.1 2	#CB
0 0.01 20	#LF
0 0 10	#AM
0 0 5	#EF
0 100 1000	#IMPDER
0 2 20	#SD
0 500 5000	#IMPK
0 1000 20000	#QI
0 2000 20000	#MV
0 2 30	#PT
0 5000 50000	#MD
0 0.2 0.8	#PD
0 10 50	#VN
0 0 20	#VS
0 750 15000	#QF
0 500 10000	#MZ
0 100 400	#CR
0 0 10	#DV
0 10 5000	#IMPMOT
0 4 15	#PM
0 30 500	#ST
0 1 2	#NM
0 100 1000	#MS
0 250 5000	#QV
0 7 120	#SX
0 2 20	#EL
0 1.5 8	#LX
0 0 1	#DE
0 0 2	#DS
0 500 5000	#IMPVOIL
0 3000 30000	#MC
0 0 10	#LR
0 20 200	#SF
0 500 5000	#IMPFUS
0 250 3000	#IMPTRAIN
0 35 70	#IMPNMOT
0 100 3000	#IMPPET
0 200 400	#IMPPIL
0 1 2	#NP
0 120 240	#IMPCAN
0 1 2	#NG
0 700 1900	#IMPSNA
0 1 5	#NS
k48	#intermediate Jacobian column lengths
1
1
3
3
3
3
3
3
3
3
3
5
5
8
11
11
12
12
12
12
13
14
14
14
14
14
15
17
17
18
20
20
21
21
21
21
22
23
25
26
28
30
32
34
36
38
40
42
J0 2	#cons1
2 -0.13
11 1
J1 2	#cons2
2 -0.7
30 1
J2 2	#cons3
32 1
37 -1
J3 5	#cons5
0 -2
11 -2
26 -1
30 -2
38 1
J4 2	#cons11
38 -20
39 1
J5 2	#cons12
14 -2
16 1
J6 3	#cons15
13 -1
20 1
29 -1
J7 2	#cons17
14 -0.137
40 1
J8 2	#cons19
27 -35
41 1
J9 2	#cons20
13 -0.043
42 1
J10 2	#cons21
43 1
44 -200
J11 2	#cons22
45 1
46 -120
J12 2	#cons23
47 1
48 -300
J13 6	#cons24
13 0.5
14 -1
27 660
36 1
44 95
46 70
J14 7	#cons25
21 1
40 -1
41 1
42 1
43 1
45 1
47 1
G0 37	#f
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
19 0
20 0
21 0
22 0
23 0
24 0
25 0
26 0
27 0
28 0
29 0
30 0
31 0
32 0
33 0
34 0
35 0
36 0
