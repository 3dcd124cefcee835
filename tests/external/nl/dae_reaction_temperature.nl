g3 1 1 0	# problem unknown
 1208 1207 1 0 1207 	# vars, constraints, objectives, ranges, eqns
 302 0 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 303 0 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 4205 1 	# nonzeros in Jacobian, obj. gradient
 31 22	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#reaction_rate[11.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v0	#c[11.163674,A]
n2.0
C1	#reaction_rate[11.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v1	#c[11.163674,B]
C2	#reaction_rate[46.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v2	#c[46.436326,A]
n2.0
C3	#reaction_rate[46.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v3	#c[46.436326,B]
C4	#reaction_rate[72.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v4	#c[72.0,A]
n2.0
C5	#reaction_rate[72.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v5	#c[72.0,B]
C6	#reaction_rate[83.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v6	#c[83.163674,A]
n2.0
C7	#reaction_rate[83.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v7	#c[83.163674,B]
C8	#reaction_rate[118.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v8	#c[118.436326,A]
n2.0
C9	#reaction_rate[118.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v9	#c[118.436326,B]
C10	#reaction_rate[144.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v10	#c[144.0,A]
n2.0
C11	#reaction_rate[144.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v11	#c[144.0,B]
C12	#reaction_rate[155.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v12	#c[155.163674,A]
n2.0
C13	#reaction_rate[155.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v13	#c[155.163674,B]
C14	#reaction_rate[190.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v14	#c[190.436326,A]
n2.0
C15	#reaction_rate[190.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v15	#c[190.436326,B]
C16	#reaction_rate[216.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v16	#c[216.0,A]
n2.0
C17	#reaction_rate[216.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v17	#c[216.0,B]
C18	#reaction_rate[227.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v18	#c[227.163674,A]
n2.0
C19	#reaction_rate[227.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v19	#c[227.163674,B]
C20	#reaction_rate[262.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v20	#c[262.436326,A]
n2.0
C21	#reaction_rate[262.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v21	#c[262.436326,B]
C22	#reaction_rate[288.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v22	#c[288.0,A]
n2.0
C23	#reaction_rate[288.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v23	#c[288.0,B]
C24	#reaction_rate[299.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v24	#c[299.163674,A]
n2.0
C25	#reaction_rate[299.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v25	#c[299.163674,B]
C26	#reaction_rate[334.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v26	#c[334.436326,A]
n2.0
C27	#reaction_rate[334.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v27	#c[334.436326,B]
C28	#reaction_rate[360.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v28	#c[360.0,A]
n2.0
C29	#reaction_rate[360.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v29	#c[360.0,B]
C30	#reaction_rate[371.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v30	#c[371.163674,A]
n2.0
C31	#reaction_rate[371.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v31	#c[371.163674,B]
C32	#reaction_rate[406.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v32	#c[406.436326,A]
n2.0
C33	#reaction_rate[406.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v33	#c[406.436326,B]
C34	#reaction_rate[432.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v34	#c[432.0,A]
n2.0
C35	#reaction_rate[432.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v35	#c[432.0,B]
C36	#reaction_rate[443.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v36	#c[443.163674,A]
n2.0
C37	#reaction_rate[443.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v37	#c[443.163674,B]
C38	#reaction_rate[478.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v38	#c[478.436326,A]
n2.0
C39	#reaction_rate[478.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v39	#c[478.436326,B]
C40	#reaction_rate[504.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v40	#c[504.0,A]
n2.0
C41	#reaction_rate[504.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v41	#c[504.0,B]
C42	#reaction_rate[515.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v42	#c[515.163674,A]
n2.0
C43	#reaction_rate[515.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v43	#c[515.163674,B]
C44	#reaction_rate[550.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v44	#c[550.436326,A]
n2.0
C45	#reaction_rate[550.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v45	#c[550.436326,B]
C46	#reaction_rate[576.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v46	#c[576.0,A]
n2.0
C47	#reaction_rate[576.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v47	#c[576.0,B]
C48	#reaction_rate[587.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v48	#c[587.163674,A]
n2.0
C49	#reaction_rate[587.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v49	#c[587.163674,B]
C50	#reaction_rate[622.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v50	#c[622.436326,A]
n2.0
C51	#reaction_rate[622.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v51	#c[622.436326,B]
C52	#reaction_rate[648.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v52	#c[648.0,A]
n2.0
C53	#reaction_rate[648.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v53	#c[648.0,B]
C54	#reaction_rate[659.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v54	#c[659.163674,A]
n2.0
C55	#reaction_rate[659.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v55	#c[659.163674,B]
C56	#reaction_rate[694.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v56	#c[694.436326,A]
n2.0
C57	#reaction_rate[694.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v57	#c[694.436326,B]
C58	#reaction_rate[720.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v58	#c[720.0,A]
n2.0
C59	#reaction_rate[720.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v59	#c[720.0,B]
C60	#reaction_rate[731.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v60	#c[731.163674,A]
n2.0
C61	#reaction_rate[731.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v61	#c[731.163674,B]
C62	#reaction_rate[766.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v62	#c[766.436326,A]
n2.0
C63	#reaction_rate[766.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v63	#c[766.436326,B]
C64	#reaction_rate[792.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v64	#c[792.0,A]
n2.0
C65	#reaction_rate[792.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v65	#c[792.0,B]
C66	#reaction_rate[803.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v66	#c[803.163674,A]
n2.0
C67	#reaction_rate[803.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v67	#c[803.163674,B]
C68	#reaction_rate[838.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v68	#c[838.436326,A]
n2.0
C69	#reaction_rate[838.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v69	#c[838.436326,B]
C70	#reaction_rate[864.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v70	#c[864.0,A]
n2.0
C71	#reaction_rate[864.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v71	#c[864.0,B]
C72	#reaction_rate[875.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v72	#c[875.163674,A]
n2.0
C73	#reaction_rate[875.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v73	#c[875.163674,B]
C74	#reaction_rate[910.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v74	#c[910.436326,A]
n2.0
C75	#reaction_rate[910.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v75	#c[910.436326,B]
C76	#reaction_rate[936.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v76	#c[936.0,A]
n2.0
C77	#reaction_rate[936.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v77	#c[936.0,B]
C78	#reaction_rate[947.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v78	#c[947.163674,A]
n2.0
C79	#reaction_rate[947.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v79	#c[947.163674,B]
C80	#reaction_rate[982.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v80	#c[982.436326,A]
n2.0
C81	#reaction_rate[982.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v81	#c[982.436326,B]
C82	#reaction_rate[1008.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v82	#c[1008.0,A]
n2.0
C83	#reaction_rate[1008.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v83	#c[1008.0,B]
C84	#reaction_rate[1019.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v84	#c[1019.163674,A]
n2.0
C85	#reaction_rate[1019.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v85	#c[1019.163674,B]
C86	#reaction_rate[1054.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v86	#c[1054.436326,A]
n2.0
C87	#reaction_rate[1054.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v87	#c[1054.436326,B]
C88	#reaction_rate[1080.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v88	#c[1080.0,A]
n2.0
C89	#reaction_rate[1080.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v89	#c[1080.0,B]
C90	#reaction_rate[1091.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v90	#c[1091.163674,A]
n2.0
C91	#reaction_rate[1091.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v91	#c[1091.163674,B]
C92	#reaction_rate[1126.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v92	#c[1126.436326,A]
n2.0
C93	#reaction_rate[1126.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v93	#c[1126.436326,B]
C94	#reaction_rate[1152.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v94	#c[1152.0,A]
n2.0
C95	#reaction_rate[1152.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v95	#c[1152.0,B]
C96	#reaction_rate[1163.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v96	#c[1163.163674,A]
n2.0
C97	#reaction_rate[1163.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v97	#c[1163.163674,B]
C98	#reaction_rate[1198.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v98	#c[1198.436326,A]
n2.0
C99	#reaction_rate[1198.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v99	#c[1198.436326,B]
C100	#reaction_rate[1224.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v100	#c[1224.0,A]
n2.0
C101	#reaction_rate[1224.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v101	#c[1224.0,B]
C102	#reaction_rate[1235.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v102	#c[1235.163674,A]
n2.0
C103	#reaction_rate[1235.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v103	#c[1235.163674,B]
C104	#reaction_rate[1270.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v104	#c[1270.436326,A]
n2.0
C105	#reaction_rate[1270.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v105	#c[1270.436326,B]
C106	#reaction_rate[1296.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v106	#c[1296.0,A]
n2.0
C107	#reaction_rate[1296.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v107	#c[1296.0,B]
C108	#reaction_rate[1307.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v108	#c[1307.163674,A]
n2.0
C109	#reaction_rate[1307.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v109	#c[1307.163674,B]
C110	#reaction_rate[1342.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v110	#c[1342.436326,A]
n2.0
C111	#reaction_rate[1342.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v111	#c[1342.436326,B]
C112	#reaction_rate[1368.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v112	#c[1368.0,A]
n2.0
C113	#reaction_rate[1368.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v113	#c[1368.0,B]
C114	#reaction_rate[1379.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v114	#c[1379.163674,A]
n2.0
C115	#reaction_rate[1379.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v115	#c[1379.163674,B]
C116	#reaction_rate[1414.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v116	#c[1414.436326,A]
n2.0
C117	#reaction_rate[1414.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v117	#c[1414.436326,B]
C118	#reaction_rate[1440.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v118	#c[1440.0,A]
n2.0
C119	#reaction_rate[1440.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v119	#c[1440.0,B]
C120	#reaction_rate[1451.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v120	#c[1451.163674,A]
n2.0
C121	#reaction_rate[1451.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v121	#c[1451.163674,B]
C122	#reaction_rate[1486.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v122	#c[1486.436326,A]
n2.0
C123	#reaction_rate[1486.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v123	#c[1486.436326,B]
C124	#reaction_rate[1512.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v124	#c[1512.0,A]
n2.0
C125	#reaction_rate[1512.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v125	#c[1512.0,B]
C126	#reaction_rate[1523.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v126	#c[1523.163674,A]
n2.0
C127	#reaction_rate[1523.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v127	#c[1523.163674,B]
C128	#reaction_rate[1558.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v128	#c[1558.436326,A]
n2.0
C129	#reaction_rate[1558.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v129	#c[1558.436326,B]
C130	#reaction_rate[1584.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v130	#c[1584.0,A]
n2.0
C131	#reaction_rate[1584.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v131	#c[1584.0,B]
C132	#reaction_rate[1595.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v132	#c[1595.163674,A]
n2.0
C133	#reaction_rate[1595.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v133	#c[1595.163674,B]
C134	#reaction_rate[1630.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v134	#c[1630.436326,A]
n2.0
C135	#reaction_rate[1630.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v135	#c[1630.436326,B]
C136	#reaction_rate[1656.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v136	#c[1656.0,A]
n2.0
C137	#reaction_rate[1656.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v137	#c[1656.0,B]
C138	#reaction_rate[1667.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v138	#c[1667.163674,A]
n2.0
C139	#reaction_rate[1667.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v139	#c[1667.163674,B]
C140	#reaction_rate[1702.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v140	#c[1702.436326,A]
n2.0
C141	#reaction_rate[1702.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v141	#c[1702.436326,B]
C142	#reaction_rate[1728.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v142	#c[1728.0,A]
n2.0
C143	#reaction_rate[1728.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v143	#c[1728.0,B]
C144	#reaction_rate[1739.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v144	#c[1739.163674,A]
n2.0
C145	#reaction_rate[1739.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v145	#c[1739.163674,B]
C146	#reaction_rate[1774.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v146	#c[1774.436326,A]
n2.0
C147	#reaction_rate[1774.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v147	#c[1774.436326,B]
C148	#reaction_rate[1800.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v148	#c[1800.0,A]
n2.0
C149	#reaction_rate[1800.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v149	#c[1800.0,B]
C150	#reaction_rate[1811.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v150	#c[1811.163674,A]
n2.0
C151	#reaction_rate[1811.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v151	#c[1811.163674,B]
C152	#reaction_rate[1846.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v152	#c[1846.436326,A]
n2.0
C153	#reaction_rate[1846.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v153	#c[1846.436326,B]
C154	#reaction_rate[1872.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v154	#c[1872.0,A]
n2.0
C155	#reaction_rate[1872.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v155	#c[1872.0,B]
C156	#reaction_rate[1883.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v156	#c[1883.163674,A]
n2.0
C157	#reaction_rate[1883.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v157	#c[1883.163674,B]
C158	#reaction_rate[1918.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v158	#c[1918.436326,A]
n2.0
C159	#reaction_rate[1918.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v159	#c[1918.436326,B]
C160	#reaction_rate[1944.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v160	#c[1944.0,A]
n2.0
C161	#reaction_rate[1944.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v161	#c[1944.0,B]
C162	#reaction_rate[1955.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v162	#c[1955.163674,A]
n2.0
C163	#reaction_rate[1955.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v163	#c[1955.163674,B]
C164	#reaction_rate[1990.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v164	#c[1990.436326,A]
n2.0
C165	#reaction_rate[1990.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v165	#c[1990.436326,B]
C166	#reaction_rate[2016.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v166	#c[2016.0,A]
n2.0
C167	#reaction_rate[2016.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v167	#c[2016.0,B]
C168	#reaction_rate[2027.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v168	#c[2027.163674,A]
n2.0
C169	#reaction_rate[2027.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v169	#c[2027.163674,B]
C170	#reaction_rate[2062.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v170	#c[2062.436326,A]
n2.0
C171	#reaction_rate[2062.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v171	#c[2062.436326,B]
C172	#reaction_rate[2088.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v172	#c[2088.0,A]
n2.0
C173	#reaction_rate[2088.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v173	#c[2088.0,B]
C174	#reaction_rate[2099.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v174	#c[2099.163674,A]
n2.0
C175	#reaction_rate[2099.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v175	#c[2099.163674,B]
C176	#reaction_rate[2134.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v176	#c[2134.436326,A]
n2.0
C177	#reaction_rate[2134.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v177	#c[2134.436326,B]
C178	#reaction_rate[2160.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v178	#c[2160.0,A]
n2.0
C179	#reaction_rate[2160.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v179	#c[2160.0,B]
C180	#reaction_rate[2171.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v180	#c[2171.163674,A]
n2.0
C181	#reaction_rate[2171.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v181	#c[2171.163674,B]
C182	#reaction_rate[2206.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v182	#c[2206.436326,A]
n2.0
C183	#reaction_rate[2206.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v183	#c[2206.436326,B]
C184	#reaction_rate[2232.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v184	#c[2232.0,A]
n2.0
C185	#reaction_rate[2232.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v185	#c[2232.0,B]
C186	#reaction_rate[2243.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v186	#c[2243.163674,A]
n2.0
C187	#reaction_rate[2243.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v187	#c[2243.163674,B]
C188	#reaction_rate[2278.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v188	#c[2278.436326,A]
n2.0
C189	#reaction_rate[2278.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v189	#c[2278.436326,B]
C190	#reaction_rate[2304.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v190	#c[2304.0,A]
n2.0
C191	#reaction_rate[2304.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v191	#c[2304.0,B]
C192	#reaction_rate[2315.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v192	#c[2315.163674,A]
n2.0
C193	#reaction_rate[2315.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v193	#c[2315.163674,B]
C194	#reaction_rate[2350.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v194	#c[2350.436326,A]
n2.0
C195	#reaction_rate[2350.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v195	#c[2350.436326,B]
C196	#reaction_rate[2376.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v196	#c[2376.0,A]
n2.0
C197	#reaction_rate[2376.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v197	#c[2376.0,B]
C198	#reaction_rate[2387.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v198	#c[2387.163674,A]
n2.0
C199	#reaction_rate[2387.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v199	#c[2387.163674,B]
C200	#reaction_rate[2422.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v200	#c[2422.436326,A]
n2.0
C201	#reaction_rate[2422.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v201	#c[2422.436326,B]
C202	#reaction_rate[2448.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v202	#c[2448.0,A]
n2.0
C203	#reaction_rate[2448.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v203	#c[2448.0,B]
C204	#reaction_rate[2459.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v204	#c[2459.163674,A]
n2.0
C205	#reaction_rate[2459.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v205	#c[2459.163674,B]
C206	#reaction_rate[2494.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v206	#c[2494.436326,A]
n2.0
C207	#reaction_rate[2494.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v207	#c[2494.436326,B]
C208	#reaction_rate[2520.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v208	#c[2520.0,A]
n2.0
C209	#reaction_rate[2520.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v209	#c[2520.0,B]
C210	#reaction_rate[2531.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v210	#c[2531.163674,A]
n2.0
C211	#reaction_rate[2531.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v211	#c[2531.163674,B]
C212	#reaction_rate[2566.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v212	#c[2566.436326,A]
n2.0
C213	#reaction_rate[2566.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v213	#c[2566.436326,B]
C214	#reaction_rate[2592.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v214	#c[2592.0,A]
n2.0
C215	#reaction_rate[2592.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v215	#c[2592.0,B]
C216	#reaction_rate[2603.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v216	#c[2603.163674,A]
n2.0
C217	#reaction_rate[2603.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v217	#c[2603.163674,B]
C218	#reaction_rate[2638.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v218	#c[2638.436326,A]
n2.0
C219	#reaction_rate[2638.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v219	#c[2638.436326,B]
C220	#reaction_rate[2664.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v220	#c[2664.0,A]
n2.0
C221	#reaction_rate[2664.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v221	#c[2664.0,B]
C222	#reaction_rate[2675.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v222	#c[2675.163674,A]
n2.0
C223	#reaction_rate[2675.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v223	#c[2675.163674,B]
C224	#reaction_rate[2710.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v224	#c[2710.436326,A]
n2.0
C225	#reaction_rate[2710.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v225	#c[2710.436326,B]
C226	#reaction_rate[2736.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v226	#c[2736.0,A]
n2.0
C227	#reaction_rate[2736.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v227	#c[2736.0,B]
C228	#reaction_rate[2747.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v228	#c[2747.163674,A]
n2.0
C229	#reaction_rate[2747.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v229	#c[2747.163674,B]
C230	#reaction_rate[2782.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v230	#c[2782.436326,A]
n2.0
C231	#reaction_rate[2782.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v231	#c[2782.436326,B]
C232	#reaction_rate[2808.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v232	#c[2808.0,A]
n2.0
C233	#reaction_rate[2808.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v233	#c[2808.0,B]
C234	#reaction_rate[2819.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v234	#c[2819.163674,A]
n2.0
C235	#reaction_rate[2819.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v235	#c[2819.163674,B]
C236	#reaction_rate[2854.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v236	#c[2854.436326,A]
n2.0
C237	#reaction_rate[2854.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v237	#c[2854.436326,B]
C238	#reaction_rate[2880.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v238	#c[2880.0,A]
n2.0
C239	#reaction_rate[2880.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v239	#c[2880.0,B]
C240	#reaction_rate[2891.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v240	#c[2891.163674,A]
n2.0
C241	#reaction_rate[2891.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v241	#c[2891.163674,B]
C242	#reaction_rate[2926.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v242	#c[2926.436326,A]
n2.0
C243	#reaction_rate[2926.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v243	#c[2926.436326,B]
C244	#reaction_rate[2952.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v244	#c[2952.0,A]
n2.0
C245	#reaction_rate[2952.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v245	#c[2952.0,B]
C246	#reaction_rate[2963.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v246	#c[2963.163674,A]
n2.0
C247	#reaction_rate[2963.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v247	#c[2963.163674,B]
C248	#reaction_rate[2998.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v248	#c[2998.436326,A]
n2.0
C249	#reaction_rate[2998.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v249	#c[2998.436326,B]
C250	#reaction_rate[3024.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v250	#c[3024.0,A]
n2.0
C251	#reaction_rate[3024.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v251	#c[3024.0,B]
C252	#reaction_rate[3035.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v252	#c[3035.163674,A]
n2.0
C253	#reaction_rate[3035.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v253	#c[3035.163674,B]
C254	#reaction_rate[3070.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v254	#c[3070.436326,A]
n2.0
C255	#reaction_rate[3070.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v255	#c[3070.436326,B]
C256	#reaction_rate[3096.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v256	#c[3096.0,A]
n2.0
C257	#reaction_rate[3096.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v257	#c[3096.0,B]
C258	#reaction_rate[3107.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v258	#c[3107.163674,A]
n2.0
C259	#reaction_rate[3107.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v259	#c[3107.163674,B]
C260	#reaction_rate[3142.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v260	#c[3142.436326,A]
n2.0
C261	#reaction_rate[3142.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v261	#c[3142.436326,B]
C262	#reaction_rate[3168.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v262	#c[3168.0,A]
n2.0
C263	#reaction_rate[3168.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v263	#c[3168.0,B]
C264	#reaction_rate[3179.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v264	#c[3179.163674,A]
n2.0
C265	#reaction_rate[3179.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v265	#c[3179.163674,B]
C266	#reaction_rate[3214.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v266	#c[3214.436326,A]
n2.0
C267	#reaction_rate[3214.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v267	#c[3214.436326,B]
C268	#reaction_rate[3240.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v268	#c[3240.0,A]
n2.0
C269	#reaction_rate[3240.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v269	#c[3240.0,B]
C270	#reaction_rate[3251.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v270	#c[3251.163674,A]
n2.0
C271	#reaction_rate[3251.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v271	#c[3251.163674,B]
C272	#reaction_rate[3286.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v272	#c[3286.436326,A]
n2.0
C273	#reaction_rate[3286.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v273	#c[3286.436326,B]
C274	#reaction_rate[3312.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v274	#c[3312.0,A]
n2.0
C275	#reaction_rate[3312.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v275	#c[3312.0,B]
C276	#reaction_rate[3323.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v276	#c[3323.163674,A]
n2.0
C277	#reaction_rate[3323.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v277	#c[3323.163674,B]
C278	#reaction_rate[3358.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v278	#c[3358.436326,A]
n2.0
C279	#reaction_rate[3358.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v279	#c[3358.436326,B]
C280	#reaction_rate[3384.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v280	#c[3384.0,A]
n2.0
C281	#reaction_rate[3384.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v281	#c[3384.0,B]
C282	#reaction_rate[3395.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v282	#c[3395.163674,A]
n2.0
C283	#reaction_rate[3395.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v283	#c[3395.163674,B]
C284	#reaction_rate[3430.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v284	#c[3430.436326,A]
n2.0
C285	#reaction_rate[3430.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v285	#c[3430.436326,B]
C286	#reaction_rate[3456.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v286	#c[3456.0,A]
n2.0
C287	#reaction_rate[3456.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v287	#c[3456.0,B]
C288	#reaction_rate[3467.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v288	#c[3467.163674,A]
n2.0
C289	#reaction_rate[3467.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v289	#c[3467.163674,B]
C290	#reaction_rate[3502.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v290	#c[3502.436326,A]
n2.0
C291	#reaction_rate[3502.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v291	#c[3502.436326,B]
C292	#reaction_rate[3528.0,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v292	#c[3528.0,A]
n2.0
C293	#reaction_rate[3528.0,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v293	#c[3528.0,B]
C294	#reaction_rate[3539.163674,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v294	#c[3539.163674,A]
n2.0
C295	#reaction_rate[3539.163674,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v295	#c[3539.163674,B]
C296	#reaction_rate[3574.436326,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v296	#c[3574.436326,A]
n2.0
C297	#reaction_rate[3574.436326,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v297	#c[3574.436326,B]
C298	#reaction_rate[3600,AtoB]
o16	#-
o2	#*
v300	#k[AtoB]
o5	#^
v298	#c[3600,A]
n2.0
C299	#reaction_rate[3600,BtoC]
o16	#-
o2	#*
v301	#k[BtoC]
v299	#c[3600,B]
C300	#compute_k[1]
o2	#*
n-1.32e+19
o44	#exp
o3	# /
n-140000
o2	#*
n8.314
v302	#T
C301	#compute_k[2]
o2	#*
n-10900000000000.0
o44	#exp
o3	# /
n-100000
o2	#*
n8.314
v302	#T
C302	#reaction_rate[0,AtoB]
n0
C303	#reaction_rate[0,BtoC]
n0
C304	#stoichiometry[0,A]
n0
C305	#stoichiometry[0,B]
n0
C306	#stoichiometry[0,C]
n0
C307	#stoichiometry[11.163674,A]
n0
C308	#stoichiometry[11.163674,B]
n0
C309	#stoichiometry[11.163674,C]
n0
C310	#stoichiometry[46.436326,A]
n0
C311	#stoichiometry[46.436326,B]
n0
C312	#stoichiometry[46.436326,C]
n0
C313	#stoichiometry[72.0,A]
n0
C314	#stoichiometry[72.0,B]
n0
C315	#stoichiometry[72.0,C]
n0
C316	#stoichiometry[83.163674,A]
n0
C317	#stoichiometry[83.163674,B]
n0
C318	#stoichiometry[83.163674,C]
n0
C319	#stoichiometry[118.436326,A]
n0
C320	#stoichiometry[118.436326,B]
n0
C321	#stoichiometry[118.436326,C]
n0
C322	#stoichiometry[144.0,A]
n0
C323	#stoichiometry[144.0,B]
n0
C324	#stoichiometry[144.0,C]
n0
C325	#stoichiometry[155.163674,A]
n0
C326	#stoichiometry[155.163674,B]
n0
C327	#stoichiometry[155.163674,C]
n0
C328	#stoichiometry[190.436326,A]
n0
C329	#stoichiometry[190.436326,B]
n0
C330	#stoichiometry[190.436326,C]
n0
C331	#stoichiometry[216.0,A]
n0
C332	#stoichiometry[216.0,B]
n0
C333	#stoichiometry[216.0,C]
n0
C334	#stoichiometry[227.163674,A]
n0
C335	#stoichiometry[227.163674,B]
n0
C336	#stoichiometry[227.163674,C]
n0
C337	#stoichiometry[262.436326,A]
n0
C338	#stoichiometry[262.436326,B]
n0
C339	#stoichiometry[262.436326,C]
n0
C340	#stoichiometry[288.0,A]
n0
C341	#stoichiometry[288.0,B]
n0
C342	#stoichiometry[288.0,C]
n0
C343	#stoichiometry[299.163674,A]
n0
C344	#stoichiometry[299.163674,B]
n0
C345	#stoichiometry[299.163674,C]
n0
C346	#stoichiometry[334.436326,A]
n0
C347	#stoichiometry[334.436326,B]
n0
C348	#stoichiometry[334.436326,C]
n0
C349	#stoichiometry[360.0,A]
n0
C350	#stoichiometry[360.0,B]
n0
C351	#stoichiometry[360.0,C]
n0
C352	#stoichiometry[371.163674,A]
n0
C353	#stoichiometry[371.163674,B]
n0
C354	#stoichiometry[371.163674,C]
n0
C355	#stoichiometry[406.436326,A]
n0
C356	#stoichiometry[406.436326,B]
n0
C357	#stoichiometry[406.436326,C]
n0
C358	#stoichiometry[432.0,A]
n0
C359	#stoichiometry[432.0,B]
n0
C360	#stoichiometry[432.0,C]
n0
C361	#stoichiometry[443.163674,A]
n0
C362	#stoichiometry[443.163674,B]
n0
C363	#stoichiometry[443.163674,C]
n0
C364	#stoichiometry[478.436326,A]
n0
C365	#stoichiometry[478.436326,B]
n0
C366	#stoichiometry[478.436326,C]
n0
C367	#stoichiometry[504.0,A]
n0
C368	#stoichiometry[504.0,B]
n0
C369	#stoichiometry[504.0,C]
n0
C370	#stoichiometry[515.163674,A]
n0
C371	#stoichiometry[515.163674,B]
n0
C372	#stoichiometry[515.163674,C]
n0
C373	#stoichiometry[550.436326,A]
n0
C374	#stoichiometry[550.436326,B]
n0
C375	#stoichiometry[550.436326,C]
n0
C376	#stoichiometry[576.0,A]
n0
C377	#stoichiometry[576.0,B]
n0
C378	#stoichiometry[576.0,C]
n0
C379	#stoichiometry[587.163674,A]
n0
C380	#stoichiometry[587.163674,B]
n0
C381	#stoichiometry[587.163674,C]
n0
C382	#stoichiometry[622.436326,A]
n0
C383	#stoichiometry[622.436326,B]
n0
C384	#stoichiometry[622.436326,C]
n0
C385	#stoichiometry[648.0,A]
n0
C386	#stoichiometry[648.0,B]
n0
C387	#stoichiometry[648.0,C]
n0
C388	#stoichiometry[659.163674,A]
n0
C389	#stoichiometry[659.163674,B]
n0
C390	#stoichiometry[659.163674,C]
n0
C391	#stoichiometry[694.436326,A]
n0
C392	#stoichiometry[694.436326,B]
n0
C393	#stoichiometry[694.436326,C]
n0
C394	#stoichiometry[720.0,A]
n0
C395	#stoichiometry[720.0,B]
n0
C396	#stoichiometry[720.0,C]
n0
C397	#stoichiometry[731.163674,A]
n0
C398	#stoichiometry[731.163674,B]
n0
C399	#stoichiometry[731.163674,C]
n0
C400	#stoichiometry[766.436326,A]
n0
C401	#stoichiometry[766.436326,B]
n0
C402	#stoichiometry[766.436326,C]
n0
C403	#stoichiometry[792.0,A]
n0
C404	#stoichiometry[792.0,B]
n0
C405	#stoichiometry[792.0,C]
n0
C406	#stoichiometry[803.163674,A]
n0
C407	#stoichiometry[803.163674,B]
n0
C408	#stoichiometry[803.163674,C]
n0
C409	#stoichiometry[838.436326,A]
n0
C410	#stoichiometry[838.436326,B]
n0
C411	#stoichiometry[838.436326,C]
n0
C412	#stoichiometry[864.0,A]
n0
C413	#stoichiometry[864.0,B]
n0
C414	#stoichiometry[864.0,C]
n0
C415	#stoichiometry[875.163674,A]
n0
C416	#stoichiometry[875.163674,B]
n0
C417	#stoichiometry[875.163674,C]
n0
C418	#stoichiometry[910.436326,A]
n0
C419	#stoichiometry[910.436326,B]
n0
C420	#stoichiometry[910.436326,C]
n0
C421	#stoichiometry[936.0,A]
n0
C422	#stoichiometry[936.0,B]
n0
C423	#stoichiometry[936.0,C]
n0
C424	#stoichiometry[947.163674,A]
n0
C425	#stoichiometry[947.163674,B]
n0
C426	#stoichiometry[947.163674,C]
n0
C427	#stoichiometry[982.436326,A]
n0
C428	#stoichiometry[982.436326,B]
n0
C429	#stoichiometry[982.436326,C]
n0
C430	#stoichiometry[1008.0,A]
n0
C431	#stoichiometry[1008.0,B]
n0
C432	#stoichiometry[1008.0,C]
n0
C433	#stoichiometry[1019.163674,A]
n0
C434	#stoichiometry[1019.163674,B]
n0
C435	#stoichiometry[1019.163674,C]
n0
C436	#stoichiometry[1054.436326,A]
n0
C437	#stoichiometry[1054.436326,B]
n0
C438	#stoichiometry[1054.436326,C]
n0
C439	#stoichiometry[1080.0,A]
n0
C440	#stoichiometry[1080.0,B]
n0
C441	#stoichiometry[1080.0,C]
n0
C442	#stoichiometry[1091.163674,A]
n0
C443	#stoichiometry[1091.163674,B]
n0
C444	#stoichiometry[1091.163674,C]
n0
C445	#stoichiometry[1126.436326,A]
n0
C446	#stoichiometry[1126.436326,B]
n0
C447	#stoichiometry[1126.436326,C]
n0
C448	#stoichiometry[1152.0,A]
n0
C449	#stoichiometry[1152.0,B]
n0
C450	#stoichiometry[1152.0,C]
n0
C451	#stoichiometry[1163.163674,A]
n0
C452	#stoichiometry[1163.163674,B]
n0
C453	#stoichiometry[1163.163674,C]
n0
C454	#stoichiometry[1198.436326,A]
n0
C455	#stoichiometry[1198.436326,B]
n0
C456	#stoichiometry[1198.436326,C]
n0
C457	#stoichiometry[1224.0,A]
n0
C458	#stoichiometry[1224.0,B]
n0
C459	#stoichiometry[1224.0,C]
n0
C460	#stoichiometry[1235.163674,A]
n0
C461	#stoichiometry[1235.163674,B]
n0
C462	#stoichiometry[1235.163674,C]
n0
C463	#stoichiometry[1270.436326,A]
n0
C464	#stoichiometry[1270.436326,B]
n0
C465	#stoichiometry[1270.436326,C]
n0
C466	#stoichiometry[1296.0,A]
n0
C467	#stoichiometry[1296.0,B]
n0
C468	#stoichiometry[1296.0,C]
n0
C469	#stoichiometry[1307.163674,A]
n0
C470	#stoichiometry[1307.163674,B]
n0
C471	#stoichiometry[1307.163674,C]
n0
C472	#stoichiometry[1342.436326,A]
n0
C473	#stoichiometry[1342.436326,B]
n0
C474	#stoichiometry[1342.436326,C]
n0
C475	#stoichiometry[1368.0,A]
n0
C476	#stoichiometry[1368.0,B]
n0
C477	#stoichiometry[1368.0,C]
n0
C478	#stoichiometry[1379.163674,A]
n0
C479	#stoichiometry[1379.163674,B]
n0
C480	#stoichiometry[1379.163674,C]
n0
C481	#stoichiometry[1414.436326,A]
n0
C482	#stoichiometry[1414.436326,B]
n0
C483	#stoichiometry[1414.436326,C]
n0
C484	#stoichiometry[1440.0,A]
n0
C485	#stoichiometry[1440.0,B]
n0
C486	#stoichiometry[1440.0,C]
n0
C487	#stoichiometry[1451.163674,A]
n0
C488	#stoichiometry[1451.163674,B]
n0
C489	#stoichiometry[1451.163674,C]
n0
C490	#stoichiometry[1486.436326,A]
n0
C491	#stoichiometry[1486.436326,B]
n0
C492	#stoichiometry[1486.436326,C]
n0
C493	#stoichiometry[1512.0,A]
n0
C494	#stoichiometry[1512.0,B]
n0
C495	#stoichiometry[1512.0,C]
n0
C496	#stoichiometry[1523.163674,A]
n0
C497	#stoichiometry[1523.163674,B]
n0
C498	#stoichiometry[1523.163674,C]
n0
C499	#stoichiometry[1558.436326,A]
n0
C500	#stoichiometry[1558.436326,B]
n0
C501	#stoichiometry[1558.436326,C]
n0
C502	#stoichiometry[1584.0,A]
n0
C503	#stoichiometry[1584.0,B]
n0
C504	#stoichiometry[1584.0,C]
n0
C505	#stoichiometry[1595.163674,A]
n0
C506	#stoichiometry[1595.163674,B]
n0
C507	#stoichiometry[1595.163674,C]
n0
C508	#stoichiometry[1630.436326,A]
n0
C509	#stoichiometry[1630.436326,B]
n0
C510	#stoichiometry[1630.436326,C]
n0
C511	#stoichiometry[1656.0,A]
n0
C512	#stoichiometry[1656.0,B]
n0
C513	#stoichiometry[1656.0,C]
n0
C514	#stoichiometry[1667.163674,A]
n0
C515	#stoichiometry[1667.163674,B]
n0
C516	#stoichiometry[1667.163674,C]
n0
C517	#stoichiometry[1702.436326,A]
n0
C518	#stoichiometry[1702.436326,B]
n0
C519	#stoichiometry[1702.436326,C]
n0
C520	#stoichiometry[1728.0,A]
n0
C521	#stoichiometry[1728.0,B]
n0
C522	#stoichiometry[1728.0,C]
n0
C523	#stoichiometry[1739.163674,A]
n0
C524	#stoichiometry[1739.163674,B]
n0
C525	#stoichiometry[1739.163674,C]
n0
C526	#stoichiometry[1774.436326,A]
n0
C527	#stoichiometry[1774.436326,B]
n0
C528	#stoichiometry[1774.436326,C]
n0
C529	#stoichiometry[1800.0,A]
n0
C530	#stoichiometry[1800.0,B]
n0
C531	#stoichiometry[1800.0,C]
n0
C532	#stoichiometry[1811.163674,A]
n0
C533	#stoichiometry[1811.163674,B]
n0
C534	#stoichiometry[1811.163674,C]
n0
C535	#stoichiometry[1846.436326,A]
n0
C536	#stoichiometry[1846.436326,B]
n0
C537	#stoichiometry[1846.436326,C]
n0
C538	#stoichiometry[1872.0,A]
n0
C539	#stoichiometry[1872.0,B]
n0
C540	#stoichiometry[1872.0,C]
n0
C541	#stoichiometry[1883.163674,A]
n0
C542	#stoichiometry[1883.163674,B]
n0
C543	#stoichiometry[1883.163674,C]
n0
C544	#stoichiometry[1918.436326,A]
n0
C545	#stoichiometry[1918.436326,B]
n0
C546	#stoichiometry[1918.436326,C]
n0
C547	#stoichiometry[1944.0,A]
n0
C548	#stoichiometry[1944.0,B]
n0
C549	#stoichiometry[1944.0,C]
n0
C550	#stoichiometry[1955.163674,A]
n0
C551	#stoichiometry[1955.163674,B]
n0
C552	#stoichiometry[1955.163674,C]
n0
C553	#stoichiometry[1990.436326,A]
n0
C554	#stoichiometry[1990.436326,B]
n0
C555	#stoichiometry[1990.436326,C]
n0
C556	#stoichiometry[2016.0,A]
n0
C557	#stoichiometry[2016.0,B]
n0
C558	#stoichiometry[2016.0,C]
n0
C559	#stoichiometry[2027.163674,A]
n0
C560	#stoichiometry[2027.163674,B]
n0
C561	#stoichiometry[2027.163674,C]
n0
C562	#stoichiometry[2062.436326,A]
n0
C563	#stoichiometry[2062.436326,B]
n0
C564	#stoichiometry[2062.436326,C]
n0
C565	#stoichiometry[2088.0,A]
n0
C566	#stoichiometry[2088.0,B]
n0
C567	#stoichiometry[2088.0,C]
n0
C568	#stoichiometry[2099.163674,A]
n0
C569	#stoichiometry[2099.163674,B]
n0
C570	#stoichiometry[2099.163674,C]
n0
C571	#stoichiometry[2134.436326,A]
n0
C572	#stoichiometry[2134.436326,B]
n0
C573	#stoichiometry[2134.436326,C]
n0
C574	#stoichiometry[2160.0,A]
n0
C575	#stoichiometry[2160.0,B]
n0
C576	#stoichiometry[2160.0,C]
n0
C577	#stoichiometry[2171.163674,A]
n0
C578	#stoichiometry[2171.163674,B]
n0
C579	#stoichiometry[2171.163674,C]
n0
C580	#stoichiometry[2206.436326,A]
n0
C581	#stoichiometry[2206.436326,B]
n0
C582	#stoichiometry[2206.436326,C]
n0
C583	#stoichiometry[2232.0,A]
n0
C584	#stoichiometry[2232.0,B]
n0
C585	#stoichiometry[2232.0,C]
n0
C586	#stoichiometry[2243.163674,A]
n0
C587	#stoichiometry[2243.163674,B]
n0
C588	#stoichiometry[2243.163674,C]
n0
C589	#stoichiometry[2278.436326,A]
n0
C590	#stoichiometry[2278.436326,B]
n0
C591	#stoichiometry[2278.436326,C]
n0
C592	#stoichiometry[2304.0,A]
n0
C593	#stoichiometry[2304.0,B]
n0
C594	#stoichiometry[2304.0,C]
n0
C595	#stoichiometry[2315.163674,A]
n0
C596	#stoichiometry[2315.163674,B]
n0
C597	#stoichiometry[2315.163674,C]
n0
C598	#stoichiometry[2350.436326,A]
n0
C599	#stoichiometry[2350.436326,B]
n0
C600	#stoichiometry[2350.436326,C]
n0
C601	#stoichiometry[2376.0,A]
n0
C602	#stoichiometry[2376.0,B]
n0
C603	#stoichiometry[2376.0,C]
n0
C604	#stoichiometry[2387.163674,A]
n0
C605	#stoichiometry[2387.163674,B]
n0
C606	#stoichiometry[2387.163674,C]
n0
C607	#stoichiometry[2422.436326,A]
n0
C608	#stoichiometry[2422.436326,B]
n0
C609	#stoichiometry[2422.436326,C]
n0
C610	#stoichiometry[2448.0,A]
n0
C611	#stoichiometry[2448.0,B]
n0
C612	#stoichiometry[2448.0,C]
n0
C613	#stoichiometry[2459.163674,A]
n0
C614	#stoichiometry[2459.163674,B]
n0
C615	#stoichiometry[2459.163674,C]
n0
C616	#stoichiometry[2494.436326,A]
n0
C617	#stoichiometry[2494.436326,B]
n0
C618	#stoichiometry[2494.436326,C]
n0
C619	#stoichiometry[2520.0,A]
n0
C620	#stoichiometry[2520.0,B]
n0
C621	#stoichiometry[2520.0,C]
n0
C622	#stoichiometry[2531.163674,A]
n0
C623	#stoichiometry[2531.163674,B]
n0
C624	#stoichiometry[2531.163674,C]
n0
C625	#stoichiometry[2566.436326,A]
n0
C626	#stoichiometry[2566.436326,B]
n0
C627	#stoichiometry[2566.436326,C]
n0
C628	#stoichiometry[2592.0,A]
n0
C629	#stoichiometry[2592.0,B]
n0
C630	#stoichiometry[2592.0,C]
n0
C631	#stoichiometry[2603.163674,A]
n0
C632	#stoichiometry[2603.163674,B]
n0
C633	#stoichiometry[2603.163674,C]
n0
C634	#stoichiometry[2638.436326,A]
n0
C635	#stoichiometry[2638.436326,B]
n0
C636	#stoichiometry[2638.436326,C]
n0
C637	#stoichiometry[2664.0,A]
n0
C638	#stoichiometry[2664.0,B]
n0
C639	#stoichiometry[2664.0,C]
n0
C640	#stoichiometry[2675.163674,A]
n0
C641	#stoichiometry[2675.163674,B]
n0
C642	#stoichiometry[2675.163674,C]
n0
C643	#stoichiometry[2710.436326,A]
n0
C644	#stoichiometry[2710.436326,B]
n0
C645	#stoichiometry[2710.436326,C]
n0
C646	#stoichiometry[2736.0,A]
n0
C647	#stoichiometry[2736.0,B]
n0
C648	#stoichiometry[2736.0,C]
n0
C649	#stoichiometry[2747.163674,A]
n0
C650	#stoichiometry[2747.163674,B]
n0
C651	#stoichiometry[2747.163674,C]
n0
C652	#stoichiometry[2782.436326,A]
n0
C653	#stoichiometry[2782.436326,B]
n0
C654	#stoichiometry[2782.436326,C]
n0
C655	#stoichiometry[2808.0,A]
n0
C656	#stoichiometry[2808.0,B]
n0
C657	#stoichiometry[2808.0,C]
n0
C658	#stoichiometry[2819.163674,A]
n0
C659	#stoichiometry[2819.163674,B]
n0
C660	#stoichiometry[2819.163674,C]
n0
C661	#stoichiometry[2854.436326,A]
n0
C662	#stoichiometry[2854.436326,B]
n0
C663	#stoichiometry[2854.436326,C]
n0
C664	#stoichiometry[2880.0,A]
n0
C665	#stoichiometry[2880.0,B]
n0
C666	#stoichiometry[2880.0,C]
n0
C667	#stoichiometry[2891.163674,A]
n0
C668	#stoichiometry[2891.163674,B]
n0
C669	#stoichiometry[2891.163674,C]
n0
C670	#stoichiometry[2926.436326,A]
n0
C671	#stoichiometry[2926.436326,B]
n0
C672	#stoichiometry[2926.436326,C]
n0
C673	#stoichiometry[2952.0,A]
n0
C674	#stoichiometry[2952.0,B]
n0
C675	#stoichiometry[2952.0,C]
n0
C676	#stoichiometry[2963.163674,A]
n0
C677	#stoichiometry[2963.163674,B]
n0
C678	#stoichiometry[2963.163674,C]
n0
C679	#stoichiometry[2998.436326,A]
n0
C680	#stoichiometry[2998.436326,B]
n0
C681	#stoichiometry[2998.436326,C]
n0
C682	#stoichiometry[3024.0,A]
n0
C683	#stoichiometry[3024.0,B]
n0
C684	#stoichiometry[3024.0,C]
n0
C685	#stoichiometry[3035.163674,A]
n0
C686	#stoichiometry[3035.163674,B]
n0
C687	#stoichiometry[3035.163674,C]
n0
C688	#stoichiometry[3070.436326,A]
n0
C689	#stoichiometry[3070.436326,B]
n0
C690	#stoichiometry[3070.436326,C]
n0
C691	#stoichiometry[3096.0,A]
n0
C692	#stoichiometry[3096.0,B]
n0
C693	#stoichiometry[3096.0,C]
n0
C694	#stoichiometry[3107.163674,A]
n0
C695	#stoichiometry[3107.163674,B]
n0
C696	#stoichiometry[3107.163674,C]
n0
C697	#stoichiometry[3142.436326,A]
n0
C698	#stoichiometry[3142.436326,B]
n0
C699	#stoichiometry[3142.436326,C]
n0
C700	#stoichiometry[3168.0,A]
n0
C701	#stoichiometry[3168.0,B]
n0
C702	#stoichiometry[3168.0,C]
n0
C703	#stoichiometry[3179.163674,A]
n0
C704	#stoichiometry[3179.163674,B]
n0
C705	#stoichiometry[3179.163674,C]
n0
C706	#stoichiometry[3214.436326,A]
n0
C707	#stoichiometry[3214.436326,B]
n0
C708	#stoichiometry[3214.436326,C]
n0
C709	#stoichiometry[3240.0,A]
n0
C710	#stoichiometry[3240.0,B]
n0
C711	#stoichiometry[3240.0,C]
n0
C712	#stoichiometry[3251.163674,A]
n0
C713	#stoichiometry[3251.163674,B]
n0
C714	#stoichiometry[3251.163674,C]
n0
C715	#stoichiometry[3286.436326,A]
n0
C716	#stoichiometry[3286.436326,B]
n0
C717	#stoichiometry[3286.436326,C]
n0
C718	#stoichiometry[3312.0,A]
n0
C719	#stoichiometry[3312.0,B]
n0
C720	#stoichiometry[3312.0,C]
n0
C721	#stoichiometry[3323.163674,A]
n0
C722	#stoichiometry[3323.163674,B]
n0
C723	#stoichiometry[3323.163674,C]
n0
C724	#stoichiometry[3358.436326,A]
n0
C725	#stoichiometry[3358.436326,B]
n0
C726	#stoichiometry[3358.436326,C]
n0
C727	#stoichiometry[3384.0,A]
n0
C728	#stoichiometry[3384.0,B]
n0
C729	#stoichiometry[3384.0,C]
n0
C730	#stoichiometry[3395.163674,A]
n0
C731	#stoichiometry[3395.163674,B]
n0
C732	#stoichiometry[3395.163674,C]
n0
C733	#stoichiometry[3430.436326,A]
n0
C734	#stoichiometry[3430.436326,B]
n0
C735	#stoichiometry[3430.436326,C]
n0
C736	#stoichiometry[3456.0,A]
n0
C737	#stoichiometry[3456.0,B]
n0
C738	#stoichiometry[3456.0,C]
n0
C739	#stoichiometry[3467.163674,A]
n0
C740	#stoichiometry[3467.163674,B]
n0
C741	#stoichiometry[3467.163674,C]
n0
C742	#stoichiometry[3502.436326,A]
n0
C743	#stoichiometry[3502.436326,B]
n0
C744	#stoichiometry[3502.436326,C]
n0
C745	#stoichiometry[3528.0,A]
n0
C746	#stoichiometry[3528.0,B]
n0
C747	#stoichiometry[3528.0,C]
n0
C748	#stoichiometry[3539.163674,A]
n0
C749	#stoichiometry[3539.163674,B]
n0
C750	#stoichiometry[3539.163674,C]
n0
C751	#stoichiometry[3574.436326,A]
n0
C752	#stoichiometry[3574.436326,B]
n0
C753	#stoichiometry[3574.436326,C]
n0
C754	#stoichiometry[3600,A]
n0
C755	#stoichiometry[3600,B]
n0
C756	#stoichiometry[3600,C]
n0
C757	#dcdt_disc_eq[11.163674,A]
n0
C758	#dcdt_disc_eq[11.163674,B]
n0
C759	#dcdt_disc_eq[11.163674,C]
n0
C760	#dcdt_disc_eq[46.436326,A]
n0
C761	#dcdt_disc_eq[46.436326,B]
n0
C762	#dcdt_disc_eq[46.436326,C]
n0
C763	#dcdt_disc_eq[72.0,A]
n0
C764	#dcdt_disc_eq[72.0,B]
n0
C765	#dcdt_disc_eq[72.0,C]
n0
C766	#dcdt_disc_eq[83.163674,A]
n0
C767	#dcdt_disc_eq[83.163674,B]
n0
C768	#dcdt_disc_eq[83.163674,C]
n0
C769	#dcdt_disc_eq[118.436326,A]
n0
C770	#dcdt_disc_eq[118.436326,B]
n0
C771	#dcdt_disc_eq[118.436326,C]
n0
C772	#dcdt_disc_eq[144.0,A]
n0
C773	#dcdt_disc_eq[144.0,B]
n0
C774	#dcdt_disc_eq[144.0,C]
n0
C775	#dcdt_disc_eq[155.163674,A]
n0
C776	#dcdt_disc_eq[155.163674,B]
n0
C777	#dcdt_disc_eq[155.163674,C]
n0
C778	#dcdt_disc_eq[190.436326,A]
n0
C779	#dcdt_disc_eq[190.436326,B]
n0
C780	#dcdt_disc_eq[190.436326,C]
n0
C781	#dcdt_disc_eq[216.0,A]
n0
C782	#dcdt_disc_eq[216.0,B]
n0
C783	#dcdt_disc_eq[216.0,C]
n0
C784	#dcdt_disc_eq[227.163674,A]
n0
C785	#dcdt_disc_eq[227.163674,B]
n0
C786	#dcdt_disc_eq[227.163674,C]
n0
C787	#dcdt_disc_eq[262.436326,A]
n0
C788	#dcdt_disc_eq[262.436326,B]
n0
C789	#dcdt_disc_eq[262.436326,C]
n0
C790	#dcdt_disc_eq[288.0,A]
n0
C791	#dcdt_disc_eq[288.0,B]
n0
C792	#dcdt_disc_eq[288.0,C]
n0
C793	#dcdt_disc_eq[299.163674,A]
n0
C794	#dcdt_disc_eq[299.163674,B]
n0
C795	#dcdt_disc_eq[299.163674,C]
n0
C796	#dcdt_disc_eq[334.436326,A]
n0
C797	#dcdt_disc_eq[334.436326,B]
n0
C798	#dcdt_disc_eq[334.436326,C]
n0
C799	#dcdt_disc_eq[360.0,A]
n0
C800	#dcdt_disc_eq[360.0,B]
n0
C801	#dcdt_disc_eq[360.0,C]
n0
C802	#dcdt_disc_eq[371.163674,A]
n0
C803	#dcdt_disc_eq[371.163674,B]
n0
C804	#dcdt_disc_eq[371.163674,C]
n0
C805	#dcdt_disc_eq[406.436326,A]
n0
C806	#dcdt_disc_eq[406.436326,B]
n0
C807	#dcdt_disc_eq[406.436326,C]
n0
C808	#dcdt_disc_eq[432.0,A]
n0
C809	#dcdt_disc_eq[432.0,B]
n0
C810	#dcdt_disc_eq[432.0,C]
n0
C811	#dcdt_disc_eq[443.163674,A]
n0
C812	#dcdt_disc_eq[443.163674,B]
n0
C813	#dcdt_disc_eq[443.163674,C]
n0
C814	#dcdt_disc_eq[478.436326,A]
n0
C815	#dcdt_disc_eq[478.436326,B]
n0
C816	#dcdt_disc_eq[478.436326,C]
n0
C817	#dcdt_disc_eq[504.0,A]
n0
C818	#dcdt_disc_eq[504.0,B]
n0
C819	#dcdt_disc_eq[504.0,C]
n0
C820	#dcdt_disc_eq[515.163674,A]
n0
C821	#dcdt_disc_eq[515.163674,B]
n0
C822	#dcdt_disc_eq[515.163674,C]
n0
C823	#dcdt_disc_eq[550.436326,A]
n0
C824	#dcdt_disc_eq[550.436326,B]
n0
C825	#dcdt_disc_eq[550.436326,C]
n0
C826	#dcdt_disc_eq[576.0,A]
n0
C827	#dcdt_disc_eq[576.0,B]
n0
C828	#dcdt_disc_eq[576.0,C]
n0
C829	#dcdt_disc_eq[587.163674,A]
n0
C830	#dcdt_disc_eq[587.163674,B]
n0
C831	#dcdt_disc_eq[587.163674,C]
n0
C832	#dcdt_disc_eq[622.436326,A]
n0
C833	#dcdt_disc_eq[622.436326,B]
n0
C834	#dcdt_disc_eq[622.436326,C]
n0
C835	#dcdt_disc_eq[648.0,A]
n0
C836	#dcdt_disc_eq[648.0,B]
n0
C837	#dcdt_disc_eq[648.0,C]
n0
C838	#dcdt_disc_eq[659.163674,A]
n0
C839	#dcdt_disc_eq[659.163674,B]
n0
C840	#dcdt_disc_eq[659.163674,C]
n0
C841	#dcdt_disc_eq[694.436326,A]
n0
C842	#dcdt_disc_eq[694.436326,B]
n0
C843	#dcdt_disc_eq[694.436326,C]
n0
C844	#dcdt_disc_eq[720.0,A]
n0
C845	#dcdt_disc_eq[720.0,B]
n0
C846	#dcdt_disc_eq[720.0,C]
n0
C847	#dcdt_disc_eq[731.163674,A]
n0
C848	#dcdt_disc_eq[731.163674,B]
n0
C849	#dcdt_disc_eq[731.163674,C]
n0
C850	#dcdt_disc_eq[766.436326,A]
n0
C851	#dcdt_disc_eq[766.436326,B]
n0
C852	#dcdt_disc_eq[766.436326,C]
n0
C853	#dcdt_disc_eq[792.0,A]
n0
C854	#dcdt_disc_eq[792.0,B]
n0
C855	#dcdt_disc_eq[792.0,C]
n0
C856	#dcdt_disc_eq[803.163674,A]
n0
C857	#dcdt_disc_eq[803.163674,B]
n0
C858	#dcdt_disc_eq[803.163674,C]
n0
C859	#dcdt_disc_eq[838.436326,A]
n0
C860	#dcdt_disc_eq[838.436326,B]
n0
C861	#dcdt_disc_eq[838.436326,C]
n0
C862	#dcdt_disc_eq[864.0,A]
n0
C863	#dcdt_disc_eq[864.0,B]
n0
C864	#dcdt_disc_eq[864.0,C]
n0
C865	#dcdt_disc_eq[875.163674,A]
n0
C866	#dcdt_disc_eq[875.163674,B]
n0
C867	#dcdt_disc_eq[875.163674,C]
n0
C868	#dcdt_disc_eq[910.436326,A]
n0
C869	#dcdt_disc_eq[910.436326,B]
n0
C870	#dcdt_disc_eq[910.436326,C]
n0
C871	#dcdt_disc_eq[936.0,A]
n0
C872	#dcdt_disc_eq[936.0,B]
n0
C873	#dcdt_disc_eq[936.0,C]
n0
C874	#dcdt_disc_eq[947.163674,A]
n0
C875	#dcdt_disc_eq[947.163674,B]
n0
C876	#dcdt_disc_eq[947.163674,C]
n0
C877	#dcdt_disc_eq[982.436326,A]
n0
C878	#dcdt_disc_eq[982.436326,B]
n0
C879	#dcdt_disc_eq[982.436326,C]
n0
C880	#dcdt_disc_eq[1008.0,A]
n0
C881	#dcdt_disc_eq[1008.0,B]
n0
C882	#dcdt_disc_eq[1008.0,C]
n0
C883	#dcdt_disc_eq[1019.163674,A]
n0
C884	#dcdt_disc_eq[1019.163674,B]
n0
C885	#dcdt_disc_eq[1019.163674,C]
n0
C886	#dcdt_disc_eq[1054.436326,A]
n0
C887	#dcdt_disc_eq[1054.436326,B]
n0
C888	#dcdt_disc_eq[1054.436326,C]
n0
C889	#dcdt_disc_eq[1080.0,A]
n0
C890	#dcdt_disc_eq[1080.0,B]
n0
C891	#dcdt_disc_eq[1080.0,C]
n0
C892	#dcdt_disc_eq[1091.163674,A]
n0
C893	#dcdt_disc_eq[1091.163674,B]
n0
C894	#dcdt_disc_eq[1091.163674,C]
n0
C895	#dcdt_disc_eq[1126.436326,A]
n0
C896	#dcdt_disc_eq[1126.436326,B]
n0
C897	#dcdt_disc_eq[1126.436326,C]
n0
C898	#dcdt_disc_eq[1152.0,A]
n0
C899	#dcdt_disc_eq[1152.0,B]
n0
C900	#dcdt_disc_eq[1152.0,C]
n0
C901	#dcdt_disc_eq[1163.163674,A]
n0
C902	#dcdt_disc_eq[1163.163674,B]
n0
C903	#dcdt_disc_eq[1163.163674,C]
n0
C904	#dcdt_disc_eq[1198.436326,A]
n0
C905	#dcdt_disc_eq[1198.436326,B]
n0
C906	#dcdt_disc_eq[1198.436326,C]
n0
C907	#dcdt_disc_eq[1224.0,A]
n0
C908	#dcdt_disc_eq[1224.0,B]
n0
C909	#dcdt_disc_eq[1224.0,C]
n0
C910	#dcdt_disc_eq[1235.163674,A]
n0
C911	#dcdt_disc_eq[1235.163674,B]
n0
C912	#dcdt_disc_eq[1235.163674,C]
n0
C913	#dcdt_disc_eq[1270.436326,A]
n0
C914	#dcdt_disc_eq[1270.436326,B]
n0
C915	#dcdt_disc_eq[1270.436326,C]
n0
C916	#dcdt_disc_eq[1296.0,A]
n0
C917	#dcdt_disc_eq[1296.0,B]
n0
C918	#dcdt_disc_eq[1296.0,C]
n0
C919	#dcdt_disc_eq[1307.163674,A]
n0
C920	#dcdt_disc_eq[1307.163674,B]
n0
C921	#dcdt_disc_eq[1307.163674,C]
n0
C922	#dcdt_disc_eq[1342.436326,A]
n0
C923	#dcdt_disc_eq[1342.436326,B]
n0
C924	#dcdt_disc_eq[1342.436326,C]
n0
C925	#dcdt_disc_eq[1368.0,A]
n0
C926	#dcdt_disc_eq[1368.0,B]
n0
C927	#dcdt_disc_eq[1368.0,C]
n0
C928	#dcdt_disc_eq[1379.163674,A]
n0
C929	#dcdt_disc_eq[1379.163674,B]
n0
C930	#dcdt_disc_eq[1379.163674,C]
n0
C931	#dcdt_disc_eq[1414.436326,A]
n0
C932	#dcdt_disc_eq[1414.436326,B]
n0
C933	#dcdt_disc_eq[1414.436326,C]
n0
C934	#dcdt_disc_eq[1440.0,A]
n0
C935	#dcdt_disc_eq[1440.0,B]
n0
C936	#dcdt_disc_eq[1440.0,C]
n0
C937	#dcdt_disc_eq[1451.163674,A]
n0
C938	#dcdt_disc_eq[1451.163674,B]
n0
C939	#dcdt_disc_eq[1451.163674,C]
n0
C940	#dcdt_disc_eq[1486.436326,A]
n0
C941	#dcdt_disc_eq[1486.436326,B]
n0
C942	#dcdt_disc_eq[1486.436326,C]
n0
C943	#dcdt_disc_eq[1512.0,A]
n0
C944	#dcdt_disc_eq[1512.0,B]
n0
C945	#dcdt_disc_eq[1512.0,C]
n0
C946	#dcdt_disc_eq[1523.163674,A]
n0
C947	#dcdt_disc_eq[1523.163674,B]
n0
C948	#dcdt_disc_eq[1523.163674,C]
n0
C949	#dcdt_disc_eq[1558.436326,A]
n0
C950	#dcdt_disc_eq[1558.436326,B]
n0
C951	#dcdt_disc_eq[1558.436326,C]
n0
C952	#dcdt_disc_eq[1584.0,A]
n0
C953	#dcdt_disc_eq[1584.0,B]
n0
C954	#dcdt_disc_eq[1584.0,C]
n0
C955	#dcdt_disc_eq[1595.163674,A]
n0
C956	#dcdt_disc_eq[1595.163674,B]
n0
C957	#dcdt_disc_eq[1595.163674,C]
n0
C958	#dcdt_disc_eq[1630.436326,A]
n0
C959	#dcdt_disc_eq[1630.436326,B]
n0
C960	#dcdt_disc_eq[1630.436326,C]
n0
C961	#dcdt_disc_eq[1656.0,A]
n0
C962	#dcdt_disc_eq[1656.0,B]
n0
C963	#dcdt_disc_eq[1656.0,C]
n0
C964	#dcdt_disc_eq[1667.163674,A]
n0
C965	#dcdt_disc_eq[1667.163674,B]
n0
C966	#dcdt_disc_eq[1667.163674,C]
n0
C967	#dcdt_disc_eq[1702.436326,A]
n0
C968	#dcdt_disc_eq[1702.436326,B]
n0
C969	#dcdt_disc_eq[1702.436326,C]
n0
C970	#dcdt_disc_eq[1728.0,A]
n0
C971	#dcdt_disc_eq[1728.0,B]
n0
C972	#dcdt_disc_eq[1728.0,C]
n0
C973	#dcdt_disc_eq[1739.163674,A]
n0
C974	#dcdt_disc_eq[1739.163674,B]
n0
C975	#dcdt_disc_eq[1739.163674,C]
n0
C976	#dcdt_disc_eq[1774.436326,A]
n0
C977	#dcdt_disc_eq[1774.436326,B]
n0
C978	#dcdt_disc_eq[1774.436326,C]
n0
C979	#dcdt_disc_eq[1800.0,A]
n0
C980	#dcdt_disc_eq[1800.0,B]
n0
C981	#dcdt_disc_eq[1800.0,C]
n0
C982	#dcdt_disc_eq[1811.163674,A]
n0
C983	#dcdt_disc_eq[1811.163674,B]
n0
C984	#dcdt_disc_eq[1811.163674,C]
n0
C985	#dcdt_disc_eq[1846.436326,A]
n0
C986	#dcdt_disc_eq[1846.436326,B]
n0
C987	#dcdt_disc_eq[1846.436326,C]
n0
C988	#dcdt_disc_eq[1872.0,A]
n0
C989	#dcdt_disc_eq[1872.0,B]
n0
C990	#dcdt_disc_eq[1872.0,C]
n0
C991	#dcdt_disc_eq[1883.163674,A]
n0
C992	#dcdt_disc_eq[1883.163674,B]
n0
C993	#dcdt_disc_eq[1883.163674,C]
n0
C994	#dcdt_disc_eq[1918.436326,A]
n0
C995	#dcdt_disc_eq[1918.436326,B]
n0
C996	#dcdt_disc_eq[1918.436326,C]
n0
C997	#dcdt_disc_eq[1944.0,A]
n0
C998	#dcdt_disc_eq[1944.0,B]
n0
C999	#dcdt_disc_eq[1944.0,C]
n0
C1000	#dcdt_disc_eq[1955.163674,A]
n0
C1001	#dcdt_disc_eq[1955.163674,B]
n0
C1002	#dcdt_disc_eq[1955.163674,C]
n0
C1003	#dcdt_disc_eq[1990.436326,A]
n0
C1004	#dcdt_disc_eq[1990.436326,B]
n0
C1005	#dcdt_disc_eq[1990.436326,C]
n0
C1006	#dcdt_disc_eq[2016.0,A]
n0
C1007	#dcdt_disc_eq[2016.0,B]
n0
C1008	#dcdt_disc_eq[2016.0,C]
n0
C1009	#dcdt_disc_eq[2027.163674,A]
n0
C1010	#dcdt_disc_eq[2027.163674,B]
n0
C1011	#dcdt_disc_eq[2027.163674,C]
n0
C1012	#dcdt_disc_eq[2062.436326,A]
n0
C1013	#dcdt_disc_eq[2062.436326,B]
n0
C1014	#dcdt_disc_eq[2062.436326,C]
n0
C1015	#dcdt_disc_eq[2088.0,A]
n0
C1016	#dcdt_disc_eq[2088.0,B]
n0
C1017	#dcdt_disc_eq[2088.0,C]
n0
C1018	#dcdt_disc_eq[2099.163674,A]
n0
C1019	#dcdt_disc_eq[2099.163674,B]
n0
C1020	#dcdt_disc_eq[2099.163674,C]
n0
C1021	#dcdt_disc_eq[2134.436326,A]
n0
C1022	#dcdt_disc_eq[2134.436326,B]
n0
C1023	#dcdt_disc_eq[2134.436326,C]
n0
C1024	#dcdt_disc_eq[2160.0,A]
n0
C1025	#dcdt_disc_eq[2160.0,B]
n0
C1026	#dcdt_disc_eq[2160.0,C]
n0
C1027	#dcdt_disc_eq[2171.163674,A]
n0
C1028	#dcdt_disc_eq[2171.163674,B]
n0
C1029	#dcdt_disc_eq[2171.163674,C]
n0
C1030	#dcdt_disc_eq[2206.436326,A]
n0
C1031	#dcdt_disc_eq[2206.436326,B]
n0
C1032	#dcdt_disc_eq[2206.436326,C]
n0
C1033	#dcdt_disc_eq[2232.0,A]
n0
C1034	#dcdt_disc_eq[2232.0,B]
n0
C1035	#dcdt_disc_eq[2232.0,C]
n0
C1036	#dcdt_disc_eq[2243.163674,A]
n0
C1037	#dcdt_disc_eq[2243.163674,B]
n0
C1038	#dcdt_disc_eq[2243.163674,C]
n0
C1039	#dcdt_disc_eq[2278.436326,A]
n0
C1040	#dcdt_disc_eq[2278.436326,B]
n0
C1041	#dcdt_disc_eq[2278.436326,C]
n0
C1042	#dcdt_disc_eq[2304.0,A]
n0
C1043	#dcdt_disc_eq[2304.0,B]
n0
C1044	#dcdt_disc_eq[2304.0,C]
n0
C1045	#dcdt_disc_eq[2315.163674,A]
n0
C1046	#dcdt_disc_eq[2315.163674,B]
n0
C1047	#dcdt_disc_eq[2315.163674,C]
n0
C1048	#dcdt_disc_eq[2350.436326,A]
n0
C1049	#dcdt_disc_eq[2350.436326,B]
n0
C1050	#dcdt_disc_eq[2350.436326,C]
n0
C1051	#dcdt_disc_eq[2376.0,A]
n0
C1052	#dcdt_disc_eq[2376.0,B]
n0
C1053	#dcdt_disc_eq[2376.0,C]
n0
C1054	#dcdt_disc_eq[2387.163674,A]
n0
C1055	#dcdt_disc_eq[2387.163674,B]
n0
C1056	#dcdt_disc_eq[2387.163674,C]
n0
C1057	#dcdt_disc_eq[2422.436326,A]
n0
C1058	#dcdt_disc_eq[2422.436326,B]
n0
C1059	#dcdt_disc_eq[2422.436326,C]
n0
C1060	#dcdt_disc_eq[2448.0,A]
n0
C1061	#dcdt_disc_eq[2448.0,B]
n0
C1062	#dcdt_disc_eq[2448.0,C]
n0
C1063	#dcdt_disc_eq[2459.163674,A]
n0
C1064	#dcdt_disc_eq[2459.163674,B]
n0
C1065	#dcdt_disc_eq[2459.163674,C]
n0
C1066	#dcdt_disc_eq[2494.436326,A]
n0
C1067	#dcdt_disc_eq[2494.436326,B]
n0
C1068	#dcdt_disc_eq[2494.436326,C]
n0
C1069	#dcdt_disc_eq[2520.0,A]
n0
C1070	#dcdt_disc_eq[2520.0,B]
n0
C1071	#dcdt_disc_eq[2520.0,C]
n0
C1072	#dcdt_disc_eq[2531.163674,A]
n0
C1073	#dcdt_disc_eq[2531.163674,B]
n0
C1074	#dcdt_disc_eq[2531.163674,C]
n0
C1075	#dcdt_disc_eq[2566.436326,A]
n0
C1076	#dcdt_disc_eq[2566.436326,B]
n0
C1077	#dcdt_disc_eq[2566.436326,C]
n0
C1078	#dcdt_disc_eq[2592.0,A]
n0
C1079	#dcdt_disc_eq[2592.0,B]
n0
C1080	#dcdt_disc_eq[2592.0,C]
n0
C1081	#dcdt_disc_eq[2603.163674,A]
n0
C1082	#dcdt_disc_eq[2603.163674,B]
n0
C1083	#dcdt_disc_eq[2603.163674,C]
n0
C1084	#dcdt_disc_eq[2638.436326,A]
n0
C1085	#dcdt_disc_eq[2638.436326,B]
n0
C1086	#dcdt_disc_eq[2638.436326,C]
n0
C1087	#dcdt_disc_eq[2664.0,A]
n0
C1088	#dcdt_disc_eq[2664.0,B]
n0
C1089	#dcdt_disc_eq[2664.0,C]
n0
C1090	#dcdt_disc_eq[2675.163674,A]
n0
C1091	#dcdt_disc_eq[2675.163674,B]
n0
C1092	#dcdt_disc_eq[2675.163674,C]
n0
C1093	#dcdt_disc_eq[2710.436326,A]
n0
C1094	#dcdt_disc_eq[2710.436326,B]
n0
C1095	#dcdt_disc_eq[2710.436326,C]
n0
C1096	#dcdt_disc_eq[2736.0,A]
n0
C1097	#dcdt_disc_eq[2736.0,B]
n0
C1098	#dcdt_disc_eq[2736.0,C]
n0
C1099	#dcdt_disc_eq[2747.163674,A]
n0
C1100	#dcdt_disc_eq[2747.163674,B]
n0
C1101	#dcdt_disc_eq[2747.163674,C]
n0
C1102	#dcdt_disc_eq[2782.436326,A]
n0
C1103	#dcdt_disc_eq[2782.436326,B]
n0
C1104	#dcdt_disc_eq[2782.436326,C]
n0
C1105	#dcdt_disc_eq[2808.0,A]
n0
C1106	#dcdt_disc_eq[2808.0,B]
n0
C1107	#dcdt_disc_eq[2808.0,C]
n0
C1108	#dcdt_disc_eq[2819.163674,A]
n0
C1109	#dcdt_disc_eq[2819.163674,B]
n0
C1110	#dcdt_disc_eq[2819.163674,C]
n0
C1111	#dcdt_disc_eq[2854.436326,A]
n0
C1112	#dcdt_disc_eq[2854.436326,B]
n0
C1113	#dcdt_disc_eq[2854.436326,C]
n0
C1114	#dcdt_disc_eq[2880.0,A]
n0
C1115	#dcdt_disc_eq[2880.0,B]
n0
C1116	#dcdt_disc_eq[2880.0,C]
n0
C1117	#dcdt_disc_eq[2891.163674,A]
n0
C1118	#dcdt_disc_eq[2891.163674,B]
n0
C1119	#dcdt_disc_eq[2891.163674,C]
n0
C1120	#dcdt_disc_eq[2926.436326,A]
n0
C1121	#dcdt_disc_eq[2926.436326,B]
n0
C1122	#dcdt_disc_eq[2926.436326,C]
n0
C1123	#dcdt_disc_eq[2952.0,A]
n0
C1124	#dcdt_disc_eq[2952.0,B]
n0
C1125	#dcdt_disc_eq[2952.0,C]
n0
C1126	#dcdt_disc_eq[2963.163674,A]
n0
C1127	#dcdt_disc_eq[2963.163674,B]
n0
C1128	#dcdt_disc_eq[2963.163674,C]
n0
C1129	#dcdt_disc_eq[2998.436326,A]
n0
C1130	#dcdt_disc_eq[2998.436326,B]
n0
C1131	#dcdt_disc_eq[2998.436326,C]
n0
C1132	#dcdt_disc_eq[3024.0,A]
n0
C1133	#dcdt_disc_eq[3024.0,B]
n0
C1134	#dcdt_disc_eq[3024.0,C]
n0
C1135	#dcdt_disc_eq[3035.163674,A]
n0
C1136	#dcdt_disc_eq[3035.163674,B]
n0
C1137	#dcdt_disc_eq[3035.163674,C]
n0
C1138	#dcdt_disc_eq[3070.436326,A]
n0
C1139	#dcdt_disc_eq[3070.436326,B]
n0
C1140	#dcdt_disc_eq[3070.436326,C]
n0
C1141	#dcdt_disc_eq[3096.0,A]
n0
C1142	#dcdt_disc_eq[3096.0,B]
n0
C1143	#dcdt_disc_eq[3096.0,C]
n0
C1144	#dcdt_disc_eq[3107.163674,A]
n0
C1145	#dcdt_disc_eq[3107.163674,B]
n0
C1146	#dcdt_disc_eq[3107.163674,C]
n0
C1147	#dcdt_disc_eq[3142.436326,A]
n0
C1148	#dcdt_disc_eq[3142.436326,B]
n0
C1149	#dcdt_disc_eq[3142.436326,C]
n0
C1150	#dcdt_disc_eq[3168.0,A]
n0
C1151	#dcdt_disc_eq[3168.0,B]
n0
C1152	#dcdt_disc_eq[3168.0,C]
n0
C1153	#dcdt_disc_eq[3179.163674,A]
n0
C1154	#dcdt_disc_eq[3179.163674,B]
n0
C1155	#dcdt_disc_eq[3179.163674,C]
n0
C1156	#dcdt_disc_eq[3214.436326,A]
n0
C1157	#dcdt_disc_eq[3214.436326,B]
n0
C1158	#dcdt_disc_eq[3214.436326,C]
n0
C1159	#dcdt_disc_eq[3240.0,A]
n0
C1160	#dcdt_disc_eq[3240.0,B]
n0
C1161	#dcdt_disc_eq[3240.0,C]
n0
C1162	#dcdt_disc_eq[3251.163674,A]
n0
C1163	#dcdt_disc_eq[3251.163674,B]
n0
C1164	#dcdt_disc_eq[3251.163674,C]
n0
C1165	#dcdt_disc_eq[3286.436326,A]
n0
C1166	#dcdt_disc_eq[3286.436326,B]
n0
C1167	#dcdt_disc_eq[3286.436326,C]
n0
C1168	#dcdt_disc_eq[3312.0,A]
n0
C1169	#dcdt_disc_eq[3312.0,B]
n0
C1170	#dcdt_disc_eq[3312.0,C]
n0
C1171	#dcdt_disc_eq[3323.163674,A]
n0
C1172	#dcdt_disc_eq[3323.163674,B]
n0
C1173	#dcdt_disc_eq[3323.163674,C]
n0
C1174	#dcdt_disc_eq[3358.436326,A]
n0
C1175	#dcdt_disc_eq[3358.436326,B]
n0
C1176	#dcdt_disc_eq[3358.436326,C]
n0
C1177	#dcdt_disc_eq[3384.0,A]
n0
C1178	#dcdt_disc_eq[3384.0,B]
n0
C1179	#dcdt_disc_eq[3384.0,C]
n0
C1180	#dcdt_disc_eq[3395.163674,A]
n0
C1181	#dcdt_disc_eq[3395.163674,B]
n0
C1182	#dcdt_disc_eq[3395.163674,C]
n0
C1183	#dcdt_disc_eq[3430.436326,A]
n0
C1184	#dcdt_disc_eq[3430.436326,B]
n0
C1185	#dcdt_disc_eq[3430.436326,C]
n0
C1186	#dcdt_disc_eq[3456.0,A]
n0
C1187	#dcdt_disc_eq[3456.0,B]
n0
C1188	#dcdt_disc_eq[3456.0,C]
n0
C1189	#dcdt_disc_eq[3467.163674,A]
n0
C1190	#dcdt_disc_eq[3467.163674,B]
n0
C1191	#dcdt_disc_eq[3467.163674,C]
n0
C1192	#dcdt_disc_eq[3502.436326,A]
n0
C1193	#dcdt_disc_eq[3502.436326,B]
n0
C1194	#dcdt_disc_eq[3502.436326,C]
n0
C1195	#dcdt_disc_eq[3528.0,A]
n0
C1196	#dcdt_disc_eq[3528.0,B]
n0
C1197	#dcdt_disc_eq[3528.0,C]
n0
C1198	#dcdt_disc_eq[3539.163674,A]
n0
C1199	#dcdt_disc_eq[3539.163674,B]
n0
C1200	#dcdt_disc_eq[3539.163674,C]
n0
C1201	#dcdt_disc_eq[3574.436326,A]
n0
C1202	#dcdt_disc_eq[3574.436326,B]
n0
C1203	#dcdt_disc_eq[3574.436326,C]
n0
C1204	#dcdt_disc_eq[3600,A]
n0
C1205	#dcdt_disc_eq[3600,B]
n0
C1206	#dcdt_disc_eq[3600,C]
n0
O0 1	#obj
n0
x1	# initial guess
302 330	#T
r	#1207 ranges (rhs's)
4 0	#reaction_rate[11.163674,AtoB]
4 0	#reaction_rate[11.163674,BtoC]
4 0	#reaction_rate[46.436326,AtoB]
4 0	#reaction_rate[46.436326,BtoC]
4 0	#reaction_rate[72.0,AtoB]
4 0	#reaction_rate[72.0,BtoC]
4 0	#reaction_rate[83.163674,AtoB]
4 0	#reaction_rate[83.163674,BtoC]
4 0	#reaction_rate[118.436326,AtoB]
4 0	#reaction_rate[118.436326,BtoC]
4 0	#reaction_rate[144.0,AtoB]
4 0	#reaction_rate[144.0,BtoC]
4 0	#reaction_rate[155.163674,AtoB]
4 0	#reaction_rate[155.163674,BtoC]
4 0	#reaction_rate[190.436326,AtoB]
4 0	#reaction_rate[190.436326,BtoC]
4 0	#reaction_rate[216.0,AtoB]
4 0	#reaction_rate[216.0,BtoC]
4 0	#reaction_rate[227.163674,AtoB]
4 0	#reaction_rate[227.163674,BtoC]
4 0	#reaction_rate[262.436326,AtoB]
4 0	#reaction_rate[262.436326,BtoC]
4 0	#reaction_rate[288.0,AtoB]
4 0	#reaction_rate[288.0,BtoC]
4 0	#reaction_rate[299.163674,AtoB]
4 0	#reaction_rate[299.163674,BtoC]
4 0	#reaction_rate[334.436326,AtoB]
4 0	#reaction_rate[334.436326,BtoC]
4 0	#reaction_rate[360.0,AtoB]
4 0	#reaction_rate[360.0,BtoC]
4 0	#reaction_rate[371.163674,AtoB]
4 0	#reaction_rate[371.163674,BtoC]
4 0	#reaction_rate[406.436326,AtoB]
4 0	#reaction_rate[406.436326,BtoC]
4 0	#reaction_rate[432.0,AtoB]
4 0	#reaction_rate[432.0,BtoC]
4 0	#reaction_rate[443.163674,AtoB]
4 0	#reaction_rate[443.163674,BtoC]
4 0	#reaction_rate[478.436326,AtoB]
4 0	#reaction_rate[478.436326,BtoC]
4 0	#reaction_rate[504.0,AtoB]
4 0	#reaction_rate[504.0,BtoC]
4 0	#reaction_rate[515.163674,AtoB]
4 0	#reaction_rate[515.163674,BtoC]
4 0	#reaction_rate[550.436326,AtoB]
4 0	#reaction_rate[550.436326,BtoC]
4 0	#reaction_rate[576.0,AtoB]
4 0	#reaction_rate[576.0,BtoC]
4 0	#reaction_rate[587.163674,AtoB]
4 0	#reaction_rate[587.163674,BtoC]
4 0	#reaction_rate[622.436326,AtoB]
4 0	#reaction_rate[622.436326,BtoC]
4 0	#reaction_rate[648.0,AtoB]
4 0	#reaction_rate[648.0,BtoC]
4 0	#reaction_rate[659.163674,AtoB]
4 0	#reaction_rate[659.163674,BtoC]
4 0	#reaction_rate[694.436326,AtoB]
4 0	#reaction_rate[694.436326,BtoC]
4 0	#reaction_rate[720.0,AtoB]
4 0	#reaction_rate[720.0,BtoC]
4 0	#reaction_rate[731.163674,AtoB]
4 0	#reaction_rate[731.163674,BtoC]
4 0	#reaction_rate[766.436326,AtoB]
4 0	#reaction_rate[766.436326,BtoC]
4 0	#reaction_rate[792.0,AtoB]
4 0	#reaction_rate[792.0,BtoC]
4 0	#reaction_rate[803.163674,AtoB]
4 0	#reaction_rate[803.163674,BtoC]
4 0	#reaction_rate[838.436326,AtoB]
4 0	#reaction_rate[838.436326,BtoC]
4 0	#reaction_rate[864.0,AtoB]
4 0	#reaction_rate[864.0,BtoC]
4 0	#reaction_rate[875.163674,AtoB]
4 0	#reaction_rate[875.163674,BtoC]
4 0	#reaction_rate[910.436326,AtoB]
4 0	#reaction_rate[910.436326,BtoC]
4 0	#reaction_rate[936.0,AtoB]
4 0	#reaction_rate[936.0,BtoC]
4 0	#reaction_rate[947.163674,AtoB]
4 0	#reaction_rate[947.163674,BtoC]
4 0	#reaction_rate[982.436326,AtoB]
4 0	#reaction_rate[982.436326,BtoC]
4 0	#reaction_rate[1008.0,AtoB]
4 0	#reaction_rate[1008.0,BtoC]
4 0	#reaction_rate[1019.163674,AtoB]
4 0	#reaction_rate[1019.163674,BtoC]
4 0	#reaction_rate[1054.436326,AtoB]
4 0	#reaction_rate[1054.436326,BtoC]
4 0	#reaction_rate[1080.0,AtoB]
4 0	#reaction_rate[1080.0,BtoC]
4 0	#reaction_rate[1091.163674,AtoB]
4 0	#reaction_rate[1091.163674,BtoC]
4 0	#reaction_rate[1126.436326,AtoB]
4 0	#reaction_rate[1126.436326,BtoC]
4 0	#reaction_rate[1152.0,AtoB]
4 0	#reaction_rate[1152.0,BtoC]
4 0	#reaction_rate[1163.163674,AtoB]
4 0	#reaction_rate[1163.163674,BtoC]
4 0	#reaction_rate[1198.436326,AtoB]
4 0	#reaction_rate[1198.436326,BtoC]
4 0	#reaction_rate[1224.0,AtoB]
4 0	#reaction_rate[1224.0,BtoC]
4 0	#reaction_rate[1235.163674,AtoB]
4 0	#reaction_rate[1235.163674,BtoC]
4 0	#reaction_rate[1270.436326,AtoB]
4 0	#reaction_rate[1270.436326,BtoC]
4 0	#reaction_rate[1296.0,AtoB]
4 0	#reaction_rate[1296.0,BtoC]
4 0	#reaction_rate[1307.163674,AtoB]
4 0	#reaction_rate[1307.163674,BtoC]
4 0	#reaction_rate[1342.436326,AtoB]
4 0	#reaction_rate[1342.436326,BtoC]
4 0	#reaction_rate[1368.0,AtoB]
4 0	#reaction_rate[1368.0,BtoC]
4 0	#reaction_rate[1379.163674,AtoB]
4 0	#reaction_rate[1379.163674,BtoC]
4 0	#reaction_rate[1414.436326,AtoB]
4 0	#reaction_rate[1414.436326,BtoC]
4 0	#reaction_rate[1440.0,AtoB]
4 0	#reaction_rate[1440.0,BtoC]
4 0	#reaction_rate[1451.163674,AtoB]
4 0	#reaction_rate[1451.163674,BtoC]
4 0	#reaction_rate[1486.436326,AtoB]
4 0	#reaction_rate[1486.436326,BtoC]
4 0	#reaction_rate[1512.0,AtoB]
4 0	#reaction_rate[1512.0,BtoC]
4 0	#reaction_rate[1523.163674,AtoB]
4 0	#reaction_rate[1523.163674,BtoC]
4 0	#reaction_rate[1558.436326,AtoB]
4 0	#reaction_rate[1558.436326,BtoC]
4 0	#reaction_rate[1584.0,AtoB]
4 0	#reaction_rate[1584.0,BtoC]
4 0	#reaction_rate[1595.163674,AtoB]
4 0	#reaction_rate[1595.163674,BtoC]
4 0	#reaction_rate[1630.436326,AtoB]
4 0	#reaction_rate[1630.436326,BtoC]
4 0	#reaction_rate[1656.0,AtoB]
4 0	#reaction_rate[1656.0,BtoC]
4 0	#reaction_rate[1667.163674,AtoB]
4 0	#reaction_rate[1667.163674,BtoC]
4 0	#reaction_rate[1702.436326,AtoB]
4 0	#reaction_rate[1702.436326,BtoC]
4 0	#reaction_rate[1728.0,AtoB]
4 0	#reaction_rate[1728.0,BtoC]
4 0	#reaction_rate[1739.163674,AtoB]
4 0	#reaction_rate[1739.163674,BtoC]
4 0	#reaction_rate[1774.436326,AtoB]
4 0	#reaction_rate[1774.436326,BtoC]
4 0	#reaction_rate[1800.0,AtoB]
4 0	#reaction_rate[1800.0,BtoC]
4 0	#reaction_rate[1811.163674,AtoB]
4 0	#reaction_rate[1811.163674,BtoC]
4 0	#reaction_rate[1846.436326,AtoB]
4 0	#reaction_rate[1846.436326,BtoC]
4 0	#reaction_rate[1872.0,AtoB]
4 0	#reaction_rate[1872.0,BtoC]
4 0	#reaction_rate[1883.163674,AtoB]
4 0	#reaction_rate[1883.163674,BtoC]
4 0	#reaction_rate[1918.436326,AtoB]
4 0	#reaction_rate[1918.436326,BtoC]
4 0	#reaction_rate[1944.0,AtoB]
4 0	#reaction_rate[1944.0,BtoC]
4 0	#reaction_rate[1955.163674,AtoB]
4 0	#reaction_rate[1955.163674,BtoC]
4 0	#reaction_rate[1990.436326,AtoB]
4 0	#reaction_rate[1990.436326,BtoC]
4 0	#reaction_rate[2016.0,AtoB]
4 0	#reaction_rate[2016.0,BtoC]
4 0	#reaction_rate[2027.163674,AtoB]
4 0	#reaction_rate[2027.163674,BtoC]
4 0	#reaction_rate[2062.436326,AtoB]
4 0	#reaction_rate[2062.436326,BtoC]
4 0	#reaction_rate[2088.0,AtoB]
4 0	#reaction_rate[2088.0,BtoC]
4 0	#reaction_rate[2099.163674,AtoB]
4 0	#reaction_rate[2099.163674,BtoC]
4 0	#reaction_rate[2134.436326,AtoB]
4 0	#reaction_rate[2134.436326,BtoC]
4 0	#reaction_rate[2160.0,AtoB]
4 0	#reaction_rate[2160.0,BtoC]
4 0	#reaction_rate[2171.163674,AtoB]
4 0	#reaction_rate[2171.163674,BtoC]
4 0	#reaction_rate[2206.436326,AtoB]
4 0	#reaction_rate[2206.436326,BtoC]
4 0	#reaction_rate[2232.0,AtoB]
4 0	#reaction_rate[2232.0,BtoC]
4 0	#reaction_rate[2243.163674,AtoB]
4 0	#reaction_rate[2243.163674,BtoC]
4 0	#reaction_rate[2278.436326,AtoB]
4 0	#reaction_rate[2278.436326,BtoC]
4 0	#reaction_rate[2304.0,AtoB]
4 0	#reaction_rate[2304.0,BtoC]
4 0	#reaction_rate[2315.163674,AtoB]
4 0	#reaction_rate[2315.163674,BtoC]
4 0	#reaction_rate[2350.436326,AtoB]
4 0	#reaction_rate[2350.436326,BtoC]
4 0	#reaction_rate[2376.0,AtoB]
4 0	#reaction_rate[2376.0,BtoC]
4 0	#reaction_rate[2387.163674,AtoB]
4 0	#reaction_rate[2387.163674,BtoC]
4 0	#reaction_rate[2422.436326,AtoB]
4 0	#reaction_rate[2422.436326,BtoC]
4 0	#reaction_rate[2448.0,AtoB]
4 0	#reaction_rate[2448.0,BtoC]
4 0	#reaction_rate[2459.163674,AtoB]
4 0	#reaction_rate[2459.163674,BtoC]
4 0	#reaction_rate[2494.436326,AtoB]
4 0	#reaction_rate[2494.436326,BtoC]
4 0	#reaction_rate[2520.0,AtoB]
4 0	#reaction_rate[2520.0,BtoC]
4 0	#reaction_rate[2531.163674,AtoB]
4 0	#reaction_rate[2531.163674,BtoC]
4 0	#reaction_rate[2566.436326,AtoB]
4 0	#reaction_rate[2566.436326,BtoC]
4 0	#reaction_rate[2592.0,AtoB]
4 0	#reaction_rate[2592.0,BtoC]
4 0	#reaction_rate[2603.163674,AtoB]
4 0	#reaction_rate[2603.163674,BtoC]
4 0	#reaction_rate[2638.436326,AtoB]
4 0	#reaction_rate[2638.436326,BtoC]
4 0	#reaction_rate[2664.0,AtoB]
4 0	#reaction_rate[2664.0,BtoC]
4 0	#reaction_rate[2675.163674,AtoB]
4 0	#reaction_rate[2675.163674,BtoC]
4 0	#reaction_rate[2710.436326,AtoB]
4 0	#reaction_rate[2710.436326,BtoC]
4 0	#reaction_rate[2736.0,AtoB]
4 0	#reaction_rate[2736.0,BtoC]
4 0	#reaction_rate[2747.163674,AtoB]
4 0	#reaction_rate[2747.163674,BtoC]
4 0	#reaction_rate[2782.436326,AtoB]
4 0	#reaction_rate[2782.436326,BtoC]
4 0	#reaction_rate[2808.0,AtoB]
4 0	#reaction_rate[2808.0,BtoC]
4 0	#reaction_rate[2819.163674,AtoB]
4 0	#reaction_rate[2819.163674,BtoC]
4 0	#reaction_rate[2854.436326,AtoB]
4 0	#reaction_rate[2854.436326,BtoC]
4 0	#reaction_rate[2880.0,AtoB]
4 0	#reaction_rate[2880.0,BtoC]
4 0	#reaction_rate[2891.163674,AtoB]
4 0	#reaction_rate[2891.163674,BtoC]
4 0	#reaction_rate[2926.436326,AtoB]
4 0	#reaction_rate[2926.436326,BtoC]
4 0	#reaction_rate[2952.0,AtoB]
4 0	#reaction_rate[2952.0,BtoC]
4 0	#reaction_rate[2963.163674,AtoB]
4 0	#reaction_rate[2963.163674,BtoC]
4 0	#reaction_rate[2998.436326,AtoB]
4 0	#reaction_rate[2998.436326,BtoC]
4 0	#reaction_rate[3024.0,AtoB]
4 0	#reaction_rate[3024.0,BtoC]
4 0	#reaction_rate[3035.163674,AtoB]
4 0	#reaction_rate[3035.163674,BtoC]
4 0	#reaction_rate[3070.436326,AtoB]
4 0	#reaction_rate[3070.436326,BtoC]
4 0	#reaction_rate[3096.0,AtoB]
4 0	#reaction_rate[3096.0,BtoC]
4 0	#reaction_rate[3107.163674,AtoB]
4 0	#reaction_rate[3107.163674,BtoC]
4 0	#reaction_rate[3142.436326,AtoB]
4 0	#reaction_rate[3142.436326,BtoC]
4 0	#reaction_rate[3168.0,AtoB]
4 0	#reaction_rate[3168.0,BtoC]
4 0	#reaction_rate[3179.163674,AtoB]
4 0	#reaction_rate[3179.163674,BtoC]
4 0	#reaction_rate[3214.436326,AtoB]
4 0	#reaction_rate[3214.436326,BtoC]
4 0	#reaction_rate[3240.0,AtoB]
4 0	#reaction_rate[3240.0,BtoC]
4 0	#reaction_rate[3251.163674,AtoB]
4 0	#reaction_rate[3251.163674,BtoC]
4 0	#reaction_rate[3286.436326,AtoB]
4 0	#reaction_rate[3286.436326,BtoC]
4 0	#reaction_rate[3312.0,AtoB]
4 0	#reaction_rate[3312.0,BtoC]
4 0	#reaction_rate[3323.163674,AtoB]
4 0	#reaction_rate[3323.163674,BtoC]
4 0	#reaction_rate[3358.436326,AtoB]
4 0	#reaction_rate[3358.436326,BtoC]
4 0	#reaction_rate[3384.0,AtoB]
4 0	#reaction_rate[3384.0,BtoC]
4 0	#reaction_rate[3395.163674,AtoB]
4 0	#reaction_rate[3395.163674,BtoC]
4 0	#reaction_rate[3430.436326,AtoB]
4 0	#reaction_rate[3430.436326,BtoC]
4 0	#reaction_rate[3456.0,AtoB]
4 0	#reaction_rate[3456.0,BtoC]
4 0	#reaction_rate[3467.163674,AtoB]
4 0	#reaction_rate[3467.163674,BtoC]
4 0	#reaction_rate[3502.436326,AtoB]
4 0	#reaction_rate[3502.436326,BtoC]
4 0	#reaction_rate[3528.0,AtoB]
4 0	#reaction_rate[3528.0,BtoC]
4 0	#reaction_rate[3539.163674,AtoB]
4 0	#reaction_rate[3539.163674,BtoC]
4 0	#reaction_rate[3574.436326,AtoB]
4 0	#reaction_rate[3574.436326,BtoC]
4 0	#reaction_rate[3600,AtoB]
4 0	#reaction_rate[3600,BtoC]
4 0.0	#compute_k[1]
4 0.0	#compute_k[2]
4 0	#reaction_rate[0,AtoB]
4 0	#reaction_rate[0,BtoC]
4 0	#stoichiometry[0,A]
4 0	#stoichiometry[0,B]
4 0	#stoichiometry[0,C]
4 0	#stoichiometry[11.163674,A]
4 0	#stoichiometry[11.163674,B]
4 0	#stoichiometry[11.163674,C]
4 0	#stoichiometry[46.436326,A]
4 0	#stoichiometry[46.436326,B]
4 0	#stoichiometry[46.436326,C]
4 0	#stoichiometry[72.0,A]
4 0	#stoichiometry[72.0,B]
4 0	#stoichiometry[72.0,C]
4 0	#stoichiometry[83.163674,A]
4 0	#stoichiometry[83.163674,B]
4 0	#stoichiometry[83.163674,C]
4 0	#stoichiometry[118.436326,A]
4 0	#stoichiometry[118.436326,B]
4 0	#stoichiometry[118.436326,C]
4 0	#stoichiometry[144.0,A]
4 0	#stoichiometry[144.0,B]
4 0	#stoichiometry[144.0,C]
4 0	#stoichiometry[155.163674,A]
4 0	#stoichiometry[155.163674,B]
4 0	#stoichiometry[155.163674,C]
4 0	#stoichiometry[190.436326,A]
4 0	#stoichiometry[190.436326,B]
4 0	#stoichiometry[190.436326,C]
4 0	#stoichiometry[216.0,A]
4 0	#stoichiometry[216.0,B]
4 0	#stoichiometry[216.0,C]
4 0	#stoichiometry[227.163674,A]
4 0	#stoichiometry[227.163674,B]
4 0	#stoichiometry[227.163674,C]
4 0	#stoichiometry[262.436326,A]
4 0	#stoichiometry[262.436326,B]
4 0	#stoichiometry[262.436326,C]
4 0	#stoichiometry[288.0,A]
4 0	#stoichiometry[288.0,B]
4 0	#stoichiometry[288.0,C]
4 0	#stoichiometry[299.163674,A]
4 0	#stoichiometry[299.163674,B]
4 0	#stoichiometry[299.163674,C]
4 0	#stoichiometry[334.436326,A]
4 0	#stoichiometry[334.436326,B]
4 0	#stoichiometry[334.436326,C]
4 0	#stoichiometry[360.0,A]
4 0	#stoichiometry[360.0,B]
4 0	#stoichiometry[360.0,C]
4 0	#stoichiometry[371.163674,A]
4 0	#stoichiometry[371.163674,B]
4 0	#stoichiometry[371.163674,C]
4 0	#stoichiometry[406.436326,A]
4 0	#stoichiometry[406.436326,B]
4 0	#stoichiometry[406.436326,C]
4 0	#stoichiometry[432.0,A]
4 0	#stoichiometry[432.0,B]
4 0	#stoichiometry[432.0,C]
4 0	#stoichiometry[443.163674,A]
4 0	#stoichiometry[443.163674,B]
4 0	#stoichiometry[443.163674,C]
4 0	#stoichiometry[478.436326,A]
4 0	#stoichiometry[478.436326,B]
4 0	#stoichiometry[478.436326,C]
4 0	#stoichiometry[504.0,A]
4 0	#stoichiometry[504.0,B]
4 0	#stoichiometry[504.0,C]
4 0	#stoichiometry[515.163674,A]
4 0	#stoichiometry[515.163674,B]
4 0	#stoichiometry[515.163674,C]
4 0	#stoichiometry[550.436326,A]
4 0	#stoichiometry[550.436326,B]
4 0	#stoichiometry[550.436326,C]
4 0	#stoichiometry[576.0,A]
4 0	#stoichiometry[576.0,B]
4 0	#stoichiometry[576.0,C]
4 0	#stoichiometry[587.163674,A]
4 0	#stoichiometry[587.163674,B]
4 0	#stoichiometry[587.163674,C]
4 0	#stoichiometry[622.436326,A]
4 0	#stoichiometry[622.436326,B]
4 0	#stoichiometry[622.436326,C]
4 0	#stoichiometry[648.0,A]
4 0	#stoichiometry[648.0,B]
4 0	#stoichiometry[648.0,C]
4 0	#stoichiometry[659.163674,A]
4 0	#stoichiometry[659.163674,B]
4 0	#stoichiometry[659.163674,C]
4 0	#stoichiometry[694.436326,A]
4 0	#stoichiometry[694.436326,B]
4 0	#stoichiometry[694.436326,C]
4 0	#stoichiometry[720.0,A]
4 0	#stoichiometry[720.0,B]
4 0	#stoichiometry[720.0,C]
4 0	#stoichiometry[731.163674,A]
4 0	#stoichiometry[731.163674,B]
4 0	#stoichiometry[731.163674,C]
4 0	#stoichiometry[766.436326,A]
4 0	#stoichiometry[766.436326,B]
4 0	#stoichiometry[766.436326,C]
4 0	#stoichiometry[792.0,A]
4 0	#stoichiometry[792.0,B]
4 0	#stoichiometry[792.0,C]
4 0	#stoichiometry[803.163674,A]
4 0	#stoichiometry[803.163674,B]
4 0	#stoichiometry[803.163674,C]
4 0	#stoichiometry[838.436326,A]
4 0	#stoichiometry[838.436326,B]
4 0	#stoichiometry[838.436326,C]
4 0	#stoichiometry[864.0,A]
4 0	#stoichiometry[864.0,B]
4 0	#stoichiometry[864.0,C]
4 0	#stoichiometry[875.163674,A]
4 0	#stoichiometry[875.163674,B]
4 0	#stoichiometry[875.163674,C]
4 0	#stoichiometry[910.436326,A]
4 0	#stoichiometry[910.436326,B]
4 0	#stoichiometry[910.436326,C]
4 0	#stoichiometry[936.0,A]
4 0	#stoichiometry[936.0,B]
4 0	#stoichiometry[936.0,C]
4 0	#stoichiometry[947.163674,A]
4 0	#stoichiometry[947.163674,B]
4 0	#stoichiometry[947.163674,C]
4 0	#stoichiometry[982.436326,A]
4 0	#stoichiometry[982.436326,B]
4 0	#stoichiometry[982.436326,C]
4 0	#stoichiometry[1008.0,A]
4 0	#stoichiometry[1008.0,B]
4 0	#stoichiometry[1008.0,C]
4 0	#stoichiometry[1019.163674,A]
4 0	#stoichiometry[1019.163674,B]
4 0	#stoichiometry[1019.163674,C]
4 0	#stoichiometry[1054.436326,A]
4 0	#stoichiometry[1054.436326,B]
4 0	#stoichiometry[1054.436326,C]
4 0	#stoichiometry[1080.0,A]
4 0	#stoichiometry[1080.0,B]
4 0	#stoichiometry[1080.0,C]
4 0	#stoichiometry[1091.163674,A]
4 0	#stoichiometry[1091.163674,B]
4 0	#stoichiometry[1091.163674,C]
4 0	#stoichiometry[1126.436326,A]
4 0	#stoichiometry[1126.436326,B]
4 0	#stoichiometry[1126.436326,C]
4 0	#stoichiometry[1152.0,A]
4 0	#stoichiometry[1152.0,B]
4 0	#stoichiometry[1152.0,C]
4 0	#stoichiometry[1163.163674,A]
4 0	#stoichiometry[1163.163674,B]
4 0	#stoichiometry[1163.163674,C]
4 0	#stoichiometry[1198.436326,A]
4 0	#stoichiometry[1198.436326,B]
4 0	#stoichiometry[1198.436326,C]
4 0	#stoichiometry[1224.0,A]
4 0	#stoichiometry[1224.0,B]
4 0	#stoichiometry[1224.0,C]
4 0	#stoichiometry[1235.163674,A]
4 0	#stoichiometry[1235.163674,B]
4 0	#stoichiometry[1235.163674,C]
4 0	#stoichiometry[1270.436326,A]
4 0	#stoichiometry[1270.436326,B]
4 0	#stoichiometry[1270.436326,C]
4 0	#stoichiometry[1296.0,A]
4 0	#stoichiometry[1296.0,B]
4 0	#stoichiometry[1296.0,C]
4 0	#stoichiometry[1307.163674,A]
4 0	#stoichiometry[1307.163674,B]
4 0	#stoichiometry[1307.163674,C]
4 0	#stoichiometry[1342.436326,A]
4 0	#stoichiometry[1342.436326,B]
4 0	#stoichiometry[1342.436326,C]
4 0	#stoichiometry[1368.0,A]
4 0	#stoichiometry[1368.0,B]
4 0	#stoichiometry[1368.0,C]
4 0	#stoichiometry[1379.163674,A]
4 0	#stoichiometry[1379.163674,B]
4 0	#stoichiometry[1379.163674,C]
4 0	#stoichiometry[1414.436326,A]
4 0	#stoichiometry[1414.436326,B]
4 0	#stoichiometry[1414.436326,C]
4 0	#stoichiometry[1440.0,A]
4 0	#stoichiometry[1440.0,B]
4 0	#stoichiometry[1440.0,C]
4 0	#stoichiometry[1451.163674,A]
4 0	#stoichiometry[1451.163674,B]
4 0	#stoichiometry[1451.163674,C]
4 0	#stoichiometry[1486.436326,A]
4 0	#stoichiometry[1486.436326,B]
4 0	#stoichiometry[1486.436326,C]
4 0	#stoichiometry[1512.0,A]
4 0	#stoichiometry[1512.0,B]
4 0	#stoichiometry[1512.0,C]
4 0	#stoichiometry[1523.163674,A]
4 0	#stoichiometry[1523.163674,B]
4 0	#stoichiometry[1523.163674,C]
4 0	#stoichiometry[1558.436326,A]
4 0	#stoichiometry[1558.436326,B]
4 0	#stoichiometry[1558.436326,C]
4 0	#stoichiometry[1584.0,A]
4 0	#stoichiometry[1584.0,B]
4 0	#stoichiometry[1584.0,C]
4 0	#stoichiometry[1595.163674,A]
4 0	#stoichiometry[1595.163674,B]
4 0	#stoichiometry[1595.163674,C]
4 0	#stoichiometry[1630.436326,A]
4 0	#stoichiometry[1630.436326,B]
4 0	#stoichiometry[1630.436326,C]
4 0	#stoichiometry[1656.0,A]
4 0	#stoichiometry[1656.0,B]
4 0	#stoichiometry[1656.0,C]
4 0	#stoichiometry[1667.163674,A]
4 0	#stoichiometry[1667.163674,B]
4 0	#stoichiometry[1667.163674,C]
4 0	#stoichiometry[1702.436326,A]
4 0	#stoichiometry[1702.436326,B]
4 0	#stoichiometry[1702.436326,C]
4 0	#stoichiometry[1728.0,A]
4 0	#stoichiometry[1728.0,B]
4 0	#stoichiometry[1728.0,C]
4 0	#stoichiometry[1739.163674,A]
4 0	#stoichiometry[1739.163674,B]
4 0	#stoichiometry[1739.163674,C]
4 0	#stoichiometry[1774.436326,A]
4 0	#stoichiometry[1774.436326,B]
4 0	#stoichiometry[1774.436326,C]
4 0	#stoichiometry[1800.0,A]
4 0	#stoichiometry[1800.0,B]
4 0	#stoichiometry[1800.0,C]
4 0	#stoichiometry[1811.163674,A]
4 0	#stoichiometry[1811.163674,B]
4 0	#stoichiometry[1811.163674,C]
4 0	#stoichiometry[1846.436326,A]
4 0	#stoichiometry[1846.436326,B]
4 0	#stoichiometry[1846.436326,C]
4 0	#stoichiometry[1872.0,A]
4 0	#stoichiometry[1872.0,B]
4 0	#stoichiometry[1872.0,C]
4 0	#stoichiometry[1883.163674,A]
4 0	#stoichiometry[1883.163674,B]
4 0	#stoichiometry[1883.163674,C]
4 0	#stoichiometry[1918.436326,A]
4 0	#stoichiometry[1918.436326,B]
4 0	#stoichiometry[1918.436326,C]
4 0	#stoichiometry[1944.0,A]
4 0	#stoichiometry[1944.0,B]
4 0	#stoichiometry[1944.0,C]
4 0	#stoichiometry[1955.163674,A]
4 0	#stoichiometry[1955.163674,B]
4 0	#stoichiometry[1955.163674,C]
4 0	#stoichiometry[1990.436326,A]
4 0	#stoichiometry[1990.436326,B]
4 0	#stoichiometry[1990.436326,C]
4 0	#stoichiometry[2016.0,A]
4 0	#stoichiometry[2016.0,B]
4 0	#stoichiometry[2016.0,C]
4 0	#stoichiometry[2027.163674,A]
4 0	#stoichiometry[2027.163674,B]
4 0	#stoichiometry[2027.163674,C]
4 0	#stoichiometry[2062.436326,A]
4 0	#stoichiometry[2062.436326,B]
4 0	#stoichiometry[2062.436326,C]
4 0	#stoichiometry[2088.0,A]
4 0	#stoichiometry[2088.0,B]
4 0	#stoichiometry[2088.0,C]
4 0	#stoichiometry[2099.163674,A]
4 0	#stoichiometry[2099.163674,B]
4 0	#stoichiometry[2099.163674,C]
4 0	#stoichiometry[2134.436326,A]
4 0	#stoichiometry[2134.436326,B]
4 0	#stoichiometry[2134.436326,C]
4 0	#stoichiometry[2160.0,A]
4 0	#stoichiometry[2160.0,B]
4 0	#stoichiometry[2160.0,C]
4 0	#stoichiometry[2171.163674,A]
4 0	#stoichiometry[2171.163674,B]
4 0	#stoichiometry[2171.163674,C]
4 0	#stoichiometry[2206.436326,A]
4 0	#stoichiometry[2206.436326,B]
4 0	#stoichiometry[2206.436326,C]
4 0	#stoichiometry[2232.0,A]
4 0	#stoichiometry[2232.0,B]
4 0	#stoichiometry[2232.0,C]
4 0	#stoichiometry[2243.163674,A]
4 0	#stoichiometry[2243.163674,B]
4 0	#stoichiometry[2243.163674,C]
4 0	#stoichiometry[2278.436326,A]
4 0	#stoichiometry[2278.436326,B]
4 0	#stoichiometry[2278.436326,C]
4 0	#stoichiometry[2304.0,A]
4 0	#stoichiometry[2304.0,B]
4 0	#stoichiometry[2304.0,C]
4 0	#stoichiometry[2315.163674,A]
4 0	#stoichiometry[2315.163674,B]
4 0	#stoichiometry[2315.163674,C]
4 0	#stoichiometry[2350.436326,A]
4 0	#stoichiometry[2350.436326,B]
4 0	#stoichiometry[2350.436326,C]
4 0	#stoichiometry[2376.0,A]
4 0	#stoichiometry[2376.0,B]
4 0	#stoichiometry[2376.0,C]
4 0	#stoichiometry[2387.163674,A]
4 0	#stoichiometry[2387.163674,B]
4 0	#stoichiometry[2387.163674,C]
4 0	#stoichiometry[2422.436326,A]
4 0	#stoichiometry[2422.436326,B]
4 0	#stoichiometry[2422.436326,C]
4 0	#stoichiometry[2448.0,A]
4 0	#stoichiometry[2448.0,B]
4 0	#stoichiometry[2448.0,C]
4 0	#stoichiometry[2459.163674,A]
4 0	#stoichiometry[2459.163674,B]
4 0	#stoichiometry[2459.163674,C]
4 0	#stoichiometry[2494.436326,A]
4 0	#stoichiometry[2494.436326,B]
4 0	#stoichiometry[2494.436326,C]
4 0	#stoichiometry[2520.0,A]
4 0	#stoichiometry[2520.0,B]
4 0	#stoichiometry[2520.0,C]
4 0	#stoichiometry[2531.163674,A]
4 0	#stoichiometry[2531.163674,B]
4 0	#stoichiometry[2531.163674,C]
4 0	#stoichiometry[2566.436326,A]
4 0	#stoichiometry[2566.436326,B]
4 0	#stoichiometry[2566.436326,C]
4 0	#stoichiometry[2592.0,A]
4 0	#stoichiometry[2592.0,B]
4 0	#stoichiometry[2592.0,C]
4 0	#stoichiometry[2603.163674,A]
4 0	#stoichiometry[2603.163674,B]
4 0	#stoichiometry[2603.163674,C]
4 0	#stoichiometry[2638.436326,A]
4 0	#stoichiometry[2638.436326,B]
4 0	#stoichiometry[2638.436326,C]
4 0	#stoichiometry[2664.0,A]
4 0	#stoichiometry[2664.0,B]
4 0	#stoichiometry[2664.0,C]
4 0	#stoichiometry[2675.163674,A]
4 0	#stoichiometry[2675.163674,B]
4 0	#stoichiometry[2675.163674,C]
4 0	#stoichiometry[2710.436326,A]
4 0	#stoichiometry[2710.436326,B]
4 0	#stoichiometry[2710.436326,C]
4 0	#stoichiometry[2736.0,A]
4 0	#stoichiometry[2736.0,B]
4 0	#stoichiometry[2736.0,C]
4 0	#stoichiometry[2747.163674,A]
4 0	#stoichiometry[2747.163674,B]
4 0	#stoichiometry[2747.163674,C]
4 0	#stoichiometry[2782.436326,A]
4 0	#stoichiometry[2782.436326,B]
4 0	#stoichiometry[2782.436326,C]
4 0	#stoichiometry[2808.0,A]
4 0	#stoichiometry[2808.0,B]
4 0	#stoichiometry[2808.0,C]
4 0	#stoichiometry[2819.163674,A]
4 0	#stoichiometry[2819.163674,B]
4 0	#stoichiometry[2819.163674,C]
4 0	#stoichiometry[2854.436326,A]
4 0	#stoichiometry[2854.436326,B]
4 0	#stoichiometry[2854.436326,C]
4 0	#stoichiometry[2880.0,A]
4 0	#stoichiometry[2880.0,B]
4 0	#stoichiometry[2880.0,C]
4 0	#stoichiometry[2891.163674,A]
4 0	#stoichiometry[2891.163674,B]
4 0	#stoichiometry[2891.163674,C]
4 0	#stoichiometry[2926.436326,A]
4 0	#stoichiometry[2926.436326,B]
4 0	#stoichiometry[2926.436326,C]
4 0	#stoichiometry[2952.0,A]
4 0	#stoichiometry[2952.0,B]
4 0	#stoichiometry[2952.0,C]
4 0	#stoichiometry[2963.163674,A]
4 0	#stoichiometry[2963.163674,B]
4 0	#stoichiometry[2963.163674,C]
4 0	#stoichiometry[2998.436326,A]
4 0	#stoichiometry[2998.436326,B]
4 0	#stoichiometry[2998.436326,C]
4 0	#stoichiometry[3024.0,A]
4 0	#stoichiometry[3024.0,B]
4 0	#stoichiometry[3024.0,C]
4 0	#stoichiometry[3035.163674,A]
4 0	#stoichiometry[3035.163674,B]
4 0	#stoichiometry[3035.163674,C]
4 0	#stoichiometry[3070.436326,A]
4 0	#stoichiometry[3070.436326,B]
4 0	#stoichiometry[3070.436326,C]
4 0	#stoichiometry[3096.0,A]
4 0	#stoichiometry[3096.0,B]
4 0	#stoichiometry[3096.0,C]
4 0	#stoichiometry[3107.163674,A]
4 0	#stoichiometry[3107.163674,B]
4 0	#stoichiometry[3107.163674,C]
4 0	#stoichiometry[3142.436326,A]
4 0	#stoichiometry[3142.436326,B]
4 0	#stoichiometry[3142.436326,C]
4 0	#stoichiometry[3168.0,A]
4 0	#stoichiometry[3168.0,B]
4 0	#stoichiometry[3168.0,C]
4 0	#stoichiometry[3179.163674,A]
4 0	#stoichiometry[3179.163674,B]
4 0	#stoichiometry[3179.163674,C]
4 0	#stoichiometry[3214.436326,A]
4 0	#stoichiometry[3214.436326,B]
4 0	#stoichiometry[3214.436326,C]
4 0	#stoichiometry[3240.0,A]
4 0	#stoichiometry[3240.0,B]
4 0	#stoichiometry[3240.0,C]
4 0	#stoichiometry[3251.163674,A]
4 0	#stoichiometry[3251.163674,B]
4 0	#stoichiometry[3251.163674,C]
4 0	#stoichiometry[3286.436326,A]
4 0	#stoichiometry[3286.436326,B]
4 0	#stoichiometry[3286.436326,C]
4 0	#stoichiometry[3312.0,A]
4 0	#stoichiometry[3312.0,B]
4 0	#stoichiometry[3312.0,C]
4 0	#stoichiometry[3323.163674,A]
4 0	#stoichiometry[3323.163674,B]
4 0	#stoichiometry[3323.163674,C]
4 0	#stoichiometry[3358.436326,A]
4 0	#stoichiometry[3358.436326,B]
4 0	#stoichiometry[3358.436326,C]
4 0	#stoichiometry[3384.0,A]
4 0	#stoichiometry[3384.0,B]
4 0	#stoichiometry[3384.0,C]
4 0	#stoichiometry[3395.163674,A]
4 0	#stoichiometry[3395.163674,B]
4 0	#stoichiometry[3395.163674,C]
4 0	#stoichiometry[3430.436326,A]
4 0	#stoichiometry[3430.436326,B]
4 0	#stoichiometry[3430.436326,C]
4 0	#stoichiometry[3456.0,A]
4 0	#stoichiometry[3456.0,B]
4 0	#stoichiometry[3456.0,C]
4 0	#stoichiometry[3467.163674,A]
4 0	#stoichiometry[3467.163674,B]
4 0	#stoichiometry[3467.163674,C]
4 0	#stoichiometry[3502.436326,A]
4 0	#stoichiometry[3502.436326,B]
4 0	#stoichiometry[3502.436326,C]
4 0	#stoichiometry[3528.0,A]
4 0	#stoichiometry[3528.0,B]
4 0	#stoichiometry[3528.0,C]
4 0	#stoichiometry[3539.163674,A]
4 0	#stoichiometry[3539.163674,B]
4 0	#stoichiometry[3539.163674,C]
4 0	#stoichiometry[3574.436326,A]
4 0	#stoichiometry[3574.436326,B]
4 0	#stoichiometry[3574.436326,C]
4 0	#stoichiometry[3600,A]
4 0	#stoichiometry[3600,B]
4 0	#stoichiometry[3600,C]
4 -0.057491495713052954	#dcdt_disc_eq[11.163674,A]
4 0.0	#dcdt_disc_eq[11.163674,B]
4 0.0	#dcdt_disc_eq[11.163674,C]
4 0.02415816237971967	#dcdt_disc_eq[46.436326,A]
4 0.0	#dcdt_disc_eq[46.436326,B]
4 0.0	#dcdt_disc_eq[46.436326,C]
4 -0.04166666666666657	#dcdt_disc_eq[72.0,A]
4 0.0	#dcdt_disc_eq[72.0,B]
4 0.0	#dcdt_disc_eq[72.0,C]
4 0	#dcdt_disc_eq[83.163674,A]
4 0	#dcdt_disc_eq[83.163674,B]
4 0	#dcdt_disc_eq[83.163674,C]
4 0	#dcdt_disc_eq[118.436326,A]
4 0	#dcdt_disc_eq[118.436326,B]
4 0	#dcdt_disc_eq[118.436326,C]
4 0	#dcdt_disc_eq[144.0,A]
4 0	#dcdt_disc_eq[144.0,B]
4 0	#dcdt_disc_eq[144.0,C]
4 0	#dcdt_disc_eq[155.163674,A]
4 0	#dcdt_disc_eq[155.163674,B]
4 0	#dcdt_disc_eq[155.163674,C]
4 0	#dcdt_disc_eq[190.436326,A]
4 0	#dcdt_disc_eq[190.436326,B]
4 0	#dcdt_disc_eq[190.436326,C]
4 0	#dcdt_disc_eq[216.0,A]
4 0	#dcdt_disc_eq[216.0,B]
4 0	#dcdt_disc_eq[216.0,C]
4 0	#dcdt_disc_eq[227.163674,A]
4 0	#dcdt_disc_eq[227.163674,B]
4 0	#dcdt_disc_eq[227.163674,C]
4 0	#dcdt_disc_eq[262.436326,A]
4 0	#dcdt_disc_eq[262.436326,B]
4 0	#dcdt_disc_eq[262.436326,C]
4 0	#dcdt_disc_eq[288.0,A]
4 0	#dcdt_disc_eq[288.0,B]
4 0	#dcdt_disc_eq[288.0,C]
4 0	#dcdt_disc_eq[299.163674,A]
4 0	#dcdt_disc_eq[299.163674,B]
4 0	#dcdt_disc_eq[299.163674,C]
4 0	#dcdt_disc_eq[334.436326,A]
4 0	#dcdt_disc_eq[334.436326,B]
4 0	#dcdt_disc_eq[334.436326,C]
4 0	#dcdt_disc_eq[360.0,A]
4 0	#dcdt_disc_eq[360.0,B]
4 0	#dcdt_disc_eq[360.0,C]
4 0	#dcdt_disc_eq[371.163674,A]
4 0	#dcdt_disc_eq[371.163674,B]
4 0	#dcdt_disc_eq[371.163674,C]
4 0	#dcdt_disc_eq[406.436326,A]
4 0	#dcdt_disc_eq[406.436326,B]
4 0	#dcdt_disc_eq[406.436326,C]
4 0	#dcdt_disc_eq[432.0,A]
4 0	#dcdt_disc_eq[432.0,B]
4 0	#dcdt_disc_eq[432.0,C]
4 0	#dcdt_disc_eq[443.163674,A]
4 0	#dcdt_disc_eq[443.163674,B]
4 0	#dcdt_disc_eq[443.163674,C]
4 0	#dcdt_disc_eq[478.436326,A]
4 0	#dcdt_disc_eq[478.436326,B]
4 0	#dcdt_disc_eq[478.436326,C]
4 0	#dcdt_disc_eq[504.0,A]
4 0	#dcdt_disc_eq[504.0,B]
4 0	#dcdt_disc_eq[504.0,C]
4 0	#dcdt_disc_eq[515.163674,A]
4 0	#dcdt_disc_eq[515.163674,B]
4 0	#dcdt_disc_eq[515.163674,C]
4 0	#dcdt_disc_eq[550.436326,A]
4 0	#dcdt_disc_eq[550.436326,B]
4 0	#dcdt_disc_eq[550.436326,C]
4 0	#dcdt_disc_eq[576.0,A]
4 0	#dcdt_disc_eq[576.0,B]
4 0	#dcdt_disc_eq[576.0,C]
4 0	#dcdt_disc_eq[587.163674,A]
4 0	#dcdt_disc_eq[587.163674,B]
4 0	#dcdt_disc_eq[587.163674,C]
4 0	#dcdt_disc_eq[622.436326,A]
4 0	#dcdt_disc_eq[622.436326,B]
4 0	#dcdt_disc_eq[622.436326,C]
4 0	#dcdt_disc_eq[648.0,A]
4 0	#dcdt_disc_eq[648.0,B]
4 0	#dcdt_disc_eq[648.0,C]
4 0	#dcdt_disc_eq[659.163674,A]
4 0	#dcdt_disc_eq[659.163674,B]
4 0	#dcdt_disc_eq[659.163674,C]
4 0	#dcdt_disc_eq[694.436326,A]
4 0	#dcdt_disc_eq[694.436326,B]
4 0	#dcdt_disc_eq[694.436326,C]
4 0	#dcdt_disc_eq[720.0,A]
4 0	#dcdt_disc_eq[720.0,B]
4 0	#dcdt_disc_eq[720.0,C]
4 0	#dcdt_disc_eq[731.163674,A]
4 0	#dcdt_disc_eq[731.163674,B]
4 0	#dcdt_disc_eq[731.163674,C]
4 0	#dcdt_disc_eq[766.436326,A]
4 0	#dcdt_disc_eq[766.436326,B]
4 0	#dcdt_disc_eq[766.436326,C]
4 0	#dcdt_disc_eq[792.0,A]
4 0	#dcdt_disc_eq[792.0,B]
4 0	#dcdt_disc_eq[792.0,C]
4 0	#dcdt_disc_eq[803.163674,A]
4 0	#dcdt_disc_eq[803.163674,B]
4 0	#dcdt_disc_eq[803.163674,C]
4 0	#dcdt_disc_eq[838.436326,A]
4 0	#dcdt_disc_eq[838.436326,B]
4 0	#dcdt_disc_eq[838.436326,C]
4 0	#dcdt_disc_eq[864.0,A]
4 0	#dcdt_disc_eq[864.0,B]
4 0	#dcdt_disc_eq[864.0,C]
4 0	#dcdt_disc_eq[875.163674,A]
4 0	#dcdt_disc_eq[875.163674,B]
4 0	#dcdt_disc_eq[875.163674,C]
4 0	#dcdt_disc_eq[910.436326,A]
4 0	#dcdt_disc_eq[910.436326,B]
4 0	#dcdt_disc_eq[910.436326,C]
4 0	#dcdt_disc_eq[936.0,A]
4 0	#dcdt_disc_eq[936.0,B]
4 0	#dcdt_disc_eq[936.0,C]
4 0	#dcdt_disc_eq[947.163674,A]
4 0	#dcdt_disc_eq[947.163674,B]
4 0	#dcdt_disc_eq[947.163674,C]
4 0	#dcdt_disc_eq[982.436326,A]
4 0	#dcdt_disc_eq[982.436326,B]
4 0	#dcdt_disc_eq[982.436326,C]
4 0	#dcdt_disc_eq[1008.0,A]
4 0	#dcdt_disc_eq[1008.0,B]
4 0	#dcdt_disc_eq[1008.0,C]
4 0	#dcdt_disc_eq[1019.163674,A]
4 0	#dcdt_disc_eq[1019.163674,B]
4 0	#dcdt_disc_eq[1019.163674,C]
4 0	#dcdt_disc_eq[1054.436326,A]
4 0	#dcdt_disc_eq[1054.436326,B]
4 0	#dcdt_disc_eq[1054.436326,C]
4 0	#dcdt_disc_eq[1080.0,A]
4 0	#dcdt_disc_eq[1080.0,B]
4 0	#dcdt_disc_eq[1080.0,C]
4 0	#dcdt_disc_eq[1091.163674,A]
4 0	#dcdt_disc_eq[1091.163674,B]
4 0	#dcdt_disc_eq[1091.163674,C]
4 0	#dcdt_disc_eq[1126.436326,A]
4 0	#dcdt_disc_eq[1126.436326,B]
4 0	#dcdt_disc_eq[1126.436326,C]
4 0	#dcdt_disc_eq[1152.0,A]
4 0	#dcdt_disc_eq[1152.0,B]
4 0	#dcdt_disc_eq[1152.0,C]
4 0	#dcdt_disc_eq[1163.163674,A]
4 0	#dcdt_disc_eq[1163.163674,B]
4 0	#dcdt_disc_eq[1163.163674,C]
4 0	#dcdt_disc_eq[1198.436326,A]
4 0	#dcdt_disc_eq[1198.436326,B]
4 0	#dcdt_disc_eq[1198.436326,C]
4 0	#dcdt_disc_eq[1224.0,A]
4 0	#dcdt_disc_eq[1224.0,B]
4 0	#dcdt_disc_eq[1224.0,C]
4 0	#dcdt_disc_eq[1235.163674,A]
4 0	#dcdt_disc_eq[1235.163674,B]
4 0	#dcdt_disc_eq[1235.163674,C]
4 0	#dcdt_disc_eq[1270.436326,A]
4 0	#dcdt_disc_eq[1270.436326,B]
4 0	#dcdt_disc_eq[1270.436326,C]
4 0	#dcdt_disc_eq[1296.0,A]
4 0	#dcdt_disc_eq[1296.0,B]
4 0	#dcdt_disc_eq[1296.0,C]
4 0	#dcdt_disc_eq[1307.163674,A]
4 0	#dcdt_disc_eq[1307.163674,B]
4 0	#dcdt_disc_eq[1307.163674,C]
4 0	#dcdt_disc_eq[1342.436326,A]
4 0	#dcdt_disc_eq[1342.436326,B]
4 0	#dcdt_disc_eq[1342.436326,C]
4 0	#dcdt_disc_eq[1368.0,A]
4 0	#dcdt_disc_eq[1368.0,B]
4 0	#dcdt_disc_eq[1368.0,C]
4 0	#dcdt_disc_eq[1379.163674,A]
4 0	#dcdt_disc_eq[1379.163674,B]
4 0	#dcdt_disc_eq[1379.163674,C]
4 0	#dcdt_disc_eq[1414.436326,A]
4 0	#dcdt_disc_eq[1414.436326,B]
4 0	#dcdt_disc_eq[1414.436326,C]
4 0	#dcdt_disc_eq[1440.0,A]
4 0	#dcdt_disc_eq[1440.0,B]
4 0	#dcdt_disc_eq[1440.0,C]
4 0	#dcdt_disc_eq[1451.163674,A]
4 0	#dcdt_disc_eq[1451.163674,B]
4 0	#dcdt_disc_eq[1451.163674,C]
4 0	#dcdt_disc_eq[1486.436326,A]
4 0	#dcdt_disc_eq[1486.436326,B]
4 0	#dcdt_disc_eq[1486.436326,C]
4 0	#dcdt_disc_eq[1512.0,A]
4 0	#dcdt_disc_eq[1512.0,B]
4 0	#dcdt_disc_eq[1512.0,C]
4 0	#dcdt_disc_eq[1523.163674,A]
4 0	#dcdt_disc_eq[1523.163674,B]
4 0	#dcdt_disc_eq[1523.163674,C]
4 0	#dcdt_disc_eq[1558.436326,A]
4 0	#dcdt_disc_eq[1558.436326,B]
4 0	#dcdt_disc_eq[1558.436326,C]
4 0	#dcdt_disc_eq[1584.0,A]
4 0	#dcdt_disc_eq[1584.0,B]
4 0	#dcdt_disc_eq[1584.0,C]
4 0	#dcdt_disc_eq[1595.163674,A]
4 0	#dcdt_disc_eq[1595.163674,B]
4 0	#dcdt_disc_eq[1595.163674,C]
4 0	#dcdt_disc_eq[1630.436326,A]
4 0	#dcdt_disc_eq[1630.436326,B]
4 0	#dcdt_disc_eq[1630.436326,C]
4 0	#dcdt_disc_eq[1656.0,A]
4 0	#dcdt_disc_eq[1656.0,B]
4 0	#dcdt_disc_eq[1656.0,C]
4 0	#dcdt_disc_eq[1667.163674,A]
4 0	#dcdt_disc_eq[1667.163674,B]
4 0	#dcdt_disc_eq[1667.163674,C]
4 0	#dcdt_disc_eq[1702.436326,A]
4 0	#dcdt_disc_eq[1702.436326,B]
4 0	#dcdt_disc_eq[1702.436326,C]
4 0	#dcdt_disc_eq[1728.0,A]
4 0	#dcdt_disc_eq[1728.0,B]
4 0	#dcdt_disc_eq[1728.0,C]
4 0	#dcdt_disc_eq[1739.163674,A]
4 0	#dcdt_disc_eq[1739.163674,B]
4 0	#dcdt_disc_eq[1739.163674,C]
4 0	#dcdt_disc_eq[1774.436326,A]
4 0	#dcdt_disc_eq[1774.436326,B]
4 0	#dcdt_disc_eq[1774.436326,C]
4 0	#dcdt_disc_eq[1800.0,A]
4 0	#dcdt_disc_eq[1800.0,B]
4 0	#dcdt_disc_eq[1800.0,C]
4 0	#dcdt_disc_eq[1811.163674,A]
4 0	#dcdt_disc_eq[1811.163674,B]
4 0	#dcdt_disc_eq[1811.163674,C]
4 0	#dcdt_disc_eq[1846.436326,A]
4 0	#dcdt_disc_eq[1846.436326,B]
4 0	#dcdt_disc_eq[1846.436326,C]
4 0	#dcdt_disc_eq[1872.0,A]
4 0	#dcdt_disc_eq[1872.0,B]
4 0	#dcdt_disc_eq[1872.0,C]
4 0	#dcdt_disc_eq[1883.163674,A]
4 0	#dcdt_disc_eq[1883.163674,B]
4 0	#dcdt_disc_eq[1883.163674,C]
4 0	#dcdt_disc_eq[1918.436326,A]
4 0	#dcdt_disc_eq[1918.436326,B]
4 0	#dcdt_disc_eq[1918.436326,C]
4 0	#dcdt_disc_eq[1944.0,A]
4 0	#dcdt_disc_eq[1944.0,B]
4 0	#dcdt_disc_eq[1944.0,C]
4 0	#dcdt_disc_eq[1955.163674,A]
4 0	#dcdt_disc_eq[1955.163674,B]
4 0	#dcdt_disc_eq[1955.163674,C]
4 0	#dcdt_disc_eq[1990.436326,A]
4 0	#dcdt_disc_eq[1990.436326,B]
4 0	#dcdt_disc_eq[1990.436326,C]
4 0	#dcdt_disc_eq[2016.0,A]
4 0	#dcdt_disc_eq[2016.0,B]
4 0	#dcdt_disc_eq[2016.0,C]
4 0	#dcdt_disc_eq[2027.163674,A]
4 0	#dcdt_disc_eq[2027.163674,B]
4 0	#dcdt_disc_eq[2027.163674,C]
4 0	#dcdt_disc_eq[2062.436326,A]
4 0	#dcdt_disc_eq[2062.436326,B]
4 0	#dcdt_disc_eq[2062.436326,C]
4 0	#dcdt_disc_eq[2088.0,A]
4 0	#dcdt_disc_eq[2088.0,B]
4 0	#dcdt_disc_eq[2088.0,C]
4 0	#dcdt_disc_eq[2099.163674,A]
4 0	#dcdt_disc_eq[2099.163674,B]
4 0	#dcdt_disc_eq[2099.163674,C]
4 0	#dcdt_disc_eq[2134.436326,A]
4 0	#dcdt_disc_eq[2134.436326,B]
4 0	#dcdt_disc_eq[2134.436326,C]
4 0	#dcdt_disc_eq[2160.0,A]
4 0	#dcdt_disc_eq[2160.0,B]
4 0	#dcdt_disc_eq[2160.0,C]
4 0	#dcdt_disc_eq[2171.163674,A]
4 0	#dcdt_disc_eq[2171.163674,B]
4 0	#dcdt_disc_eq[2171.163674,C]
4 0	#dcdt_disc_eq[2206.436326,A]
4 0	#dcdt_disc_eq[2206.436326,B]
4 0	#dcdt_disc_eq[2206.436326,C]
4 0	#dcdt_disc_eq[2232.0,A]
4 0	#dcdt_disc_eq[2232.0,B]
4 0	#dcdt_disc_eq[2232.0,C]
4 0	#dcdt_disc_eq[2243.163674,A]
4 0	#dcdt_disc_eq[2243.163674,B]
4 0	#dcdt_disc_eq[2243.163674,C]
4 0	#dcdt_disc_eq[2278.436326,A]
4 0	#dcdt_disc_eq[2278.436326,B]
4 0	#dcdt_disc_eq[2278.436326,C]
4 0	#dcdt_disc_eq[2304.0,A]
4 0	#dcdt_disc_eq[2304.0,B]
4 0	#dcdt_disc_eq[2304.0,C]
4 0	#dcdt_disc_eq[2315.163674,A]
4 0	#dcdt_disc_eq[2315.163674,B]
4 0	#dcdt_disc_eq[2315.163674,C]
4 0	#dcdt_disc_eq[2350.436326,A]
4 0	#dcdt_disc_eq[2350.436326,B]
4 0	#dcdt_disc_eq[2350.436326,C]
4 0	#dcdt_disc_eq[2376.0,A]
4 0	#dcdt_disc_eq[2376.0,B]
4 0	#dcdt_disc_eq[2376.0,C]
4 0	#dcdt_disc_eq[2387.163674,A]
4 0	#dcdt_disc_eq[2387.163674,B]
4 0	#dcdt_disc_eq[2387.163674,C]
4 0	#dcdt_disc_eq[2422.436326,A]
4 0	#dcdt_disc_eq[2422.436326,B]
4 0	#dcdt_disc_eq[2422.436326,C]
4 0	#dcdt_disc_eq[2448.0,A]
4 0	#dcdt_disc_eq[2448.0,B]
4 0	#dcdt_disc_eq[2448.0,C]
4 0	#dcdt_disc_eq[2459.163674,A]
4 0	#dcdt_disc_eq[2459.163674,B]
4 0	#dcdt_disc_eq[2459.163674,C]
4 0	#dcdt_disc_eq[2494.436326,A]
4 0	#dcdt_disc_eq[2494.436326,B]
4 0	#dcdt_disc_eq[2494.436326,C]
4 0	#dcdt_disc_eq[2520.0,A]
4 0	#dcdt_disc_eq[2520.0,B]
4 0	#dcdt_disc_eq[2520.0,C]
4 0	#dcdt_disc_eq[2531.163674,A]
4 0	#dcdt_disc_eq[2531.163674,B]
4 0	#dcdt_disc_eq[2531.163674,C]
4 0	#dcdt_disc_eq[2566.436326,A]
4 0	#dcdt_disc_eq[2566.436326,B]
4 0	#dcdt_disc_eq[2566.436326,C]
4 0	#dcdt_disc_eq[2592.0,A]
4 0	#dcdt_disc_eq[2592.0,B]
4 0	#dcdt_disc_eq[2592.0,C]
4 0	#dcdt_disc_eq[2603.163674,A]
4 0	#dcdt_disc_eq[2603.163674,B]
4 0	#dcdt_disc_eq[2603.163674,C]
4 0	#dcdt_disc_eq[2638.436326,A]
4 0	#dcdt_disc_eq[2638.436326,B]
4 0	#dcdt_disc_eq[2638.436326,C]
4 0	#dcdt_disc_eq[2664.0,A]
4 0	#dcdt_disc_eq[2664.0,B]
4 0	#dcdt_disc_eq[2664.0,C]
4 0	#dcdt_disc_eq[2675.163674,A]
4 0	#dcdt_disc_eq[2675.163674,B]
4 0	#dcdt_disc_eq[2675.163674,C]
4 0	#dcdt_disc_eq[2710.436326,A]
4 0	#dcdt_disc_eq[2710.436326,B]
4 0	#dcdt_disc_eq[2710.436326,C]
4 0	#dcdt_disc_eq[2736.0,A]
4 0	#dcdt_disc_eq[2736.0,B]
4 0	#dcdt_disc_eq[2736.0,C]
4 0	#dcdt_disc_eq[2747.163674,A]
4 0	#dcdt_disc_eq[2747.163674,B]
4 0	#dcdt_disc_eq[2747.163674,C]
4 0	#dcdt_disc_eq[2782.436326,A]
4 0	#dcdt_disc_eq[2782.436326,B]
4 0	#dcdt_disc_eq[2782.436326,C]
4 0	#dcdt_disc_eq[2808.0,A]
4 0	#dcdt_disc_eq[2808.0,B]
4 0	#dcdt_disc_eq[2808.0,C]
4 0	#dcdt_disc_eq[2819.163674,A]
4 0	#dcdt_disc_eq[2819.163674,B]
4 0	#dcdt_disc_eq[2819.163674,C]
4 0	#dcdt_disc_eq[2854.436326,A]
4 0	#dcdt_disc_eq[2854.436326,B]
4 0	#dcdt_disc_eq[2854.436326,C]
4 0	#dcdt_disc_eq[2880.0,A]
4 0	#dcdt_disc_eq[2880.0,B]
4 0	#dcdt_disc_eq[2880.0,C]
4 0	#dcdt_disc_eq[2891.163674,A]
4 0	#dcdt_disc_eq[2891.163674,B]
4 0	#dcdt_disc_eq[2891.163674,C]
4 0	#dcdt_disc_eq[2926.436326,A]
4 0	#dcdt_disc_eq[2926.436326,B]
4 0	#dcdt_disc_eq[2926.436326,C]
4 0	#dcdt_disc_eq[2952.0,A]
4 0	#dcdt_disc_eq[2952.0,B]
4 0	#dcdt_disc_eq[2952.0,C]
4 0	#dcdt_disc_eq[2963.163674,A]
4 0	#dcdt_disc_eq[2963.163674,B]
4 0	#dcdt_disc_eq[2963.163674,C]
4 0	#dcdt_disc_eq[2998.436326,A]
4 0	#dcdt_disc_eq[2998.436326,B]
4 0	#dcdt_disc_eq[2998.436326,C]
4 0	#dcdt_disc_eq[3024.0,A]
4 0	#dcdt_disc_eq[3024.0,B]
4 0	#dcdt_disc_eq[3024.0,C]
4 0	#dcdt_disc_eq[3035.163674,A]
4 0	#dcdt_disc_eq[3035.163674,B]
4 0	#dcdt_disc_eq[3035.163674,C]
4 0	#dcdt_disc_eq[3070.436326,A]
4 0	#dcdt_disc_eq[3070.436326,B]
4 0	#dcdt_disc_eq[3070.436326,C]
4 0	#dcdt_disc_eq[3096.0,A]
4 0	#dcdt_disc_eq[3096.0,B]
4 0	#dcdt_disc_eq[3096.0,C]
4 0	#dcdt_disc_eq[3107.163674,A]
4 0	#dcdt_disc_eq[3107.163674,B]
4 0	#dcdt_disc_eq[3107.163674,C]
4 0	#dcdt_disc_eq[3142.436326,A]
4 0	#dcdt_disc_eq[3142.436326,B]
4 0	#dcdt_disc_eq[3142.436326,C]
4 0	#dcdt_disc_eq[3168.0,A]
4 0	#dcdt_disc_eq[3168.0,B]
4 0	#dcdt_disc_eq[3168.0,C]
4 0	#dcdt_disc_eq[3179.163674,A]
4 0	#dcdt_disc_eq[3179.163674,B]
4 0	#dcdt_disc_eq[3179.163674,C]
4 0	#dcdt_disc_eq[3214.436326,A]
4 0	#dcdt_disc_eq[3214.436326,B]
4 0	#dcdt_disc_eq[3214.436326,C]
4 0	#dcdt_disc_eq[3240.0,A]
4 0	#dcdt_disc_eq[3240.0,B]
4 0	#dcdt_disc_eq[3240.0,C]
4 0	#dcdt_disc_eq[3251.163674,A]
4 0	#dcdt_disc_eq[3251.163674,B]
4 0	#dcdt_disc_eq[3251.163674,C]
4 0	#dcdt_disc_eq[3286.436326,A]
4 0	#dcdt_disc_eq[3286.436326,B]
4 0	#dcdt_disc_eq[3286.436326,C]
4 0	#dcdt_disc_eq[3312.0,A]
4 0	#dcdt_disc_eq[3312.0,B]
4 0	#dcdt_disc_eq[3312.0,C]
4 0	#dcdt_disc_eq[3323.163674,A]
4 0	#dcdt_disc_eq[3323.163674,B]
4 0	#dcdt_disc_eq[3323.163674,C]
4 0	#dcdt_disc_eq[3358.436326,A]
4 0	#dcdt_disc_eq[3358.436326,B]
4 0	#dcdt_disc_eq[3358.436326,C]
4 0	#dcdt_disc_eq[3384.0,A]
4 0	#dcdt_disc_eq[3384.0,B]
4 0	#dcdt_disc_eq[3384.0,C]
4 0	#dcdt_disc_eq[3395.163674,A]
4 0	#dcdt_disc_eq[3395.163674,B]
4 0	#dcdt_disc_eq[3395.163674,C]
4 0	#dcdt_disc_eq[3430.436326,A]
4 0	#dcdt_disc_eq[3430.436326,B]
4 0	#dcdt_disc_eq[3430.436326,C]
4 0	#dcdt_disc_eq[3456.0,A]
4 0	#dcdt_disc_eq[3456.0,B]
4 0	#dcdt_disc_eq[3456.0,C]
4 0	#dcdt_disc_eq[3467.163674,A]
4 0	#dcdt_disc_eq[3467.163674,B]
4 0	#dcdt_disc_eq[3467.163674,C]
4 0	#dcdt_disc_eq[3502.436326,A]
4 0	#dcdt_disc_eq[3502.436326,B]
4 0	#dcdt_disc_eq[3502.436326,C]
4 0	#dcdt_disc_eq[3528.0,A]
4 0	#dcdt_disc_eq[3528.0,B]
4 0	#dcdt_disc_eq[3528.0,C]
4 0	#dcdt_disc_eq[3539.163674,A]
4 0	#dcdt_disc_eq[3539.163674,B]
4 0	#dcdt_disc_eq[3539.163674,C]
4 0	#dcdt_disc_eq[3574.436326,A]
4 0	#dcdt_disc_eq[3574.436326,B]
4 0	#dcdt_disc_eq[3574.436326,C]
4 0	#dcdt_disc_eq[3600,A]
4 0	#dcdt_disc_eq[3600,B]
4 0	#dcdt_disc_eq[3600,C]
b	#1208 bounds (on variables)
2 0	#c[11.163674,A]
2 0	#c[11.163674,B]
2 0	#c[46.436326,A]
2 0	#c[46.436326,B]
2 0	#c[72.0,A]
2 0	#c[72.0,B]
2 0	#c[83.163674,A]
2 0	#c[83.163674,B]
2 0	#c[118.436326,A]
2 0	#c[118.436326,B]
2 0	#c[144.0,A]
2 0	#c[144.0,B]
2 0	#c[155.163674,A]
2 0	#c[155.163674,B]
2 0	#c[190.436326,A]
2 0	#c[190.436326,B]
2 0	#c[216.0,A]
2 0	#c[216.0,B]
2 0	#c[227.163674,A]
2 0	#c[227.163674,B]
2 0	#c[262.436326,A]
2 0	#c[262.436326,B]
2 0	#c[288.0,A]
2 0	#c[288.0,B]
2 0	#c[299.163674,A]
2 0	#c[299.163674,B]
2 0	#c[334.436326,A]
2 0	#c[334.436326,B]
2 0	#c[360.0,A]
2 0	#c[360.0,B]
2 0	#c[371.163674,A]
2 0	#c[371.163674,B]
2 0	#c[406.436326,A]
2 0	#c[406.436326,B]
2 0	#c[432.0,A]
2 0	#c[432.0,B]
2 0	#c[443.163674,A]
2 0	#c[443.163674,B]
2 0	#c[478.436326,A]
2 0	#c[478.436326,B]
2 0	#c[504.0,A]
2 0	#c[504.0,B]
2 0	#c[515.163674,A]
2 0	#c[515.163674,B]
2 0	#c[550.436326,A]
2 0	#c[550.436326,B]
2 0	#c[576.0,A]
2 0	#c[576.0,B]
2 0	#c[587.163674,A]
2 0	#c[587.163674,B]
2 0	#c[622.436326,A]
2 0	#c[622.436326,B]
2 0	#c[648.0,A]
2 0	#c[648.0,B]
2 0	#c[659.163674,A]
2 0	#c[659.163674,B]
2 0	#c[694.436326,A]
2 0	#c[694.436326,B]
2 0	#c[720.0,A]
2 0	#c[720.0,B]
2 0	#c[731.163674,A]
2 0	#c[731.163674,B]
2 0	#c[766.436326,A]
2 0	#c[766.436326,B]
2 0	#c[792.0,A]
2 0	#c[792.0,B]
2 0	#c[803.163674,A]
2 0	#c[803.163674,B]
2 0	#c[838.436326,A]
2 0	#c[838.436326,B]
2 0	#c[864.0,A]
2 0	#c[864.0,B]
2 0	#c[875.163674,A]
2 0	#c[875.163674,B]
2 0	#c[910.436326,A]
2 0	#c[910.436326,B]
2 0	#c[936.0,A]
2 0	#c[936.0,B]
2 0	#c[947.163674,A]
2 0	#c[947.163674,B]
2 0	#c[982.436326,A]
2 0	#c[982.436326,B]
2 0	#c[1008.0,A]
2 0	#c[1008.0,B]
2 0	#c[1019.163674,A]
2 0	#c[1019.163674,B]
2 0	#c[1054.436326,A]
2 0	#c[1054.436326,B]
2 0	#c[1080.0,A]
2 0	#c[1080.0,B]
2 0	#c[1091.163674,A]
2 0	#c[1091.163674,B]
2 0	#c[1126.436326,A]
2 0	#c[1126.436326,B]
2 0	#c[1152.0,A]
2 0	#c[1152.0,B]
2 0	#c[1163.163674,A]
2 0	#c[1163.163674,B]
2 0	#c[1198.436326,A]
2 0	#c[1198.436326,B]
2 0	#c[1224.0,A]
2 0	#c[1224.0,B]
2 0	#c[1235.163674,A]
2 0	#c[1235.163674,B]
2 0	#c[1270.436326,A]
2 0	#c[1270.436326,B]
2 0	#c[1296.0,A]
2 0	#c[1296.0,B]
2 0	#c[1307.163674,A]
2 0	#c[1307.163674,B]
2 0	#c[1342.436326,A]
2 0	#c[1342.436326,B]
2 0	#c[1368.0,A]
2 0	#c[1368.0,B]
2 0	#c[1379.163674,A]
2 0	#c[1379.163674,B]
2 0	#c[1414.436326,A]
2 0	#c[1414.436326,B]
2 0	#c[1440.0,A]
2 0	#c[1440.0,B]
2 0	#c[1451.163674,A]
2 0	#c[1451.163674,B]
2 0	#c[1486.436326,A]
2 0	#c[1486.436326,B]
2 0	#c[1512.0,A]
2 0	#c[1512.0,B]
2 0	#c[1523.163674,A]
2 0	#c[1523.163674,B]
2 0	#c[1558.436326,A]
2 0	#c[1558.436326,B]
2 0	#c[1584.0,A]
2 0	#c[1584.0,B]
2 0	#c[1595.163674,A]
2 0	#c[1595.163674,B]
2 0	#c[1630.436326,A]
2 0	#c[1630.436326,B]
2 0	#c[1656.0,A]
2 0	#c[1656.0,B]
2 0	#c[1667.163674,A]
2 0	#c[1667.163674,B]
2 0	#c[1702.436326,A]
2 0	#c[1702.436326,B]
2 0	#c[1728.0,A]
2 0	#c[1728.0,B]
2 0	#c[1739.163674,A]
2 0	#c[1739.163674,B]
2 0	#c[1774.436326,A]
2 0	#c[1774.436326,B]
2 0	#c[1800.0,A]
2 0	#c[1800.0,B]
2 0	#c[1811.163674,A]
2 0	#c[1811.163674,B]
2 0	#c[1846.436326,A]
2 0	#c[1846.436326,B]
2 0	#c[1872.0,A]
2 0	#c[1872.0,B]
2 0	#c[1883.163674,A]
2 0	#c[1883.163674,B]
2 0	#c[1918.436326,A]
2 0	#c[1918.436326,B]
2 0	#c[1944.0,A]
2 0	#c[1944.0,B]
2 0	#c[1955.163674,A]
2 0	#c[1955.163674,B]
2 0	#c[1990.436326,A]
2 0	#c[1990.436326,B]
2 0	#c[2016.0,A]
2 0	#c[2016.0,B]
2 0	#c[2027.163674,A]
2 0	#c[2027.163674,B]
2 0	#c[2062.436326,A]
2 0	#c[2062.436326,B]
2 0	#c[2088.0,A]
2 0	#c[2088.0,B]
2 0	#c[2099.163674,A]
2 0	#c[2099.163674,B]
2 0	#c[2134.436326,A]
2 0	#c[2134.436326,B]
2 0	#c[2160.0,A]
2 0	#c[2160.0,B]
2 0	#c[2171.163674,A]
2 0	#c[2171.163674,B]
2 0	#c[2206.436326,A]
2 0	#c[2206.436326,B]
2 0	#c[2232.0,A]
2 0	#c[2232.0,B]
2 0	#c[2243.163674,A]
2 0	#c[2243.163674,B]
2 0	#c[2278.436326,A]
2 0	#c[2278.436326,B]
2 0	#c[2304.0,A]
2 0	#c[2304.0,B]
2 0	#c[2315.163674,A]
2 0	#c[2315.163674,B]
2 0	#c[2350.436326,A]
2 0	#c[2350.436326,B]
2 0	#c[2376.0,A]
2 0	#c[2376.0,B]
2 0	#c[2387.163674,A]
2 0	#c[2387.163674,B]
2 0	#c[2422.436326,A]
2 0	#c[2422.436326,B]
2 0	#c[2448.0,A]
2 0	#c[2448.0,B]
2 0	#c[2459.163674,A]
2 0	#c[2459.163674,B]
2 0	#c[2494.436326,A]
2 0	#c[2494.436326,B]
2 0	#c[2520.0,A]
2 0	#c[2520.0,B]
2 0	#c[2531.163674,A]
2 0	#c[2531.163674,B]
2 0	#c[2566.436326,A]
2 0	#c[2566.436326,B]
2 0	#c[2592.0,A]
2 0	#c[2592.0,B]
2 0	#c[2603.163674,A]
2 0	#c[2603.163674,B]
2 0	#c[2638.436326,A]
2 0	#c[2638.436326,B]
2 0	#c[2664.0,A]
2 0	#c[2664.0,B]
2 0	#c[2675.163674,A]
2 0	#c[2675.163674,B]
2 0	#c[2710.436326,A]
2 0	#c[2710.436326,B]
2 0	#c[2736.0,A]
2 0	#c[2736.0,B]
2 0	#c[2747.163674,A]
2 0	#c[2747.163674,B]
2 0	#c[2782.436326,A]
2 0	#c[2782.436326,B]
2 0	#c[2808.0,A]
2 0	#c[2808.0,B]
2 0	#c[2819.163674,A]
2 0	#c[2819.163674,B]
2 0	#c[2854.436326,A]
2 0	#c[2854.436326,B]
2 0	#c[2880.0,A]
2 0	#c[2880.0,B]
2 0	#c[2891.163674,A]
2 0	#c[2891.163674,B]
2 0	#c[2926.436326,A]
2 0	#c[2926.436326,B]
2 0	#c[2952.0,A]
2 0	#c[2952.0,B]
2 0	#c[2963.163674,A]
2 0	#c[2963.163674,B]
2 0	#c[2998.436326,A]
2 0	#c[2998.436326,B]
2 0	#c[3024.0,A]
2 0	#c[3024.0,B]
2 0	#c[3035.163674,A]
2 0	#c[3035.163674,B]
2 0	#c[3070.436326,A]
2 0	#c[3070.436326,B]
2 0	#c[3096.0,A]
2 0	#c[3096.0,B]
2 0	#c[3107.163674,A]
2 0	#c[3107.163674,B]
2 0	#c[3142.436326,A]
2 0	#c[3142.436326,B]
2 0	#c[3168.0,A]
2 0	#c[3168.0,B]
2 0	#c[3179.163674,A]
2 0	#c[3179.163674,B]
2 0	#c[3214.436326,A]
2 0	#c[3214.436326,B]
2 0	#c[3240.0,A]
2 0	#c[3240.0,B]
2 0	#c[3251.163674,A]
2 0	#c[3251.163674,B]
2 0	#c[3286.436326,A]
2 0	#c[3286.436326,B]
2 0	#c[3312.0,A]
2 0	#c[3312.0,B]
2 0	#c[3323.163674,A]
2 0	#c[3323.163674,B]
2 0	#c[3358.436326,A]
2 0	#c[3358.436326,B]
2 0	#c[3384.0,A]
2 0	#c[3384.0,B]
2 0	#c[3395.163674,A]
2 0	#c[3395.163674,B]
2 0	#c[3430.436326,A]
2 0	#c[3430.436326,B]
2 0	#c[3456.0,A]
2 0	#c[3456.0,B]
2 0	#c[3467.163674,A]
2 0	#c[3467.163674,B]
2 0	#c[3502.436326,A]
2 0	#c[3502.436326,B]
2 0	#c[3528.0,A]
2 0	#c[3528.0,B]
2 0	#c[3539.163674,A]
2 0	#c[3539.163674,B]
2 0	#c[3574.436326,A]
2 0	#c[3574.436326,B]
2 0	#c[3600,A]
2 0	#c[3600,B]
2 0	#k[AtoB]
2 0	#k[BtoC]
2 0	#T
2 0	#c[11.163674,C]
2 0	#c[46.436326,C]
2 0	#c[72.0,C]
2 0	#c[83.163674,C]
2 0	#c[118.436326,C]
2 0	#c[144.0,C]
2 0	#c[155.163674,C]
2 0	#c[190.436326,C]
2 0	#c[216.0,C]
2 0	#c[227.163674,C]
2 0	#c[262.436326,C]
2 0	#c[288.0,C]
2 0	#c[299.163674,C]
2 0	#c[334.436326,C]
2 0	#c[360.0,C]
2 0	#c[371.163674,C]
2 0	#c[406.436326,C]
2 0	#c[432.0,C]
2 0	#c[443.163674,C]
2 0	#c[478.436326,C]
2 0	#c[504.0,C]
2 0	#c[515.163674,C]
2 0	#c[550.436326,C]
2 0	#c[576.0,C]
2 0	#c[587.163674,C]
2 0	#c[622.436326,C]
2 0	#c[648.0,C]
2 0	#c[659.163674,C]
2 0	#c[694.436326,C]
2 0	#c[720.0,C]
2 0	#c[731.163674,C]
2 0	#c[766.436326,C]
2 0	#c[792.0,C]
2 0	#c[803.163674,C]
2 0	#c[838.436326,C]
2 0	#c[864.0,C]
2 0	#c[875.163674,C]
2 0	#c[910.436326,C]
2 0	#c[936.0,C]
2 0	#c[947.163674,C]
2 0	#c[982.436326,C]
2 0	#c[1008.0,C]
2 0	#c[1019.163674,C]
2 0	#c[1054.436326,C]
2 0	#c[1080.0,C]
2 0	#c[1091.163674,C]
2 0	#c[1126.436326,C]
2 0	#c[1152.0,C]
2 0	#c[1163.163674,C]
2 0	#c[1198.436326,C]
2 0	#c[1224.0,C]
2 0	#c[1235.163674,C]
2 0	#c[1270.436326,C]
2 0	#c[1296.0,C]
2 0	#c[1307.163674,C]
2 0	#c[1342.436326,C]
2 0	#c[1368.0,C]
2 0	#c[1379.163674,C]
2 0	#c[1414.436326,C]
2 0	#c[1440.0,C]
2 0	#c[1451.163674,C]
2 0	#c[1486.436326,C]
2 0	#c[1512.0,C]
2 0	#c[1523.163674,C]
2 0	#c[1558.436326,C]
2 0	#c[1584.0,C]
2 0	#c[1595.163674,C]
2 0	#c[1630.436326,C]
2 0	#c[1656.0,C]
2 0	#c[1667.163674,C]
2 0	#c[1702.436326,C]
2 0	#c[1728.0,C]
2 0	#c[1739.163674,C]
2 0	#c[1774.436326,C]
2 0	#c[1800.0,C]
2 0	#c[1811.163674,C]
2 0	#c[1846.436326,C]
2 0	#c[1872.0,C]
2 0	#c[1883.163674,C]
2 0	#c[1918.436326,C]
2 0	#c[1944.0,C]
2 0	#c[1955.163674,C]
2 0	#c[1990.436326,C]
2 0	#c[2016.0,C]
2 0	#c[2027.163674,C]
2 0	#c[2062.436326,C]
2 0	#c[2088.0,C]
2 0	#c[2099.163674,C]
2 0	#c[2134.436326,C]
2 0	#c[2160.0,C]
2 0	#c[2171.163674,C]
2 0	#c[2206.436326,C]
2 0	#c[2232.0,C]
2 0	#c[2243.163674,C]
2 0	#c[2278.436326,C]
2 0	#c[2304.0,C]
2 0	#c[2315.163674,C]
2 0	#c[2350.436326,C]
2 0	#c[2376.0,C]
2 0	#c[2387.163674,C]
2 0	#c[2422.436326,C]
2 0	#c[2448.0,C]
2 0	#c[2459.163674,C]
2 0	#c[2494.436326,C]
2 0	#c[2520.0,C]
2 0	#c[2531.163674,C]
2 0	#c[2566.436326,C]
2 0	#c[2592.0,C]
2 0	#c[2603.163674,C]
2 0	#c[2638.436326,C]
2 0	#c[2664.0,C]
2 0	#c[2675.163674,C]
2 0	#c[2710.436326,C]
2 0	#c[2736.0,C]
2 0	#c[2747.163674,C]
2 0	#c[2782.436326,C]
2 0	#c[2808.0,C]
2 0	#c[2819.163674,C]
2 0	#c[2854.436326,C]
2 0	#c[2880.0,C]
2 0	#c[2891.163674,C]
2 0	#c[2926.436326,C]
2 0	#c[2952.0,C]
2 0	#c[2963.163674,C]
2 0	#c[2998.436326,C]
2 0	#c[3024.0,C]
2 0	#c[3035.163674,C]
2 0	#c[3070.436326,C]
2 0	#c[3096.0,C]
2 0	#c[3107.163674,C]
2 0	#c[3142.436326,C]
2 0	#c[3168.0,C]
2 0	#c[3179.163674,C]
2 0	#c[3214.436326,C]
2 0	#c[3240.0,C]
2 0	#c[3251.163674,C]
2 0	#c[3286.436326,C]
2 0	#c[3312.0,C]
2 0	#c[3323.163674,C]
2 0	#c[3358.436326,C]
2 0	#c[3384.0,C]
2 0	#c[3395.163674,C]
2 0	#c[3430.436326,C]
2 0	#c[3456.0,C]
2 0	#c[3467.163674,C]
2 0	#c[3502.436326,C]
2 0	#c[3528.0,C]
2 0	#c[3539.163674,C]
2 0	#c[3574.436326,C]
2 0	#c[3600,C]
3	#rate[0,AtoB]
3	#rate[0,BtoC]
3	#rate[11.163674,AtoB]
3	#rate[11.163674,BtoC]
3	#rate[46.436326,AtoB]
3	#rate[46.436326,BtoC]
3	#rate[72.0,AtoB]
3	#rate[72.0,BtoC]
3	#rate[83.163674,AtoB]
3	#rate[83.163674,BtoC]
3	#rate[118.436326,AtoB]
3	#rate[118.436326,BtoC]
3	#rate[144.0,AtoB]
3	#rate[144.0,BtoC]
3	#rate[155.163674,AtoB]
3	#rate[155.163674,BtoC]
3	#rate[190.436326,AtoB]
3	#rate[190.436326,BtoC]
3	#rate[216.0,AtoB]
3	#rate[216.0,BtoC]
3	#rate[227.163674,AtoB]
3	#rate[227.163674,BtoC]
3	#rate[262.436326,AtoB]
3	#rate[262.436326,BtoC]
3	#rate[288.0,AtoB]
3	#rate[288.0,BtoC]
3	#rate[299.163674,AtoB]
3	#rate[299.163674,BtoC]
3	#rate[334.436326,AtoB]
3	#rate[334.436326,BtoC]
3	#rate[360.0,AtoB]
3	#rate[360.0,BtoC]
3	#rate[371.163674,AtoB]
3	#rate[371.163674,BtoC]
3	#rate[406.436326,AtoB]
3	#rate[406.436326,BtoC]
3	#rate[432.0,AtoB]
3	#rate[432.0,BtoC]
3	#rate[443.163674,AtoB]
3	#rate[443.163674,BtoC]
3	#rate[478.436326,AtoB]
3	#rate[478.436326,BtoC]
3	#rate[504.0,AtoB]
3	#rate[504.0,BtoC]
3	#rate[515.163674,AtoB]
3	#rate[515.163674,BtoC]
3	#rate[550.436326,AtoB]
3	#rate[550.436326,BtoC]
3	#rate[576.0,AtoB]
3	#rate[576.0,BtoC]
3	#rate[587.163674,AtoB]
3	#rate[587.163674,BtoC]
3	#rate[622.436326,AtoB]
3	#rate[622.436326,BtoC]
3	#rate[648.0,AtoB]
3	#rate[648.0,BtoC]
3	#rate[659.163674,AtoB]
3	#rate[659.163674,BtoC]
3	#rate[694.436326,AtoB]
3	#rate[694.436326,BtoC]
3	#rate[720.0,AtoB]
3	#rate[720.0,BtoC]
3	#rate[731.163674,AtoB]
3	#rate[731.163674,BtoC]
3	#rate[766.436326,AtoB]
3	#rate[766.436326,BtoC]
3	#rate[792.0,AtoB]
3	#rate[792.0,BtoC]
3	#rate[803.163674,AtoB]
3	#rate[803.163674,BtoC]
3	#rate[838.436326,AtoB]
3	#rate[838.436326,BtoC]
3	#rate[864.0,AtoB]
3	#rate[864.0,BtoC]
3	#rate[875.163674,AtoB]
3	#rate[875.163674,BtoC]
3	#rate[910.436326,AtoB]
3	#rate[910.436326,BtoC]
3	#rate[936.0,AtoB]
3	#rate[936.0,BtoC]
3	#rate[947.163674,AtoB]
3	#rate[947.163674,BtoC]
3	#rate[982.436326,AtoB]
3	#rate[982.436326,BtoC]
3	#rate[1008.0,AtoB]
3	#rate[1008.0,BtoC]
3	#rate[1019.163674,AtoB]
3	#rate[1019.163674,BtoC]
3	#rate[1054.436326,AtoB]
3	#rate[1054.436326,BtoC]
3	#rate[1080.0,AtoB]
3	#rate[1080.0,BtoC]
3	#rate[1091.163674,AtoB]
3	#rate[1091.163674,BtoC]
3	#rate[1126.436326,AtoB]
3	#rate[1126.436326,BtoC]
3	#rate[1152.0,AtoB]
3	#rate[1152.0,BtoC]
3	#rate[1163.163674,AtoB]
3	#rate[1163.163674,BtoC]
3	#rate[1198.436326,AtoB]
3	#rate[1198.436326,BtoC]
3	#rate[1224.0,AtoB]
3	#rate[1224.0,BtoC]
3	#rate[1235.163674,AtoB]
3	#rate[1235.163674,BtoC]
3	#rate[1270.436326,AtoB]
3	#rate[1270.436326,BtoC]
3	#rate[1296.0,AtoB]
3	#rate[1296.0,BtoC]
3	#rate[1307.163674,AtoB]
3	#rate[1307.163674,BtoC]
3	#rate[1342.436326,AtoB]
3	#rate[1342.436326,BtoC]
3	#rate[1368.0,AtoB]
3	#rate[1368.0,BtoC]
3	#rate[1379.163674,AtoB]
3	#rate[1379.163674,BtoC]
3	#rate[1414.436326,AtoB]
3	#rate[1414.436326,BtoC]
3	#rate[1440.0,AtoB]
3	#rate[1440.0,BtoC]
3	#rate[1451.163674,AtoB]
3	#rate[1451.163674,BtoC]
3	#rate[1486.436326,AtoB]
3	#rate[1486.436326,BtoC]
3	#rate[1512.0,AtoB]
3	#rate[1512.0,BtoC]
3	#rate[1523.163674,AtoB]
3	#rate[1523.163674,BtoC]
3	#rate[1558.436326,AtoB]
3	#rate[1558.436326,BtoC]
3	#rate[1584.0,AtoB]
3	#rate[1584.0,BtoC]
3	#rate[1595.163674,AtoB]
3	#rate[1595.163674,BtoC]
3	#rate[1630.436326,AtoB]
3	#rate[1630.436326,BtoC]
3	#rate[1656.0,AtoB]
3	#rate[1656.0,BtoC]
3	#rate[1667.163674,AtoB]
3	#rate[1667.163674,BtoC]
3	#rate[1702.436326,AtoB]
3	#rate[1702.436326,BtoC]
3	#rate[1728.0,AtoB]
3	#rate[1728.0,BtoC]
3	#rate[1739.163674,AtoB]
3	#rate[1739.163674,BtoC]
3	#rate[1774.436326,AtoB]
3	#rate[1774.436326,BtoC]
3	#rate[1800.0,AtoB]
3	#rate[1800.0,BtoC]
3	#rate[1811.163674,AtoB]
3	#rate[1811.163674,BtoC]
3	#rate[1846.436326,AtoB]
3	#rate[1846.436326,BtoC]
3	#rate[1872.0,AtoB]
3	#rate[1872.0,BtoC]
3	#rate[1883.163674,AtoB]
3	#rate[1883.163674,BtoC]
3	#rate[1918.436326,AtoB]
3	#rate[1918.436326,BtoC]
3	#rate[1944.0,AtoB]
3	#rate[1944.0,BtoC]
3	#rate[1955.163674,AtoB]
3	#rate[1955.163674,BtoC]
3	#rate[1990.436326,AtoB]
3	#rate[1990.436326,BtoC]
3	#rate[2016.0,AtoB]
3	#rate[2016.0,BtoC]
3	#rate[2027.163674,AtoB]
3	#rate[2027.163674,BtoC]
3	#rate[2062.436326,AtoB]
3	#rate[2062.436326,BtoC]
3	#rate[2088.0,AtoB]
3	#rate[2088.0,BtoC]
3	#rate[2099.163674,AtoB]
3	#rate[2099.163674,BtoC]
3	#rate[2134.436326,AtoB]
3	#rate[2134.436326,BtoC]
3	#rate[2160.0,AtoB]
3	#rate[2160.0,BtoC]
3	#rate[2171.163674,AtoB]
3	#rate[2171.163674,BtoC]
3	#rate[2206.436326,AtoB]
3	#rate[2206.436326,BtoC]
3	#rate[2232.0,AtoB]
3	#rate[2232.0,BtoC]
3	#rate[2243.163674,AtoB]
3	#rate[2243.163674,BtoC]
3	#rate[2278.436326,AtoB]
3	#rate[2278.436326,BtoC]
3	#rate[2304.0,AtoB]
3	#rate[2304.0,BtoC]
3	#rate[2315.163674,AtoB]
3	#rate[2315.163674,BtoC]
3	#rate[2350.436326,AtoB]
3	#rate[2350.436326,BtoC]
3	#rate[2376.0,AtoB]
3	#rate[2376.0,BtoC]
3	#rate[2387.163674,AtoB]
3	#rate[2387.163674,BtoC]
3	#rate[2422.436326,AtoB]
3	#rate[2422.436326,BtoC]
3	#rate[2448.0,AtoB]
3	#rate[2448.0,BtoC]
3	#rate[2459.163674,AtoB]
3	#rate[2459.163674,BtoC]
3	#rate[2494.436326,AtoB]
3	#rate[2494.436326,BtoC]
3	#rate[2520.0,AtoB]
3	#rate[2520.0,BtoC]
3	#rate[2531.163674,AtoB]
3	#rate[2531.163674,BtoC]
3	#rate[2566.436326,AtoB]
3	#rate[2566.436326,BtoC]
3	#rate[2592.0,AtoB]
3	#rate[2592.0,BtoC]
3	#rate[2603.163674,AtoB]
3	#rate[2603.163674,BtoC]
3	#rate[2638.436326,AtoB]
3	#rate[2638.436326,BtoC]
3	#rate[2664.0,AtoB]
3	#rate[2664.0,BtoC]
3	#rate[2675.163674,AtoB]
3	#rate[2675.163674,BtoC]
3	#rate[2710.436326,AtoB]
3	#rate[2710.436326,BtoC]
3	#rate[2736.0,AtoB]
3	#rate[2736.0,BtoC]
3	#rate[2747.163674,AtoB]
3	#rate[2747.163674,BtoC]
3	#rate[2782.436326,AtoB]
3	#rate[2782.436326,BtoC]
3	#rate[2808.0,AtoB]
3	#rate[2808.0,BtoC]
3	#rate[2819.163674,AtoB]
3	#rate[2819.163674,BtoC]
3	#rate[2854.436326,AtoB]
3	#rate[2854.436326,BtoC]
3	#rate[2880.0,AtoB]
3	#rate[2880.0,BtoC]
3	#rate[2891.163674,AtoB]
3	#rate[2891.163674,BtoC]
3	#rate[2926.436326,AtoB]
3	#rate[2926.436326,BtoC]
3	#rate[2952.0,AtoB]
3	#rate[2952.0,BtoC]
3	#rate[2963.163674,AtoB]
3	#rate[2963.163674,BtoC]
3	#rate[2998.436326,AtoB]
3	#rate[2998.436326,BtoC]
3	#rate[3024.0,AtoB]
3	#rate[3024.0,BtoC]
3	#rate[3035.163674,AtoB]
3	#rate[3035.163674,BtoC]
3	#rate[3070.436326,AtoB]
3	#rate[3070.436326,BtoC]
3	#rate[3096.0,AtoB]
3	#rate[3096.0,BtoC]
3	#rate[3107.163674,AtoB]
3	#rate[3107.163674,BtoC]
3	#rate[3142.436326,AtoB]
3	#rate[3142.436326,BtoC]
3	#rate[3168.0,AtoB]
3	#rate[3168.0,BtoC]
3	#rate[3179.163674,AtoB]
3	#rate[3179.163674,BtoC]
3	#rate[3214.436326,AtoB]
3	#rate[3214.436326,BtoC]
3	#rate[3240.0,AtoB]
3	#rate[3240.0,BtoC]
3	#rate[3251.163674,AtoB]
3	#rate[3251.163674,BtoC]
3	#rate[3286.436326,AtoB]
3	#rate[3286.436326,BtoC]
3	#rate[3312.0,AtoB]
3	#rate[3312.0,BtoC]
3	#rate[3323.163674,AtoB]
3	#rate[3323.163674,BtoC]
3	#rate[3358.436326,AtoB]
3	#rate[3358.436326,BtoC]
3	#rate[3384.0,AtoB]
3	#rate[3384.0,BtoC]
3	#rate[3395.163674,AtoB]
3	#rate[3395.163674,BtoC]
3	#rate[3430.436326,AtoB]
3	#rate[3430.436326,BtoC]
3	#rate[3456.0,AtoB]
3	#rate[3456.0,BtoC]
3	#rate[3467.163674,AtoB]
3	#rate[3467.163674,BtoC]
3	#rate[3502.436326,AtoB]
3	#rate[3502.436326,BtoC]
3	#rate[3528.0,AtoB]
3	#rate[3528.0,BtoC]
3	#rate[3539.163674,AtoB]
3	#rate[3539.163674,BtoC]
3	#rate[3574.436326,AtoB]
3	#rate[3574.436326,BtoC]
3	#rate[3600,AtoB]
3	#rate[3600,BtoC]
3	#dcdt[0,A]
3	#dcdt[0,B]
3	#dcdt[0,C]
3	#dcdt[11.163674,A]
3	#dcdt[11.163674,B]
3	#dcdt[11.163674,C]
3	#dcdt[46.436326,A]
3	#dcdt[46.436326,B]
3	#dcdt[46.436326,C]
3	#dcdt[72.0,A]
3	#dcdt[72.0,B]
3	#dcdt[72.0,C]
3	#dcdt[83.163674,A]
3	#dcdt[83.163674,B]
3	#dcdt[83.163674,C]
3	#dcdt[118.436326,A]
3	#dcdt[118.436326,B]
3	#dcdt[118.436326,C]
3	#dcdt[144.0,A]
3	#dcdt[144.0,B]
3	#dcdt[144.0,C]
3	#dcdt[155.163674,A]
3	#dcdt[155.163674,B]
3	#dcdt[155.163674,C]
3	#dcdt[190.436326,A]
3	#dcdt[190.436326,B]
3	#dcdt[190.436326,C]
3	#dcdt[216.0,A]
3	#dcdt[216.0,B]
3	#dcdt[216.0,C]
3	#dcdt[227.163674,A]
3	#dcdt[227.163674,B]
3	#dcdt[227.163674,C]
3	#dcdt[262.436326,A]
3	#dcdt[262.436326,B]
3	#dcdt[262.436326,C]
3	#dcdt[288.0,A]
3	#dcdt[288.0,B]
3	#dcdt[288.0,C]
3	#dcdt[299.163674,A]
3	#dcdt[299.163674,B]
3	#dcdt[299.163674,C]
3	#dcdt[334.436326,A]
3	#dcdt[334.436326,B]
3	#dcdt[334.436326,C]
3	#dcdt[360.0,A]
3	#dcdt[360.0,B]
3	#dcdt[360.0,C]
3	#dcdt[371.163674,A]
3	#dcdt[371.163674,B]
3	#dcdt[371.163674,C]
3	#dcdt[406.436326,A]
3	#dcdt[406.436326,B]
3	#dcdt[406.436326,C]
3	#dcdt[432.0,A]
3	#dcdt[432.0,B]
3	#dcdt[432.0,C]
3	#dcdt[443.163674,A]
3	#dcdt[443.163674,B]
3	#dcdt[443.163674,C]
3	#dcdt[478.436326,A]
3	#dcdt[478.436326,B]
3	#dcdt[478.436326,C]
3	#dcdt[504.0,A]
3	#dcdt[504.0,B]
3	#dcdt[504.0,C]
3	#dcdt[515.163674,A]
3	#dcdt[515.163674,B]
3	#dcdt[515.163674,C]
3	#dcdt[550.436326,A]
3	#dcdt[550.436326,B]
3	#dcdt[550.436326,C]
3	#dcdt[576.0,A]
3	#dcdt[576.0,B]
3	#dcdt[576.0,C]
3	#dcdt[587.163674,A]
3	#dcdt[587.163674,B]
3	#dcdt[587.163674,C]
3	#dcdt[622.436326,A]
3	#dcdt[622.436326,B]
3	#dcdt[622.436326,C]
3	#dcdt[648.0,A]
3	#dcdt[648.0,B]
3	#dcdt[648.0,C]
3	#dcdt[659.163674,A]
3	#dcdt[659.163674,B]
3	#dcdt[659.163674,C]
3	#dcdt[694.436326,A]
3	#dcdt[694.436326,B]
3	#dcdt[694.436326,C]
3	#dcdt[720.0,A]
3	#dcdt[720.0,B]
3	#dcdt[720.0,C]
3	#dcdt[731.163674,A]
3	#dcdt[731.163674,B]
3	#dcdt[731.163674,C]
3	#dcdt[766.436326,A]
3	#dcdt[766.436326,B]
3	#dcdt[766.436326,C]
3	#dcdt[792.0,A]
3	#dcdt[792.0,B]
3	#dcdt[792.0,C]
3	#dcdt[803.163674,A]
3	#dcdt[803.163674,B]
3	#dcdt[803.163674,C]
3	#dcdt[838.436326,A]
3	#dcdt[838.436326,B]
3	#dcdt[838.436326,C]
3	#dcdt[864.0,A]
3	#dcdt[864.0,B]
3	#dcdt[864.0,C]
3	#dcdt[875.163674,A]
3	#dcdt[875.163674,B]
3	#dcdt[875.163674,C]
3	#dcdt[910.436326,A]
3	#dcdt[910.436326,B]
3	#dcdt[910.436326,C]
3	#dcdt[936.0,A]
3	#dcdt[936.0,B]
3	#dcdt[936.0,C]
3	#dcdt[947.163674,A]
3	#dcdt[947.163674,B]
3	#dcdt[947.163674,C]
3	#dcdt[982.436326,A]
3	#dcdt[982.436326,B]
3	#dcdt[982.436326,C]
3	#dcdt[1008.0,A]
3	#dcdt[1008.0,B]
3	#dcdt[1008.0,C]
3	#dcdt[1019.163674,A]
3	#dcdt[1019.163674,B]
3	#dcdt[1019.163674,C]
3	#dcdt[1054.436326,A]
3	#dcdt[1054.436326,B]
3	#dcdt[1054.436326,C]
3	#dcdt[1080.0,A]
3	#dcdt[1080.0,B]
3	#dcdt[1080.0,C]
3	#dcdt[1091.163674,A]
3	#dcdt[1091.163674,B]
3	#dcdt[1091.163674,C]
3	#dcdt[1126.436326,A]
3	#dcdt[1126.436326,B]
3	#dcdt[1126.436326,C]
3	#dcdt[1152.0,A]
3	#dcdt[1152.0,B]
3	#dcdt[1152.0,C]
3	#dcdt[1163.163674,A]
3	#dcdt[1163.163674,B]
3	#dcdt[1163.163674,C]
3	#dcdt[1198.436326,A]
3	#dcdt[1198.436326,B]
3	#dcdt[1198.436326,C]
3	#dcdt[1224.0,A]
3	#dcdt[1224.0,B]
3	#dcdt[1224.0,C]
3	#dcdt[1235.163674,A]
3	#dcdt[1235.163674,B]
3	#dcdt[1235.163674,C]
3	#dcdt[1270.436326,A]
3	#dcdt[1270.436326,B]
3	#dcdt[1270.436326,C]
3	#dcdt[1296.0,A]
3	#dcdt[1296.0,B]
3	#dcdt[1296.0,C]
3	#dcdt[1307.163674,A]
3	#dcdt[1307.163674,B]
3	#dcdt[1307.163674,C]
3	#dcdt[1342.436326,A]
3	#dcdt[1342.436326,B]
3	#dcdt[1342.436326,C]
3	#dcdt[1368.0,A]
3	#dcdt[1368.0,B]
3	#dcdt[1368.0,C]
3	#dcdt[1379.163674,A]
3	#dcdt[1379.163674,B]
3	#dcdt[1379.163674,C]
3	#dcdt[1414.436326,A]
3	#dcdt[1414.436326,B]
3	#dcdt[1414.436326,C]
3	#dcdt[1440.0,A]
3	#dcdt[1440.0,B]
3	#dcdt[1440.0,C]
3	#dcdt[1451.163674,A]
3	#dcdt[1451.163674,B]
3	#dcdt[1451.163674,C]
3	#dcdt[1486.436326,A]
3	#dcdt[1486.436326,B]
3	#dcdt[1486.436326,C]
3	#dcdt[1512.0,A]
3	#dcdt[1512.0,B]
3	#dcdt[1512.0,C]
3	#dcdt[1523.163674,A]
3	#dcdt[1523.163674,B]
3	#dcdt[1523.163674,C]
3	#dcdt[1558.436326,A]
3	#dcdt[1558.436326,B]
3	#dcdt[1558.436326,C]
3	#dcdt[1584.0,A]
3	#dcdt[1584.0,B]
3	#dcdt[1584.0,C]
3	#dcdt[1595.163674,A]
3	#dcdt[1595.163674,B]
3	#dcdt[1595.163674,C]
3	#dcdt[1630.436326,A]
3	#dcdt[1630.436326,B]
3	#dcdt[1630.436326,C]
3	#dcdt[1656.0,A]
3	#dcdt[1656.0,B]
3	#dcdt[1656.0,C]
3	#dcdt[1667.163674,A]
3	#dcdt[1667.163674,B]
3	#dcdt[1667.163674,C]
3	#dcdt[1702.436326,A]
3	#dcdt[1702.436326,B]
3	#dcdt[1702.436326,C]
3	#dcdt[1728.0,A]
3	#dcdt[1728.0,B]
3	#dcdt[1728.0,C]
3	#dcdt[1739.163674,A]
3	#dcdt[1739.163674,B]
3	#dcdt[1739.163674,C]
3	#dcdt[1774.436326,A]
3	#dcdt[1774.436326,B]
3	#dcdt[1774.436326,C]
3	#dcdt[1800.0,A]
3	#dcdt[1800.0,B]
3	#dcdt[1800.0,C]
3	#dcdt[1811.163674,A]
3	#dcdt[1811.163674,B]
3	#dcdt[1811.163674,C]
3	#dcdt[1846.436326,A]
3	#dcdt[1846.436326,B]
3	#dcdt[1846.436326,C]
3	#dcdt[1872.0,A]
3	#dcdt[1872.0,B]
3	#dcdt[1872.0,C]
3	#dcdt[1883.163674,A]
3	#dcdt[1883.163674,B]
3	#dcdt[1883.163674,C]
3	#dcdt[1918.436326,A]
3	#dcdt[1918.436326,B]
3	#dcdt[1918.436326,C]
3	#dcdt[1944.0,A]
3	#dcdt[1944.0,B]
3	#dcdt[1944.0,C]
3	#dcdt[1955.163674,A]
3	#dcdt[1955.163674,B]
3	#dcdt[1955.163674,C]
3	#dcdt[1990.436326,A]
3	#dcdt[1990.436326,B]
3	#dcdt[1990.436326,C]
3	#dcdt[2016.0,A]
3	#dcdt[2016.0,B]
3	#dcdt[2016.0,C]
3	#dcdt[2027.163674,A]
3	#dcdt[2027.163674,B]
3	#dcdt[2027.163674,C]
3	#dcdt[2062.436326,A]
3	#dcdt[2062.436326,B]
3	#dcdt[2062.436326,C]
3	#dcdt[2088.0,A]
3	#dcdt[2088.0,B]
3	#dcdt[2088.0,C]
3	#dcdt[2099.163674,A]
3	#dcdt[2099.163674,B]
3	#dcdt[2099.163674,C]
3	#dcdt[2134.436326,A]
3	#dcdt[2134.436326,B]
3	#dcdt[2134.436326,C]
3	#dcdt[2160.0,A]
3	#dcdt[2160.0,B]
3	#dcdt[2160.0,C]
3	#dcdt[2171.163674,A]
3	#dcdt[2171.163674,B]
3	#dcdt[2171.163674,C]
3	#dcdt[2206.436326,A]
3	#dcdt[2206.436326,B]
3	#dcdt[2206.436326,C]
3	#dcdt[2232.0,A]
3	#dcdt[2232.0,B]
3	#dcdt[2232.0,C]
3	#dcdt[2243.163674,A]
3	#dcdt[2243.163674,B]
3	#dcdt[2243.163674,C]
3	#dcdt[2278.436326,A]
3	#dcdt[2278.436326,B]
3	#dcdt[2278.436326,C]
3	#dcdt[2304.0,A]
3	#dcdt[2304.0,B]
3	#dcdt[2304.0,C]
3	#dcdt[2315.163674,A]
3	#dcdt[2315.163674,B]
3	#dcdt[2315.163674,C]
3	#dcdt[2350.436326,A]
3	#dcdt[2350.436326,B]
3	#dcdt[2350.436326,C]
3	#dcdt[2376.0,A]
3	#dcdt[2376.0,B]
3	#dcdt[2376.0,C]
3	#dcdt[2387.163674,A]
3	#dcdt[2387.163674,B]
3	#dcdt[2387.163674,C]
3	#dcdt[2422.436326,A]
3	#dcdt[2422.436326,B]
3	#dcdt[2422.436326,C]
3	#dcdt[2448.0,A]
3	#dcdt[2448.0,B]
3	#dcdt[2448.0,C]
3	#dcdt[2459.163674,A]
3	#dcdt[2459.163674,B]
3	#dcdt[2459.163674,C]
3	#dcdt[2494.436326,A]
3	#dcdt[2494.436326,B]
3	#dcdt[2494.436326,C]
3	#dcdt[2520.0,A]
3	#dcdt[2520.0,B]
3	#dcdt[2520.0,C]
3	#dcdt[2531.163674,A]
3	#dcdt[2531.163674,B]
3	#dcdt[2531.163674,C]
3	#dcdt[2566.436326,A]
3	#dcdt[2566.436326,B]
3	#dcdt[2566.436326,C]
3	#dcdt[2592.0,A]
3	#dcdt[2592.0,B]
3	#dcdt[2592.0,C]
3	#dcdt[2603.163674,A]
3	#dcdt[2603.163674,B]
3	#dcdt[2603.163674,C]
3	#dcdt[2638.436326,A]
3	#dcdt[2638.436326,B]
3	#dcdt[2638.436326,C]
3	#dcdt[2664.0,A]
3	#dcdt[2664.0,B]
3	#dcdt[2664.0,C]
3	#dcdt[2675.163674,A]
3	#dcdt[2675.163674,B]
3	#dcdt[2675.163674,C]
3	#dcdt[2710.436326,A]
3	#dcdt[2710.436326,B]
3	#dcdt[2710.436326,C]
3	#dcdt[2736.0,A]
3	#dcdt[2736.0,B]
3	#dcdt[2736.0,C]
3	#dcdt[2747.163674,A]
3	#dcdt[2747.163674,B]
3	#dcdt[2747.163674,C]
3	#dcdt[2782.436326,A]
3	#dcdt[2782.436326,B]
3	#dcdt[2782.436326,C]
3	#dcdt[2808.0,A]
3	#dcdt[2808.0,B]
3	#dcdt[2808.0,C]
3	#dcdt[2819.163674,A]
3	#dcdt[2819.163674,B]
3	#dcdt[2819.163674,C]
3	#dcdt[2854.436326,A]
3	#dcdt[2854.436326,B]
3	#dcdt[2854.436326,C]
3	#dcdt[2880.0,A]
3	#dcdt[2880.0,B]
3	#dcdt[2880.0,C]
3	#dcdt[2891.163674,A]
3	#dcdt[2891.163674,B]
3	#dcdt[2891.163674,C]
3	#dcdt[2926.436326,A]
3	#dcdt[2926.436326,B]
3	#dcdt[2926.436326,C]
3	#dcdt[2952.0,A]
3	#dcdt[2952.0,B]
3	#dcdt[2952.0,C]
3	#dcdt[2963.163674,A]
3	#dcdt[2963.163674,B]
3	#dcdt[2963.163674,C]
3	#dcdt[2998.436326,A]
3	#dcdt[2998.436326,B]
3	#dcdt[2998.436326,C]
3	#dcdt[3024.0,A]
3	#dcdt[3024.0,B]
3	#dcdt[3024.0,C]
3	#dcdt[3035.163674,A]
3	#dcdt[3035.163674,B]
3	#dcdt[3035.163674,C]
3	#dcdt[3070.436326,A]
3	#dcdt[3070.436326,B]
3	#dcdt[3070.436326,C]
3	#dcdt[3096.0,A]
3	#dcdt[3096.0,B]
3	#dcdt[3096.0,C]
3	#dcdt[3107.163674,A]
3	#dcdt[3107.163674,B]
3	#dcdt[3107.163674,C]
3	#dcdt[3142.436326,A]
3	#dcdt[3142.436326,B]
3	#dcdt[3142.436326,C]
3	#dcdt[3168.0,A]
3	#dcdt[3168.0,B]
3	#dcdt[3168.0,C]
3	#dcdt[3179.163674,A]
3	#dcdt[3179.163674,B]
3	#dcdt[3179.163674,C]
3	#dcdt[3214.436326,A]
3	#dcdt[3214.436326,B]
3	#dcdt[3214.436326,C]
3	#dcdt[3240.0,A]
3	#dcdt[3240.0,B]
3	#dcdt[3240.0,C]
3	#dcdt[3251.163674,A]
3	#dcdt[3251.163674,B]
3	#dcdt[3251.163674,C]
3	#dcdt[3286.436326,A]
3	#dcdt[3286.436326,B]
3	#dcdt[3286.436326,C]
3	#dcdt[3312.0,A]
3	#dcdt[3312.0,B]
3	#dcdt[3312.0,C]
3	#dcdt[3323.163674,A]
3	#dcdt[3323.163674,B]
3	#dcdt[3323.163674,C]
3	#dcdt[3358.436326,A]
3	#dcdt[3358.436326,B]
3	#dcdt[3358.436326,C]
3	#dcdt[3384.0,A]
3	#dcdt[3384.0,B]
3	#dcdt[3384.0,C]
3	#dcdt[3395.163674,A]
3	#dcdt[3395.163674,B]
3	#dcdt[3395.163674,C]
3	#dcdt[3430.436326,A]
3	#dcdt[3430.436326,B]
3	#dcdt[3430.436326,C]
3	#dcdt[3456.0,A]
3	#dcdt[3456.0,B]
3	#dcdt[3456.0,C]
3	#dcdt[3467.163674,A]
3	#dcdt[3467.163674,B]
3	#dcdt[3467.163674,C]
3	#dcdt[3502.436326,A]
3	#dcdt[3502.436326,B]
3	#dcdt[3502.436326,C]
3	#dcdt[3528.0,A]
3	#dcdt[3528.0,B]
3	#dcdt[3528.0,C]
3	#dcdt[3539.163674,A]
3	#dcdt[3539.163674,B]
3	#dcdt[3539.163674,C]
3	#dcdt[3574.436326,A]
3	#dcdt[3574.436326,B]
3	#dcdt[3574.436326,C]
3	#dcdt[3600,A]
3	#dcdt[3600,B]
3	#dcdt[3600,C]
k1207	#intermediate Jacobian column lengths
4
8
12
16
23
30
34
38
42
46
53
60
64
68
72
76
83
90
94
98
102
106
113
120
124
128
132
136
143
150
154
158
162
166
173
180
184
188
192
196
203
210
214
218
222
226
233
240
244
248
252
256
263
270
274
278
282
286
293
300
304
308
312
316
323
330
334
338
342
346
353
360
364
368
372
376
383
390
394
398
402
406
413
420
424
428
432
436
443
450
454
458
462
466
473
480
484
488
492
496
503
510
514
518
522
526
533
540
544
548
552
556
563
570
574
578
582
586
593
600
604
608
612
616
623
630
634
638
642
646
653
660
664
668
672
676
683
690
694
698
702
706
713
720
724
728
732
736
743
750
754
758
762
766
773
780
784
788
792
796
803
810
814
818
822
826
833
840
844
848
852
856
863
870
874
878
882
886
893
900
904
908
912
916
923
930
934
938
942
946
953
960
964
968
972
976
983
990
994
998
1002
1006
1013
1020
1024
1028
1032
1036
1043
1050
1054
1058
1062
1066
1073
1080
1084
1088
1092
1096
1103
1110
1114
1118
1122
1126
1133
1140
1144
1148
1152
1156
1163
1170
1174
1178
1182
1186
1193
1200
1204
1208
1212
1216
1223
1230
1234
1238
1242
1246
1253
1260
1264
1268
1272
1276
1283
1290
1294
1298
1302
1306
1313
1320
1324
1328
1332
1336
1343
1350
1354
1358
1362
1366
1373
1380
1384
1388
1392
1396
1403
1410
1414
1418
1422
1426
1433
1440
1444
1448
1452
1456
1463
1470
1474
1478
1482
1486
1490
1494
1646
1797
1799
1802
1805
1811
1814
1817
1823
1826
1829
1835
1838
1841
1847
1850
1853
1859
1862
1865
1871
1874
1877
1883
1886
1889
1895
1898
1901
1907
1910
1913
1919
1922
1925
1931
1934
1937
1943
1946
1949
1955
1958
1961
1967
1970
1973
1979
1982
1985
1991
1994
1997
2003
2006
2009
2015
2018
2021
2027
2030
2033
2039
2042
2045
2051
2054
2057
2063
2066
2069
2075
2078
2081
2087
2090
2093
2099
2102
2105
2111
2114
2117
2123
2126
2129
2135
2138
2141
2147
2150
2153
2159
2162
2165
2171
2174
2177
2183
2186
2189
2195
2198
2201
2207
2210
2213
2219
2222
2225
2231
2234
2237
2243
2246
2249
2255
2258
2261
2267
2270
2273
2279
2282
2285
2291
2294
2297
2303
2306
2309
2315
2318
2321
2327
2330
2333
2339
2342
2345
2351
2354
2357
2363
2366
2369
2375
2378
2381
2387
2390
2393
2396
2399
2402
2405
2408
2411
2414
2417
2420
2423
2426
2429
2432
2435
2438
2441
2444
2447
2450
2453
2456
2459
2462
2465
2468
2471
2474
2477
2480
2483
2486
2489
2492
2495
2498
2501
2504
2507
2510
2513
2516
2519
2522
2525
2528
2531
2534
2537
2540
2543
2546
2549
2552
2555
2558
2561
2564
2567
2570
2573
2576
2579
2582
2585
2588
2591
2594
2597
2600
2603
2606
2609
2612
2615
2618
2621
2624
2627
2630
2633
2636
2639
2642
2645
2648
2651
2654
2657
2660
2663
2666
2669
2672
2675
2678
2681
2684
2687
2690
2693
2696
2699
2702
2705
2708
2711
2714
2717
2720
2723
2726
2729
2732
2735
2738
2741
2744
2747
2750
2753
2756
2759
2762
2765
2768
2771
2774
2777
2780
2783
2786
2789
2792
2795
2798
2801
2804
2807
2810
2813
2816
2819
2822
2825
2828
2831
2834
2837
2840
2843
2846
2849
2852
2855
2858
2861
2864
2867
2870
2873
2876
2879
2882
2885
2888
2891
2894
2897
2900
2903
2906
2909
2912
2915
2918
2921
2924
2927
2930
2933
2936
2939
2942
2945
2948
2951
2954
2957
2960
2963
2966
2969
2972
2975
2978
2981
2984
2987
2990
2993
2996
2999
3002
3005
3008
3011
3014
3017
3020
3023
3026
3029
3032
3035
3038
3041
3044
3047
3050
3053
3056
3059
3062
3065
3068
3071
3074
3077
3080
3083
3086
3089
3092
3095
3098
3101
3104
3107
3110
3113
3116
3119
3122
3125
3128
3131
3134
3137
3140
3143
3146
3149
3152
3155
3158
3161
3164
3167
3170
3173
3176
3179
3182
3185
3188
3191
3194
3197
3200
3203
3206
3209
3212
3215
3218
3221
3224
3227
3230
3233
3236
3239
3242
3245
3248
3251
3254
3257
3260
3263
3266
3269
3272
3275
3278
3281
3284
3287
3290
3293
3296
3299
3302
3303
3304
3305
3307
3309
3311
3313
3315
3317
3319
3321
3323
3325
3327
3329
3331
3333
3335
3337
3339
3341
3343
3345
3347
3349
3351
3353
3355
3357
3359
3361
3363
3365
3367
3369
3371
3373
3375
3377
3379
3381
3383
3385
3387
3389
3391
3393
3395
3397
3399
3401
3403
3405
3407
3409
3411
3413
3415
3417
3419
3421
3423
3425
3427
3429
3431
3433
3435
3437
3439
3441
3443
3445
3447
3449
3451
3453
3455
3457
3459
3461
3463
3465
3467
3469
3471
3473
3475
3477
3479
3481
3483
3485
3487
3489
3491
3493
3495
3497
3499
3501
3503
3505
3507
3509
3511
3513
3515
3517
3519
3521
3523
3525
3527
3529
3531
3533
3535
3537
3539
3541
3543
3545
3547
3549
3551
3553
3555
3557
3559
3561
3563
3565
3567
3569
3571
3573
3575
3577
3579
3581
3583
3585
3587
3589
3591
3593
3595
3597
3599
3601
3603
3605
3607
3609
3611
3613
3615
3617
3619
3621
3623
3625
3627
3629
3631
3633
3635
3637
3639
3641
3643
3645
3647
3649
3651
3653
3655
3657
3659
3661
3663
3665
3667
3669
3671
3673
3675
3677
3679
3681
3683
3685
3687
3689
3691
3693
3695
3697
3699
3701
3703
3705
3707
3709
3711
3713
3715
3717
3719
3721
3723
3725
3727
3729
3731
3733
3735
3737
3739
3741
3743
3745
3747
3749
3751
3753
3755
3757
3759
3761
3763
3765
3767
3769
3771
3773
3775
3777
3779
3781
3783
3785
3787
3789
3791
3793
3795
3797
3799
3801
3803
3805
3807
3809
3811
3813
3815
3817
3819
3821
3823
3825
3827
3829
3831
3833
3835
3837
3839
3841
3843
3845
3847
3849
3851
3853
3855
3857
3859
3861
3863
3865
3867
3869
3871
3873
3875
3877
3879
3881
3883
3885
3887
3889
3891
3893
3895
3897
3899
3901
3903
3905
3907
3909
3911
3913
3915
3917
3919
3921
3923
3925
3927
3929
3931
3933
3935
3937
3939
3941
3943
3945
3947
3949
3951
3953
3955
3957
3959
3961
3963
3965
3967
3969
3971
3973
3975
3977
3979
3981
3983
3985
3987
3989
3991
3993
3995
3997
3999
4001
4003
4005
4007
4009
4011
4013
4015
4017
4019
4021
4023
4025
4027
4029
4031
4033
4035
4037
4039
4041
4043
4045
4047
4049
4051
4053
4055
4057
4059
4061
4063
4065
4067
4069
4071
4073
4075
4077
4079
4081
4083
4085
4087
4089
4091
4093
4095
4097
4099
4101
4103
4105
4107
4109
4111
4113
4115
4117
4119
4121
4123
4125
4127
4129
4131
4133
4135
4137
4139
4141
4143
4145
4147
4149
4151
4153
4155
4157
4159
4161
4163
4165
4167
4169
4171
4173
4175
4177
4179
4181
4183
4185
4187
4189
4191
4193
4195
4197
4199
4201
4203
J0 3	#reaction_rate[11.163674,AtoB]
0 0
300 0
455 1
J1 3	#reaction_rate[11.163674,BtoC]
1 0
301 0
456 1
J2 3	#reaction_rate[46.436326,AtoB]
2 0
300 0
457 1
J3 3	#reaction_rate[46.436326,BtoC]
3 0
301 0
458 1
J4 3	#reaction_rate[72.0,AtoB]
4 0
300 0
459 1
J5 3	#reaction_rate[72.0,BtoC]
5 0
301 0
460 1
J6 3	#reaction_rate[83.163674,AtoB]
6 0
300 0
461 1
J7 3	#reaction_rate[83.163674,BtoC]
7 0
301 0
462 1
J8 3	#reaction_rate[118.436326,AtoB]
8 0
300 0
463 1
J9 3	#reaction_rate[118.436326,BtoC]
9 0
301 0
464 1
J10 3	#reaction_rate[144.0,AtoB]
10 0
300 0
465 1
J11 3	#reaction_rate[144.0,BtoC]
11 0
301 0
466 1
J12 3	#reaction_rate[155.163674,AtoB]
12 0
300 0
467 1
J13 3	#reaction_rate[155.163674,BtoC]
13 0
301 0
468 1
J14 3	#reaction_rate[190.436326,AtoB]
14 0
300 0
469 1
J15 3	#reaction_rate[190.436326,BtoC]
15 0
301 0
470 1
J16 3	#reaction_rate[216.0,AtoB]
16 0
300 0
471 1
J17 3	#reaction_rate[216.0,BtoC]
17 0
301 0
472 1
J18 3	#reaction_rate[227.163674,AtoB]
18 0
300 0
473 1
J19 3	#reaction_rate[227.163674,BtoC]
19 0
301 0
474 1
J20 3	#reaction_rate[262.436326,AtoB]
20 0
300 0
475 1
J21 3	#reaction_rate[262.436326,BtoC]
21 0
301 0
476 1
J22 3	#reaction_rate[288.0,AtoB]
22 0
300 0
477 1
J23 3	#reaction_rate[288.0,BtoC]
23 0
301 0
478 1
J24 3	#reaction_rate[299.163674,AtoB]
24 0
300 0
479 1
J25 3	#reaction_rate[299.163674,BtoC]
25 0
301 0
480 1
J26 3	#reaction_rate[334.436326,AtoB]
26 0
300 0
481 1
J27 3	#reaction_rate[334.436326,BtoC]
27 0
301 0
482 1
J28 3	#reaction_rate[360.0,AtoB]
28 0
300 0
483 1
J29 3	#reaction_rate[360.0,BtoC]
29 0
301 0
484 1
J30 3	#reaction_rate[371.163674,AtoB]
30 0
300 0
485 1
J31 3	#reaction_rate[371.163674,BtoC]
31 0
301 0
486 1
J32 3	#reaction_rate[406.436326,AtoB]
32 0
300 0
487 1
J33 3	#reaction_rate[406.436326,BtoC]
33 0
301 0
488 1
J34 3	#reaction_rate[432.0,AtoB]
34 0
300 0
489 1
J35 3	#reaction_rate[432.0,BtoC]
35 0
301 0
490 1
J36 3	#reaction_rate[443.163674,AtoB]
36 0
300 0
491 1
J37 3	#reaction_rate[443.163674,BtoC]
37 0
301 0
492 1
J38 3	#reaction_rate[478.436326,AtoB]
38 0
300 0
493 1
J39 3	#reaction_rate[478.436326,BtoC]
39 0
301 0
494 1
J40 3	#reaction_rate[504.0,AtoB]
40 0
300 0
495 1
J41 3	#reaction_rate[504.0,BtoC]
41 0
301 0
496 1
J42 3	#reaction_rate[515.163674,AtoB]
42 0
300 0
497 1
J43 3	#reaction_rate[515.163674,BtoC]
43 0
301 0
498 1
J44 3	#reaction_rate[550.436326,AtoB]
44 0
300 0
499 1
J45 3	#reaction_rate[550.436326,BtoC]
45 0
301 0
500 1
J46 3	#reaction_rate[576.0,AtoB]
46 0
300 0
501 1
J47 3	#reaction_rate[576.0,BtoC]
47 0
301 0
502 1
J48 3	#reaction_rate[587.163674,AtoB]
48 0
300 0
503 1
J49 3	#reaction_rate[587.163674,BtoC]
49 0
301 0
504 1
J50 3	#reaction_rate[622.436326,AtoB]
50 0
300 0
505 1
J51 3	#reaction_rate[622.436326,BtoC]
51 0
301 0
506 1
J52 3	#reaction_rate[648.0,AtoB]
52 0
300 0
507 1
J53 3	#reaction_rate[648.0,BtoC]
53 0
301 0
508 1
J54 3	#reaction_rate[659.163674,AtoB]
54 0
300 0
509 1
J55 3	#reaction_rate[659.163674,BtoC]
55 0
301 0
510 1
J56 3	#reaction_rate[694.436326,AtoB]
56 0
300 0
511 1
J57 3	#reaction_rate[694.436326,BtoC]
57 0
301 0
512 1
J58 3	#reaction_rate[720.0,AtoB]
58 0
300 0
513 1
J59 3	#reaction_rate[720.0,BtoC]
59 0
301 0
514 1
J60 3	#reaction_rate[731.163674,AtoB]
60 0
300 0
515 1
J61 3	#reaction_rate[731.163674,BtoC]
61 0
301 0
516 1
J62 3	#reaction_rate[766.436326,AtoB]
62 0
300 0
517 1
J63 3	#reaction_rate[766.436326,BtoC]
63 0
301 0
518 1
J64 3	#reaction_rate[792.0,AtoB]
64 0
300 0
519 1
J65 3	#reaction_rate[792.0,BtoC]
65 0
301 0
520 1
J66 3	#reaction_rate[803.163674,AtoB]
66 0
300 0
521 1
J67 3	#reaction_rate[803.163674,BtoC]
67 0
301 0
522 1
J68 3	#reaction_rate[838.436326,AtoB]
68 0
300 0
523 1
J69 3	#reaction_rate[838.436326,BtoC]
69 0
301 0
524 1
J70 3	#reaction_rate[864.0,AtoB]
70 0
300 0
525 1
J71 3	#reaction_rate[864.0,BtoC]
71 0
301 0
526 1
J72 3	#reaction_rate[875.163674,AtoB]
72 0
300 0
527 1
J73 3	#reaction_rate[875.163674,BtoC]
73 0
301 0
528 1
J74 3	#reaction_rate[910.436326,AtoB]
74 0
300 0
529 1
J75 3	#reaction_rate[910.436326,BtoC]
75 0
301 0
530 1
J76 3	#reaction_rate[936.0,AtoB]
76 0
300 0
531 1
J77 3	#reaction_rate[936.0,BtoC]
77 0
301 0
532 1
J78 3	#reaction_rate[947.163674,AtoB]
78 0
300 0
533 1
J79 3	#reaction_rate[947.163674,BtoC]
79 0
301 0
534 1
J80 3	#reaction_rate[982.436326,AtoB]
80 0
300 0
535 1
J81 3	#reaction_rate[982.436326,BtoC]
81 0
301 0
536 1
J82 3	#reaction_rate[1008.0,AtoB]
82 0
300 0
537 1
J83 3	#reaction_rate[1008.0,BtoC]
83 0
301 0
538 1
J84 3	#reaction_rate[1019.163674,AtoB]
84 0
300 0
539 1
J85 3	#reaction_rate[1019.163674,BtoC]
85 0
301 0
540 1
J86 3	#reaction_rate[1054.436326,AtoB]
86 0
300 0
541 1
J87 3	#reaction_rate[1054.436326,BtoC]
87 0
301 0
542 1
J88 3	#reaction_rate[1080.0,AtoB]
88 0
300 0
543 1
J89 3	#reaction_rate[1080.0,BtoC]
89 0
301 0
544 1
J90 3	#reaction_rate[1091.163674,AtoB]
90 0
300 0
545 1
J91 3	#reaction_rate[1091.163674,BtoC]
91 0
301 0
546 1
J92 3	#reaction_rate[1126.436326,AtoB]
92 0
300 0
547 1
J93 3	#reaction_rate[1126.436326,BtoC]
93 0
301 0
548 1
J94 3	#reaction_rate[1152.0,AtoB]
94 0
300 0
549 1
J95 3	#reaction_rate[1152.0,BtoC]
95 0
301 0
550 1
J96 3	#reaction_rate[1163.163674,AtoB]
96 0
300 0
551 1
J97 3	#reaction_rate[1163.163674,BtoC]
97 0
301 0
552 1
J98 3	#reaction_rate[1198.436326,AtoB]
98 0
300 0
553 1
J99 3	#reaction_rate[1198.436326,BtoC]
99 0
301 0
554 1
J100 3	#reaction_rate[1224.0,AtoB]
100 0
300 0
555 1
J101 3	#reaction_rate[1224.0,BtoC]
101 0
301 0
556 1
J102 3	#reaction_rate[1235.163674,AtoB]
102 0
300 0
557 1
J103 3	#reaction_rate[1235.163674,BtoC]
103 0
301 0
558 1
J104 3	#reaction_rate[1270.436326,AtoB]
104 0
300 0
559 1
J105 3	#reaction_rate[1270.436326,BtoC]
105 0
301 0
560 1
J106 3	#reaction_rate[1296.0,AtoB]
106 0
300 0
561 1
J107 3	#reaction_rate[1296.0,BtoC]
107 0
301 0
562 1
J108 3	#reaction_rate[1307.163674,AtoB]
108 0
300 0
563 1
J109 3	#reaction_rate[1307.163674,BtoC]
109 0
301 0
564 1
J110 3	#reaction_rate[1342.436326,AtoB]
110 0
300 0
565 1
J111 3	#reaction_rate[1342.436326,BtoC]
111 0
301 0
566 1
J112 3	#reaction_rate[1368.0,AtoB]
112 0
300 0
567 1
J113 3	#reaction_rate[1368.0,BtoC]
113 0
301 0
568 1
J114 3	#reaction_rate[1379.163674,AtoB]
114 0
300 0
569 1
J115 3	#reaction_rate[1379.163674,BtoC]
115 0
301 0
570 1
J116 3	#reaction_rate[1414.436326,AtoB]
116 0
300 0
571 1
J117 3	#reaction_rate[1414.436326,BtoC]
117 0
301 0
572 1
J118 3	#reaction_rate[1440.0,AtoB]
118 0
300 0
573 1
J119 3	#reaction_rate[1440.0,BtoC]
119 0
301 0
574 1
J120 3	#reaction_rate[1451.163674,AtoB]
120 0
300 0
575 1
J121 3	#reaction_rate[1451.163674,BtoC]
121 0
301 0
576 1
J122 3	#reaction_rate[1486.436326,AtoB]
122 0
300 0
577 1
J123 3	#reaction_rate[1486.436326,BtoC]
123 0
301 0
578 1
J124 3	#reaction_rate[1512.0,AtoB]
124 0
300 0
579 1
J125 3	#reaction_rate[1512.0,BtoC]
125 0
301 0
580 1
J126 3	#reaction_rate[1523.163674,AtoB]
126 0
300 0
581 1
J127 3	#reaction_rate[1523.163674,BtoC]
127 0
301 0
582 1
J128 3	#reaction_rate[1558.436326,AtoB]
128 0
300 0
583 1
J129 3	#reaction_rate[1558.436326,BtoC]
129 0
301 0
584 1
J130 3	#reaction_rate[1584.0,AtoB]
130 0
300 0
585 1
J131 3	#reaction_rate[1584.0,BtoC]
131 0
301 0
586 1
J132 3	#reaction_rate[1595.163674,AtoB]
132 0
300 0
587 1
J133 3	#reaction_rate[1595.163674,BtoC]
133 0
301 0
588 1
J134 3	#reaction_rate[1630.436326,AtoB]
134 0
300 0
589 1
J135 3	#reaction_rate[1630.436326,BtoC]
135 0
301 0
590 1
J136 3	#reaction_rate[1656.0,AtoB]
136 0
300 0
591 1
J137 3	#reaction_rate[1656.0,BtoC]
137 0
301 0
592 1
J138 3	#reaction_rate[1667.163674,AtoB]
138 0
300 0
593 1
J139 3	#reaction_rate[1667.163674,BtoC]
139 0
301 0
594 1
J140 3	#reaction_rate[1702.436326,AtoB]
140 0
300 0
595 1
J141 3	#reaction_rate[1702.436326,BtoC]
141 0
301 0
596 1
J142 3	#reaction_rate[1728.0,AtoB]
142 0
300 0
597 1
J143 3	#reaction_rate[1728.0,BtoC]
143 0
301 0
598 1
J144 3	#reaction_rate[1739.163674,AtoB]
144 0
300 0
599 1
J145 3	#reaction_rate[1739.163674,BtoC]
145 0
301 0
600 1
J146 3	#reaction_rate[1774.436326,AtoB]
146 0
300 0
601 1
J147 3	#reaction_rate[1774.436326,BtoC]
147 0
301 0
602 1
J148 3	#reaction_rate[1800.0,AtoB]
148 0
300 0
603 1
J149 3	#reaction_rate[1800.0,BtoC]
149 0
301 0
604 1
J150 3	#reaction_rate[1811.163674,AtoB]
150 0
300 0
605 1
J151 3	#reaction_rate[1811.163674,BtoC]
151 0
301 0
606 1
J152 3	#reaction_rate[1846.436326,AtoB]
152 0
300 0
607 1
J153 3	#reaction_rate[1846.436326,BtoC]
153 0
301 0
608 1
J154 3	#reaction_rate[1872.0,AtoB]
154 0
300 0
609 1
J155 3	#reaction_rate[1872.0,BtoC]
155 0
301 0
610 1
J156 3	#reaction_rate[1883.163674,AtoB]
156 0
300 0
611 1
J157 3	#reaction_rate[1883.163674,BtoC]
157 0
301 0
612 1
J158 3	#reaction_rate[1918.436326,AtoB]
158 0
300 0
613 1
J159 3	#reaction_rate[1918.436326,BtoC]
159 0
301 0
614 1
J160 3	#reaction_rate[1944.0,AtoB]
160 0
300 0
615 1
J161 3	#reaction_rate[1944.0,BtoC]
161 0
301 0
616 1
J162 3	#reaction_rate[1955.163674,AtoB]
162 0
300 0
617 1
J163 3	#reaction_rate[1955.163674,BtoC]
163 0
301 0
618 1
J164 3	#reaction_rate[1990.436326,AtoB]
164 0
300 0
619 1
J165 3	#reaction_rate[1990.436326,BtoC]
165 0
301 0
620 1
J166 3	#reaction_rate[2016.0,AtoB]
166 0
300 0
621 1
J167 3	#reaction_rate[2016.0,BtoC]
167 0
301 0
622 1
J168 3	#reaction_rate[2027.163674,AtoB]
168 0
300 0
623 1
J169 3	#reaction_rate[2027.163674,BtoC]
169 0
301 0
624 1
J170 3	#reaction_rate[2062.436326,AtoB]
170 0
300 0
625 1
J171 3	#reaction_rate[2062.436326,BtoC]
171 0
301 0
626 1
J172 3	#reaction_rate[2088.0,AtoB]
172 0
300 0
627 1
J173 3	#reaction_rate[2088.0,BtoC]
173 0
301 0
628 1
J174 3	#reaction_rate[2099.163674,AtoB]
174 0
300 0
629 1
J175 3	#reaction_rate[2099.163674,BtoC]
175 0
301 0
630 1
J176 3	#reaction_rate[2134.436326,AtoB]
176 0
300 0
631 1
J177 3	#reaction_rate[2134.436326,BtoC]
177 0
301 0
632 1
J178 3	#reaction_rate[2160.0,AtoB]
178 0
300 0
633 1
J179 3	#reaction_rate[2160.0,BtoC]
179 0
301 0
634 1
J180 3	#reaction_rate[2171.163674,AtoB]
180 0
300 0
635 1
J181 3	#reaction_rate[2171.163674,BtoC]
181 0
301 0
636 1
J182 3	#reaction_rate[2206.436326,AtoB]
182 0
300 0
637 1
J183 3	#reaction_rate[2206.436326,BtoC]
183 0
301 0
638 1
J184 3	#reaction_rate[2232.0,AtoB]
184 0
300 0
639 1
J185 3	#reaction_rate[2232.0,BtoC]
185 0
301 0
640 1
J186 3	#reaction_rate[2243.163674,AtoB]
186 0
300 0
641 1
J187 3	#reaction_rate[2243.163674,BtoC]
187 0
301 0
642 1
J188 3	#reaction_rate[2278.436326,AtoB]
188 0
300 0
643 1
J189 3	#reaction_rate[2278.436326,BtoC]
189 0
301 0
644 1
J190 3	#reaction_rate[2304.0,AtoB]
190 0
300 0
645 1
J191 3	#reaction_rate[2304.0,BtoC]
191 0
301 0
646 1
J192 3	#reaction_rate[2315.163674,AtoB]
192 0
300 0
647 1
J193 3	#reaction_rate[2315.163674,BtoC]
193 0
301 0
648 1
J194 3	#reaction_rate[2350.436326,AtoB]
194 0
300 0
649 1
J195 3	#reaction_rate[2350.436326,BtoC]
195 0
301 0
650 1
J196 3	#reaction_rate[2376.0,AtoB]
196 0
300 0
651 1
J197 3	#reaction_rate[2376.0,BtoC]
197 0
301 0
652 1
J198 3	#reaction_rate[2387.163674,AtoB]
198 0
300 0
653 1
J199 3	#reaction_rate[2387.163674,BtoC]
199 0
301 0
654 1
J200 3	#reaction_rate[2422.436326,AtoB]
200 0
300 0
655 1
J201 3	#reaction_rate[2422.436326,BtoC]
201 0
301 0
656 1
J202 3	#reaction_rate[2448.0,AtoB]
202 0
300 0
657 1
J203 3	#reaction_rate[2448.0,BtoC]
203 0
301 0
658 1
J204 3	#reaction_rate[2459.163674,AtoB]
204 0
300 0
659 1
J205 3	#reaction_rate[2459.163674,BtoC]
205 0
301 0
660 1
J206 3	#reaction_rate[2494.436326,AtoB]
206 0
300 0
661 1
J207 3	#reaction_rate[2494.436326,BtoC]
207 0
301 0
662 1
J208 3	#reaction_rate[2520.0,AtoB]
208 0
300 0
663 1
J209 3	#reaction_rate[2520.0,BtoC]
209 0
301 0
664 1
J210 3	#reaction_rate[2531.163674,AtoB]
210 0
300 0
665 1
J211 3	#reaction_rate[2531.163674,BtoC]
211 0
301 0
666 1
J212 3	#reaction_rate[2566.436326,AtoB]
212 0
300 0
667 1
J213 3	#reaction_rate[2566.436326,BtoC]
213 0
301 0
668 1
J214 3	#reaction_rate[2592.0,AtoB]
214 0
300 0
669 1
J215 3	#reaction_rate[2592.0,BtoC]
215 0
301 0
670 1
J216 3	#reaction_rate[2603.163674,AtoB]
216 0
300 0
671 1
J217 3	#reaction_rate[2603.163674,BtoC]
217 0
301 0
672 1
J218 3	#reaction_rate[2638.436326,AtoB]
218 0
300 0
673 1
J219 3	#reaction_rate[2638.436326,BtoC]
219 0
301 0
674 1
J220 3	#reaction_rate[2664.0,AtoB]
220 0
300 0
675 1
J221 3	#reaction_rate[2664.0,BtoC]
221 0
301 0
676 1
J222 3	#reaction_rate[2675.163674,AtoB]
222 0
300 0
677 1
J223 3	#reaction_rate[2675.163674,BtoC]
223 0
301 0
678 1
J224 3	#reaction_rate[2710.436326,AtoB]
224 0
300 0
679 1
J225 3	#reaction_rate[2710.436326,BtoC]
225 0
301 0
680 1
J226 3	#reaction_rate[2736.0,AtoB]
226 0
300 0
681 1
J227 3	#reaction_rate[2736.0,BtoC]
227 0
301 0
682 1
J228 3	#reaction_rate[2747.163674,AtoB]
228 0
300 0
683 1
J229 3	#reaction_rate[2747.163674,BtoC]
229 0
301 0
684 1
J230 3	#reaction_rate[2782.436326,AtoB]
230 0
300 0
685 1
J231 3	#reaction_rate[2782.436326,BtoC]
231 0
301 0
686 1
J232 3	#reaction_rate[2808.0,AtoB]
232 0
300 0
687 1
J233 3	#reaction_rate[2808.0,BtoC]
233 0
301 0
688 1
J234 3	#reaction_rate[2819.163674,AtoB]
234 0
300 0
689 1
J235 3	#reaction_rate[2819.163674,BtoC]
235 0
301 0
690 1
J236 3	#reaction_rate[2854.436326,AtoB]
236 0
300 0
691 1
J237 3	#reaction_rate[2854.436326,BtoC]
237 0
301 0
692 1
J238 3	#reaction_rate[2880.0,AtoB]
238 0
300 0
693 1
J239 3	#reaction_rate[2880.0,BtoC]
239 0
301 0
694 1
J240 3	#reaction_rate[2891.163674,AtoB]
240 0
300 0
695 1
J241 3	#reaction_rate[2891.163674,BtoC]
241 0
301 0
696 1
J242 3	#reaction_rate[2926.436326,AtoB]
242 0
300 0
697 1
J243 3	#reaction_rate[2926.436326,BtoC]
243 0
301 0
698 1
J244 3	#reaction_rate[2952.0,AtoB]
244 0
300 0
699 1
J245 3	#reaction_rate[2952.0,BtoC]
245 0
301 0
700 1
J246 3	#reaction_rate[2963.163674,AtoB]
246 0
300 0
701 1
J247 3	#reaction_rate[2963.163674,BtoC]
247 0
301 0
702 1
J248 3	#reaction_rate[2998.436326,AtoB]
248 0
300 0
703 1
J249 3	#reaction_rate[2998.436326,BtoC]
249 0
301 0
704 1
J250 3	#reaction_rate[3024.0,AtoB]
250 0
300 0
705 1
J251 3	#reaction_rate[3024.0,BtoC]
251 0
301 0
706 1
J252 3	#reaction_rate[3035.163674,AtoB]
252 0
300 0
707 1
J253 3	#reaction_rate[3035.163674,BtoC]
253 0
301 0
708 1
J254 3	#reaction_rate[3070.436326,AtoB]
254 0
300 0
709 1
J255 3	#reaction_rate[3070.436326,BtoC]
255 0
301 0
710 1
J256 3	#reaction_rate[3096.0,AtoB]
256 0
300 0
711 1
J257 3	#reaction_rate[3096.0,BtoC]
257 0
301 0
712 1
J258 3	#reaction_rate[3107.163674,AtoB]
258 0
300 0
713 1
J259 3	#reaction_rate[3107.163674,BtoC]
259 0
301 0
714 1
J260 3	#reaction_rate[3142.436326,AtoB]
260 0
300 0
715 1
J261 3	#reaction_rate[3142.436326,BtoC]
261 0
301 0
716 1
J262 3	#reaction_rate[3168.0,AtoB]
262 0
300 0
717 1
J263 3	#reaction_rate[3168.0,BtoC]
263 0
301 0
718 1
J264 3	#reaction_rate[3179.163674,AtoB]
264 0
300 0
719 1
J265 3	#reaction_rate[3179.163674,BtoC]
265 0
301 0
720 1
J266 3	#reaction_rate[3214.436326,AtoB]
266 0
300 0
721 1
J267 3	#reaction_rate[3214.436326,BtoC]
267 0
301 0
722 1
J268 3	#reaction_rate[3240.0,AtoB]
268 0
300 0
723 1
J269 3	#reaction_rate[3240.0,BtoC]
269 0
301 0
724 1
J270 3	#reaction_rate[3251.163674,AtoB]
270 0
300 0
725 1
J271 3	#reaction_rate[3251.163674,BtoC]
271 0
301 0
726 1
J272 3	#reaction_rate[3286.436326,AtoB]
272 0
300 0
727 1
J273 3	#reaction_rate[3286.436326,BtoC]
273 0
301 0
728 1
J274 3	#reaction_rate[3312.0,AtoB]
274 0
300 0
729 1
J275 3	#reaction_rate[3312.0,BtoC]
275 0
301 0
730 1
J276 3	#reaction_rate[3323.163674,AtoB]
276 0
300 0
731 1
J277 3	#reaction_rate[3323.163674,BtoC]
277 0
301 0
732 1
J278 3	#reaction_rate[3358.436326,AtoB]
278 0
300 0
733 1
J279 3	#reaction_rate[3358.436326,BtoC]
279 0
301 0
734 1
J280 3	#reaction_rate[3384.0,AtoB]
280 0
300 0
735 1
J281 3	#reaction_rate[3384.0,BtoC]
281 0
301 0
736 1
J282 3	#reaction_rate[3395.163674,AtoB]
282 0
300 0
737 1
J283 3	#reaction_rate[3395.163674,BtoC]
283 0
301 0
738 1
J284 3	#reaction_rate[3430.436326,AtoB]
284 0
300 0
739 1
J285 3	#reaction_rate[3430.436326,BtoC]
285 0
301 0
740 1
J286 3	#reaction_rate[3456.0,AtoB]
286 0
300 0
741 1
J287 3	#reaction_rate[3456.0,BtoC]
287 0
301 0
742 1
J288 3	#reaction_rate[3467.163674,AtoB]
288 0
300 0
743 1
J289 3	#reaction_rate[3467.163674,BtoC]
289 0
301 0
744 1
J290 3	#reaction_rate[3502.436326,AtoB]
290 0
300 0
745 1
J291 3	#reaction_rate[3502.436326,BtoC]
291 0
301 0
746 1
J292 3	#reaction_rate[3528.0,AtoB]
292 0
300 0
747 1
J293 3	#reaction_rate[3528.0,BtoC]
293 0
301 0
748 1
J294 3	#reaction_rate[3539.163674,AtoB]
294 0
300 0
749 1
J295 3	#reaction_rate[3539.163674,BtoC]
295 0
301 0
750 1
J296 3	#reaction_rate[3574.436326,AtoB]
296 0
300 0
751 1
J297 3	#reaction_rate[3574.436326,BtoC]
297 0
301 0
752 1
J298 3	#reaction_rate[3600,AtoB]
298 0
300 0
753 1
J299 3	#reaction_rate[3600,BtoC]
299 0
301 0
754 1
J300 2	#compute_k[1]
300 1
302 0
J301 2	#compute_k[2]
301 1
302 0
J302 2	#reaction_rate[0,AtoB]
300 -1
453 1
J303 1	#reaction_rate[0,BtoC]
454 1
J304 2	#stoichiometry[0,A]
453 2.0
755 1
J305 3	#stoichiometry[0,B]
453 -1
454 1
756 1
J306 2	#stoichiometry[0,C]
454 -1
757 1
J307 2	#stoichiometry[11.163674,A]
455 2.0
758 1
J308 3	#stoichiometry[11.163674,B]
455 -1
456 1
759 1
J309 2	#stoichiometry[11.163674,C]
456 -1
760 1
J310 2	#stoichiometry[46.436326,A]
457 2.0
761 1
J311 3	#stoichiometry[46.436326,B]
457 -1
458 1
762 1
J312 2	#stoichiometry[46.436326,C]
458 -1
763 1
J313 2	#stoichiometry[72.0,A]
459 2.0
764 1
J314 3	#stoichiometry[72.0,B]
459 -1
460 1
765 1
J315 2	#stoichiometry[72.0,C]
460 -1
766 1
J316 2	#stoichiometry[83.163674,A]
461 2.0
767 1
J317 3	#stoichiometry[83.163674,B]
461 -1
462 1
768 1
J318 2	#stoichiometry[83.163674,C]
462 -1
769 1
J319 2	#stoichiometry[118.436326,A]
463 2.0
770 1
J320 3	#stoichiometry[118.436326,B]
463 -1
464 1
771 1
J321 2	#stoichiometry[118.436326,C]
464 -1
772 1
J322 2	#stoichiometry[144.0,A]
465 2.0
773 1
J323 3	#stoichiometry[144.0,B]
465 -1
466 1
774 1
J324 2	#stoichiometry[144.0,C]
466 -1
775 1
J325 2	#stoichiometry[155.163674,A]
467 2.0
776 1
J326 3	#stoichiometry[155.163674,B]
467 -1
468 1
777 1
J327 2	#stoichiometry[155.163674,C]
468 -1
778 1
J328 2	#stoichiometry[190.436326,A]
469 2.0
779 1
J329 3	#stoichiometry[190.436326,B]
469 -1
470 1
780 1
J330 2	#stoichiometry[190.436326,C]
470 -1
781 1
J331 2	#stoichiometry[216.0,A]
471 2.0
782 1
J332 3	#stoichiometry[216.0,B]
471 -1
472 1
783 1
J333 2	#stoichiometry[216.0,C]
472 -1
784 1
J334 2	#stoichiometry[227.163674,A]
473 2.0
785 1
J335 3	#stoichiometry[227.163674,B]
473 -1
474 1
786 1
J336 2	#stoichiometry[227.163674,C]
474 -1
787 1
J337 2	#stoichiometry[262.436326,A]
475 2.0
788 1
J338 3	#stoichiometry[262.436326,B]
475 -1
476 1
789 1
J339 2	#stoichiometry[262.436326,C]
476 -1
790 1
J340 2	#stoichiometry[288.0,A]
477 2.0
791 1
J341 3	#stoichiometry[288.0,B]
477 -1
478 1
792 1
J342 2	#stoichiometry[288.0,C]
478 -1
793 1
J343 2	#stoichiometry[299.163674,A]
479 2.0
794 1
J344 3	#stoichiometry[299.163674,B]
479 -1
480 1
795 1
J345 2	#stoichiometry[299.163674,C]
480 -1
796 1
J346 2	#stoichiometry[334.436326,A]
481 2.0
797 1
J347 3	#stoichiometry[334.436326,B]
481 -1
482 1
798 1
J348 2	#stoichiometry[334.436326,C]
482 -1
799 1
J349 2	#stoichiometry[360.0,A]
483 2.0
800 1
J350 3	#stoichiometry[360.0,B]
483 -1
484 1
801 1
J351 2	#stoichiometry[360.0,C]
484 -1
802 1
J352 2	#stoichiometry[371.163674,A]
485 2.0
803 1
J353 3	#stoichiometry[371.163674,B]
485 -1
486 1
804 1
J354 2	#stoichiometry[371.163674,C]
486 -1
805 1
J355 2	#stoichiometry[406.436326,A]
487 2.0
806 1
J356 3	#stoichiometry[406.436326,B]
487 -1
488 1
807 1
J357 2	#stoichiometry[406.436326,C]
488 -1
808 1
J358 2	#stoichiometry[432.0,A]
489 2.0
809 1
J359 3	#stoichiometry[432.0,B]
489 -1
490 1
810 1
J360 2	#stoichiometry[432.0,C]
490 -1
811 1
J361 2	#stoichiometry[443.163674,A]
491 2.0
812 1
J362 3	#stoichiometry[443.163674,B]
491 -1
492 1
813 1
J363 2	#stoichiometry[443.163674,C]
492 -1
814 1
J364 2	#stoichiometry[478.436326,A]
493 2.0
815 1
J365 3	#stoichiometry[478.436326,B]
493 -1
494 1
816 1
J366 2	#stoichiometry[478.436326,C]
494 -1
817 1
J367 2	#stoichiometry[504.0,A]
495 2.0
818 1
J368 3	#stoichiometry[504.0,B]
495 -1
496 1
819 1
J369 2	#stoichiometry[504.0,C]
496 -1
820 1
J370 2	#stoichiometry[515.163674,A]
497 2.0
821 1
J371 3	#stoichiometry[515.163674,B]
497 -1
498 1
822 1
J372 2	#stoichiometry[515.163674,C]
498 -1
823 1
J373 2	#stoichiometry[550.436326,A]
499 2.0
824 1
J374 3	#stoichiometry[550.436326,B]
499 -1
500 1
825 1
J375 2	#stoichiometry[550.436326,C]
500 -1
826 1
J376 2	#stoichiometry[576.0,A]
501 2.0
827 1
J377 3	#stoichiometry[576.0,B]
501 -1
502 1
828 1
J378 2	#stoichiometry[576.0,C]
502 -1
829 1
J379 2	#stoichiometry[587.163674,A]
503 2.0
830 1
J380 3	#stoichiometry[587.163674,B]
503 -1
504 1
831 1
J381 2	#stoichiometry[587.163674,C]
504 -1
832 1
J382 2	#stoichiometry[622.436326,A]
505 2.0
833 1
J383 3	#stoichiometry[622.436326,B]
505 -1
506 1
834 1
J384 2	#stoichiometry[622.436326,C]
506 -1
835 1
J385 2	#stoichiometry[648.0,A]
507 2.0
836 1
J386 3	#stoichiometry[648.0,B]
507 -1
508 1
837 1
J387 2	#stoichiometry[648.0,C]
508 -1
838 1
J388 2	#stoichiometry[659.163674,A]
509 2.0
839 1
J389 3	#stoichiometry[659.163674,B]
509 -1
510 1
840 1
J390 2	#stoichiometry[659.163674,C]
510 -1
841 1
J391 2	#stoichiometry[694.436326,A]
511 2.0
842 1
J392 3	#stoichiometry[694.436326,B]
511 -1
512 1
843 1
J393 2	#stoichiometry[694.436326,C]
512 -1
844 1
J394 2	#stoichiometry[720.0,A]
513 2.0
845 1
J395 3	#stoichiometry[720.0,B]
513 -1
514 1
846 1
J396 2	#stoichiometry[720.0,C]
514 -1
847 1
J397 2	#stoichiometry[731.163674,A]
515 2.0
848 1
J398 3	#stoichiometry[731.163674,B]
515 -1
516 1
849 1
J399 2	#stoichiometry[731.163674,C]
516 -1
850 1
J400 2	#stoichiometry[766.436326,A]
517 2.0
851 1
J401 3	#stoichiometry[766.436326,B]
517 -1
518 1
852 1
J402 2	#stoichiometry[766.436326,C]
518 -1
853 1
J403 2	#stoichiometry[792.0,A]
519 2.0
854 1
J404 3	#stoichiometry[792.0,B]
519 -1
520 1
855 1
J405 2	#stoichiometry[792.0,C]
520 -1
856 1
J406 2	#stoichiometry[803.163674,A]
521 2.0
857 1
J407 3	#stoichiometry[803.163674,B]
521 -1
522 1
858 1
J408 2	#stoichiometry[803.163674,C]
522 -1
859 1
J409 2	#stoichiometry[838.436326,A]
523 2.0
860 1
J410 3	#stoichiometry[838.436326,B]
523 -1
524 1
861 1
J411 2	#stoichiometry[838.436326,C]
524 -1
862 1
J412 2	#stoichiometry[864.0,A]
525 2.0
863 1
J413 3	#stoichiometry[864.0,B]
525 -1
526 1
864 1
J414 2	#stoichiometry[864.0,C]
526 -1
865 1
J415 2	#stoichiometry[875.163674,A]
527 2.0
866 1
J416 3	#stoichiometry[875.163674,B]
527 -1
528 1
867 1
J417 2	#stoichiometry[875.163674,C]
528 -1
868 1
J418 2	#stoichiometry[910.436326,A]
529 2.0
869 1
J419 3	#stoichiometry[910.436326,B]
529 -1
530 1
870 1
J420 2	#stoichiometry[910.436326,C]
530 -1
871 1
J421 2	#stoichiometry[936.0,A]
531 2.0
872 1
J422 3	#stoichiometry[936.0,B]
531 -1
532 1
873 1
J423 2	#stoichiometry[936.0,C]
532 -1
874 1
J424 2	#stoichiometry[947.163674,A]
533 2.0
875 1
J425 3	#stoichiometry[947.163674,B]
533 -1
534 1
876 1
J426 2	#stoichiometry[947.163674,C]
534 -1
877 1
J427 2	#stoichiometry[982.436326,A]
535 2.0
878 1
J428 3	#stoichiometry[982.436326,B]
535 -1
536 1
879 1
J429 2	#stoichiometry[982.436326,C]
536 -1
880 1
J430 2	#stoichiometry[1008.0,A]
537 2.0
881 1
J431 3	#stoichiometry[1008.0,B]
537 -1
538 1
882 1
J432 2	#stoichiometry[1008.0,C]
538 -1
883 1
J433 2	#stoichiometry[1019.163674,A]
539 2.0
884 1
J434 3	#stoichiometry[1019.163674,B]
539 -1
540 1
885 1
J435 2	#stoichiometry[1019.163674,C]
540 -1
886 1
J436 2	#stoichiometry[1054.436326,A]
541 2.0
887 1
J437 3	#stoichiometry[1054.436326,B]
541 -1
542 1
888 1
J438 2	#stoichiometry[1054.436326,C]
542 -1
889 1
J439 2	#stoichiometry[1080.0,A]
543 2.0
890 1
J440 3	#stoichiometry[1080.0,B]
543 -1
544 1
891 1
J441 2	#stoichiometry[1080.0,C]
544 -1
892 1
J442 2	#stoichiometry[1091.163674,A]
545 2.0
893 1
J443 3	#stoichiometry[1091.163674,B]
545 -1
546 1
894 1
J444 2	#stoichiometry[1091.163674,C]
546 -1
895 1
J445 2	#stoichiometry[1126.436326,A]
547 2.0
896 1
J446 3	#stoichiometry[1126.436326,B]
547 -1
548 1
897 1
J447 2	#stoichiometry[1126.436326,C]
548 -1
898 1
J448 2	#stoichiometry[1152.0,A]
549 2.0
899 1
J449 3	#stoichiometry[1152.0,B]
549 -1
550 1
900 1
J450 2	#stoichiometry[1152.0,C]
550 -1
901 1
J451 2	#stoichiometry[1163.163674,A]
551 2.0
902 1
J452 3	#stoichiometry[1163.163674,B]
551 -1
552 1
903 1
J453 2	#stoichiometry[1163.163674,C]
552 -1
904 1
J454 2	#stoichiometry[1198.436326,A]
553 2.0
905 1
J455 3	#stoichiometry[1198.436326,B]
553 -1
554 1
906 1
J456 2	#stoichiometry[1198.436326,C]
554 -1
907 1
J457 2	#stoichiometry[1224.0,A]
555 2.0
908 1
J458 3	#stoichiometry[1224.0,B]
555 -1
556 1
909 1
J459 2	#stoichiometry[1224.0,C]
556 -1
910 1
J460 2	#stoichiometry[1235.163674,A]
557 2.0
911 1
J461 3	#stoichiometry[1235.163674,B]
557 -1
558 1
912 1
J462 2	#stoichiometry[1235.163674,C]
558 -1
913 1
J463 2	#stoichiometry[1270.436326,A]
559 2.0
914 1
J464 3	#stoichiometry[1270.436326,B]
559 -1
560 1
915 1
J465 2	#stoichiometry[1270.436326,C]
560 -1
916 1
J466 2	#stoichiometry[1296.0,A]
561 2.0
917 1
J467 3	#stoichiometry[1296.0,B]
561 -1
562 1
918 1
J468 2	#stoichiometry[1296.0,C]
562 -1
919 1
J469 2	#stoichiometry[1307.163674,A]
563 2.0
920 1
J470 3	#stoichiometry[1307.163674,B]
563 -1
564 1
921 1
J471 2	#stoichiometry[1307.163674,C]
564 -1
922 1
J472 2	#stoichiometry[1342.436326,A]
565 2.0
923 1
J473 3	#stoichiometry[1342.436326,B]
565 -1
566 1
924 1
J474 2	#stoichiometry[1342.436326,C]
566 -1
925 1
J475 2	#stoichiometry[1368.0,A]
567 2.0
926 1
J476 3	#stoichiometry[1368.0,B]
567 -1
568 1
927 1
J477 2	#stoichiometry[1368.0,C]
568 -1
928 1
J478 2	#stoichiometry[1379.163674,A]
569 2.0
929 1
J479 3	#stoichiometry[1379.163674,B]
569 -1
570 1
930 1
J480 2	#stoichiometry[1379.163674,C]
570 -1
931 1
J481 2	#stoichiometry[1414.436326,A]
571 2.0
932 1
J482 3	#stoichiometry[1414.436326,B]
571 -1
572 1
933 1
J483 2	#stoichiometry[1414.436326,C]
572 -1
934 1
J484 2	#stoichiometry[1440.0,A]
573 2.0
935 1
J485 3	#stoichiometry[1440.0,B]
573 -1
574 1
936 1
J486 2	#stoichiometry[1440.0,C]
574 -1
937 1
J487 2	#stoichiometry[1451.163674,A]
575 2.0
938 1
J488 3	#stoichiometry[1451.163674,B]
575 -1
576 1
939 1
J489 2	#stoichiometry[1451.163674,C]
576 -1
940 1
J490 2	#stoichiometry[1486.436326,A]
577 2.0
941 1
J491 3	#stoichiometry[1486.436326,B]
577 -1
578 1
942 1
J492 2	#stoichiometry[1486.436326,C]
578 -1
943 1
J493 2	#stoichiometry[1512.0,A]
579 2.0
944 1
J494 3	#stoichiometry[1512.0,B]
579 -1
580 1
945 1
J495 2	#stoichiometry[1512.0,C]
580 -1
946 1
J496 2	#stoichiometry[1523.163674,A]
581 2.0
947 1
J497 3	#stoichiometry[1523.163674,B]
581 -1
582 1
948 1
J498 2	#stoichiometry[1523.163674,C]
582 -1
949 1
J499 2	#stoichiometry[1558.436326,A]
583 2.0
950 1
J500 3	#stoichiometry[1558.436326,B]
583 -1
584 1
951 1
J501 2	#stoichiometry[1558.436326,C]
584 -1
952 1
J502 2	#stoichiometry[1584.0,A]
585 2.0
953 1
J503 3	#stoichiometry[1584.0,B]
585 -1
586 1
954 1
J504 2	#stoichiometry[1584.0,C]
586 -1
955 1
J505 2	#stoichiometry[1595.163674,A]
587 2.0
956 1
J506 3	#stoichiometry[1595.163674,B]
587 -1
588 1
957 1
J507 2	#stoichiometry[1595.163674,C]
588 -1
958 1
J508 2	#stoichiometry[1630.436326,A]
589 2.0
959 1
J509 3	#stoichiometry[1630.436326,B]
589 -1
590 1
960 1
J510 2	#stoichiometry[1630.436326,C]
590 -1
961 1
J511 2	#stoichiometry[1656.0,A]
591 2.0
962 1
J512 3	#stoichiometry[1656.0,B]
591 -1
592 1
963 1
J513 2	#stoichiometry[1656.0,C]
592 -1
964 1
J514 2	#stoichiometry[1667.163674,A]
593 2.0
965 1
J515 3	#stoichiometry[1667.163674,B]
593 -1
594 1
966 1
J516 2	#stoichiometry[1667.163674,C]
594 -1
967 1
J517 2	#stoichiometry[1702.436326,A]
595 2.0
968 1
J518 3	#stoichiometry[1702.436326,B]
595 -1
596 1
969 1
J519 2	#stoichiometry[1702.436326,C]
596 -1
970 1
J520 2	#stoichiometry[1728.0,A]
597 2.0
971 1
J521 3	#stoichiometry[1728.0,B]
597 -1
598 1
972 1
J522 2	#stoichiometry[1728.0,C]
598 -1
973 1
J523 2	#stoichiometry[1739.163674,A]
599 2.0
974 1
J524 3	#stoichiometry[1739.163674,B]
599 -1
600 1
975 1
J525 2	#stoichiometry[1739.163674,C]
600 -1
976 1
J526 2	#stoichiometry[1774.436326,A]
601 2.0
977 1
J527 3	#stoichiometry[1774.436326,B]
601 -1
602 1
978 1
J528 2	#stoichiometry[1774.436326,C]
602 -1
979 1
J529 2	#stoichiometry[1800.0,A]
603 2.0
980 1
J530 3	#stoichiometry[1800.0,B]
603 -1
604 1
981 1
J531 2	#stoichiometry[1800.0,C]
604 -1
982 1
J532 2	#stoichiometry[1811.163674,A]
605 2.0
983 1
J533 3	#stoichiometry[1811.163674,B]
605 -1
606 1
984 1
J534 2	#stoichiometry[1811.163674,C]
606 -1
985 1
J535 2	#stoichiometry[1846.436326,A]
607 2.0
986 1
J536 3	#stoichiometry[1846.436326,B]
607 -1
608 1
987 1
J537 2	#stoichiometry[1846.436326,C]
608 -1
988 1
J538 2	#stoichiometry[1872.0,A]
609 2.0
989 1
J539 3	#stoichiometry[1872.0,B]
609 -1
610 1
990 1
J540 2	#stoichiometry[1872.0,C]
610 -1
991 1
J541 2	#stoichiometry[1883.163674,A]
611 2.0
992 1
J542 3	#stoichiometry[1883.163674,B]
611 -1
612 1
993 1
J543 2	#stoichiometry[1883.163674,C]
612 -1
994 1
J544 2	#stoichiometry[1918.436326,A]
613 2.0
995 1
J545 3	#stoichiometry[1918.436326,B]
613 -1
614 1
996 1
J546 2	#stoichiometry[1918.436326,C]
614 -1
997 1
J547 2	#stoichiometry[1944.0,A]
615 2.0
998 1
J548 3	#stoichiometry[1944.0,B]
615 -1
616 1
999 1
J549 2	#stoichiometry[1944.0,C]
616 -1
1000 1
J550 2	#stoichiometry[1955.163674,A]
617 2.0
1001 1
J551 3	#stoichiometry[1955.163674,B]
617 -1
618 1
1002 1
J552 2	#stoichiometry[1955.163674,C]
618 -1
1003 1
J553 2	#stoichiometry[1990.436326,A]
619 2.0
1004 1
J554 3	#stoichiometry[1990.436326,B]
619 -1
620 1
1005 1
J555 2	#stoichiometry[1990.436326,C]
620 -1
1006 1
J556 2	#stoichiometry[2016.0,A]
621 2.0
1007 1
J557 3	#stoichiometry[2016.0,B]
621 -1
622 1
1008 1
J558 2	#stoichiometry[2016.0,C]
622 -1
1009 1
J559 2	#stoichiometry[2027.163674,A]
623 2.0
1010 1
J560 3	#stoichiometry[2027.163674,B]
623 -1
624 1
1011 1
J561 2	#stoichiometry[2027.163674,C]
624 -1
1012 1
J562 2	#stoichiometry[2062.436326,A]
625 2.0
1013 1
J563 3	#stoichiometry[2062.436326,B]
625 -1
626 1
1014 1
J564 2	#stoichiometry[2062.436326,C]
626 -1
1015 1
J565 2	#stoichiometry[2088.0,A]
627 2.0
1016 1
J566 3	#stoichiometry[2088.0,B]
627 -1
628 1
1017 1
J567 2	#stoichiometry[2088.0,C]
628 -1
1018 1
J568 2	#stoichiometry[2099.163674,A]
629 2.0
1019 1
J569 3	#stoichiometry[2099.163674,B]
629 -1
630 1
1020 1
J570 2	#stoichiometry[2099.163674,C]
630 -1
1021 1
J571 2	#stoichiometry[2134.436326,A]
631 2.0
1022 1
J572 3	#stoichiometry[2134.436326,B]
631 -1
632 1
1023 1
J573 2	#stoichiometry[2134.436326,C]
632 -1
1024 1
J574 2	#stoichiometry[2160.0,A]
633 2.0
1025 1
J575 3	#stoichiometry[2160.0,B]
633 -1
634 1
1026 1
J576 2	#stoichiometry[2160.0,C]
634 -1
1027 1
J577 2	#stoichiometry[2171.163674,A]
635 2.0
1028 1
J578 3	#stoichiometry[2171.163674,B]
635 -1
636 1
1029 1
J579 2	#stoichiometry[2171.163674,C]
636 -1
1030 1
J580 2	#stoichiometry[2206.436326,A]
637 2.0
1031 1
J581 3	#stoichiometry[2206.436326,B]
637 -1
638 1
1032 1
J582 2	#stoichiometry[2206.436326,C]
638 -1
1033 1
J583 2	#stoichiometry[2232.0,A]
639 2.0
1034 1
J584 3	#stoichiometry[2232.0,B]
639 -1
640 1
1035 1
J585 2	#stoichiometry[2232.0,C]
640 -1
1036 1
J586 2	#stoichiometry[2243.163674,A]
641 2.0
1037 1
J587 3	#stoichiometry[2243.163674,B]
641 -1
642 1
1038 1
J588 2	#stoichiometry[2243.163674,C]
642 -1
1039 1
J589 2	#stoichiometry[2278.436326,A]
643 2.0
1040 1
J590 3	#stoichiometry[2278.436326,B]
643 -1
644 1
1041 1
J591 2	#stoichiometry[2278.436326,C]
644 -1
1042 1
J592 2	#stoichiometry[2304.0,A]
645 2.0
1043 1
J593 3	#stoichiometry[2304.0,B]
645 -1
646 1
1044 1
J594 2	#stoichiometry[2304.0,C]
646 -1
1045 1
J595 2	#stoichiometry[2315.163674,A]
647 2.0
1046 1
J596 3	#stoichiometry[2315.163674,B]
647 -1
648 1
1047 1
J597 2	#stoichiometry[2315.163674,C]
648 -1
1048 1
J598 2	#stoichiometry[2350.436326,A]
649 2.0
1049 1
J599 3	#stoichiometry[2350.436326,B]
649 -1
650 1
1050 1
J600 2	#stoichiometry[2350.436326,C]
650 -1
1051 1
J601 2	#stoichiometry[2376.0,A]
651 2.0
1052 1
J602 3	#stoichiometry[2376.0,B]
651 -1
652 1
1053 1
J603 2	#stoichiometry[2376.0,C]
652 -1
1054 1
J604 2	#stoichiometry[2387.163674,A]
653 2.0
1055 1
J605 3	#stoichiometry[2387.163674,B]
653 -1
654 1
1056 1
J606 2	#stoichiometry[2387.163674,C]
654 -1
1057 1
J607 2	#stoichiometry[2422.436326,A]
655 2.0
1058 1
J608 3	#stoichiometry[2422.436326,B]
655 -1
656 1
1059 1
J609 2	#stoichiometry[2422.436326,C]
656 -1
1060 1
J610 2	#stoichiometry[2448.0,A]
657 2.0
1061 1
J611 3	#stoichiometry[2448.0,B]
657 -1
658 1
1062 1
J612 2	#stoichiometry[2448.0,C]
658 -1
1063 1
J613 2	#stoichiometry[2459.163674,A]
659 2.0
1064 1
J614 3	#stoichiometry[2459.163674,B]
659 -1
660 1
1065 1
J615 2	#stoichiometry[2459.163674,C]
660 -1
1066 1
J616 2	#stoichiometry[2494.436326,A]
661 2.0
1067 1
J617 3	#stoichiometry[2494.436326,B]
661 -1
662 1
1068 1
J618 2	#stoichiometry[2494.436326,C]
662 -1
1069 1
J619 2	#stoichiometry[2520.0,A]
663 2.0
1070 1
J620 3	#stoichiometry[2520.0,B]
663 -1
664 1
1071 1
J621 2	#stoichiometry[2520.0,C]
664 -1
1072 1
J622 2	#stoichiometry[2531.163674,A]
665 2.0
1073 1
J623 3	#stoichiometry[2531.163674,B]
665 -1
666 1
1074 1
J624 2	#stoichiometry[2531.163674,C]
666 -1
1075 1
J625 2	#stoichiometry[2566.436326,A]
667 2.0
1076 1
J626 3	#stoichiometry[2566.436326,B]
667 -1
668 1
1077 1
J627 2	#stoichiometry[2566.436326,C]
668 -1
1078 1
J628 2	#stoichiometry[2592.0,A]
669 2.0
1079 1
J629 3	#stoichiometry[2592.0,B]
669 -1
670 1
1080 1
J630 2	#stoichiometry[2592.0,C]
670 -1
1081 1
J631 2	#stoichiometry[2603.163674,A]
671 2.0
1082 1
J632 3	#stoichiometry[2603.163674,B]
671 -1
672 1
1083 1
J633 2	#stoichiometry[2603.163674,C]
672 -1
1084 1
J634 2	#stoichiometry[2638.436326,A]
673 2.0
1085 1
J635 3	#stoichiometry[2638.436326,B]
673 -1
674 1
1086 1
J636 2	#stoichiometry[2638.436326,C]
674 -1
1087 1
J637 2	#stoichiometry[2664.0,A]
675 2.0
1088 1
J638 3	#stoichiometry[2664.0,B]
675 -1
676 1
1089 1
J639 2	#stoichiometry[2664.0,C]
676 -1
1090 1
J640 2	#stoichiometry[2675.163674,A]
677 2.0
1091 1
J641 3	#stoichiometry[2675.163674,B]
677 -1
678 1
1092 1
J642 2	#stoichiometry[2675.163674,C]
678 -1
1093 1
J643 2	#stoichiometry[2710.436326,A]
679 2.0
1094 1
J644 3	#stoichiometry[2710.436326,B]
679 -1
680 1
1095 1
J645 2	#stoichiometry[2710.436326,C]
680 -1
1096 1
J646 2	#stoichiometry[2736.0,A]
681 2.0
1097 1
J647 3	#stoichiometry[2736.0,B]
681 -1
682 1
1098 1
J648 2	#stoichiometry[2736.0,C]
682 -1
1099 1
J649 2	#stoichiometry[2747.163674,A]
683 2.0
1100 1
J650 3	#stoichiometry[2747.163674,B]
683 -1
684 1
1101 1
J651 2	#stoichiometry[2747.163674,C]
684 -1
1102 1
J652 2	#stoichiometry[2782.436326,A]
685 2.0
1103 1
J653 3	#stoichiometry[2782.436326,B]
685 -1
686 1
1104 1
J654 2	#stoichiometry[2782.436326,C]
686 -1
1105 1
J655 2	#stoichiometry[2808.0,A]
687 2.0
1106 1
J656 3	#stoichiometry[2808.0,B]
687 -1
688 1
1107 1
J657 2	#stoichiometry[2808.0,C]
688 -1
1108 1
J658 2	#stoichiometry[2819.163674,A]
689 2.0
1109 1
J659 3	#stoichiometry[2819.163674,B]
689 -1
690 1
1110 1
J660 2	#stoichiometry[2819.163674,C]
690 -1
1111 1
J661 2	#stoichiometry[2854.436326,A]
691 2.0
1112 1
J662 3	#stoichiometry[2854.436326,B]
691 -1
692 1
1113 1
J663 2	#stoichiometry[2854.436326,C]
692 -1
1114 1
J664 2	#stoichiometry[2880.0,A]
693 2.0
1115 1
J665 3	#stoichiometry[2880.0,B]
693 -1
694 1
1116 1
J666 2	#stoichiometry[2880.0,C]
694 -1
1117 1
J667 2	#stoichiometry[2891.163674,A]
695 2.0
1118 1
J668 3	#stoichiometry[2891.163674,B]
695 -1
696 1
1119 1
J669 2	#stoichiometry[2891.163674,C]
696 -1
1120 1
J670 2	#stoichiometry[2926.436326,A]
697 2.0
1121 1
J671 3	#stoichiometry[2926.436326,B]
697 -1
698 1
1122 1
J672 2	#stoichiometry[2926.436326,C]
698 -1
1123 1
J673 2	#stoichiometry[2952.0,A]
699 2.0
1124 1
J674 3	#stoichiometry[2952.0,B]
699 -1
700 1
1125 1
J675 2	#stoichiometry[2952.0,C]
700 -1
1126 1
J676 2	#stoichiometry[2963.163674,A]
701 2.0
1127 1
J677 3	#stoichiometry[2963.163674,B]
701 -1
702 1
1128 1
J678 2	#stoichiometry[2963.163674,C]
702 -1
1129 1
J679 2	#stoichiometry[2998.436326,A]
703 2.0
1130 1
J680 3	#stoichiometry[2998.436326,B]
703 -1
704 1
1131 1
J681 2	#stoichiometry[2998.436326,C]
704 -1
1132 1
J682 2	#stoichiometry[3024.0,A]
705 2.0
1133 1
J683 3	#stoichiometry[3024.0,B]
705 -1
706 1
1134 1
J684 2	#stoichiometry[3024.0,C]
706 -1
1135 1
J685 2	#stoichiometry[3035.163674,A]
707 2.0
1136 1
J686 3	#stoichiometry[3035.163674,B]
707 -1
708 1
1137 1
J687 2	#stoichiometry[3035.163674,C]
708 -1
1138 1
J688 2	#stoichiometry[3070.436326,A]
709 2.0
1139 1
J689 3	#stoichiometry[3070.436326,B]
709 -1
710 1
1140 1
J690 2	#stoichiometry[3070.436326,C]
710 -1
1141 1
J691 2	#stoichiometry[3096.0,A]
711 2.0
1142 1
J692 3	#stoichiometry[3096.0,B]
711 -1
712 1
1143 1
J693 2	#stoichiometry[3096.0,C]
712 -1
1144 1
J694 2	#stoichiometry[3107.163674,A]
713 2.0
1145 1
J695 3	#stoichiometry[3107.163674,B]
713 -1
714 1
1146 1
J696 2	#stoichiometry[3107.163674,C]
714 -1
1147 1
J697 2	#stoichiometry[3142.436326,A]
715 2.0
1148 1
J698 3	#stoichiometry[3142.436326,B]
715 -1
716 1
1149 1
J699 2	#stoichiometry[3142.436326,C]
716 -1
1150 1
J700 2	#stoichiometry[3168.0,A]
717 2.0
1151 1
J701 3	#stoichiometry[3168.0,B]
717 -1
718 1
1152 1
J702 2	#stoichiometry[3168.0,C]
718 -1
1153 1
J703 2	#stoichiometry[3179.163674,A]
719 2.0
1154 1
J704 3	#stoichiometry[3179.163674,B]
719 -1
720 1
1155 1
J705 2	#stoichiometry[3179.163674,C]
720 -1
1156 1
J706 2	#stoichiometry[3214.436326,A]
721 2.0
1157 1
J707 3	#stoichiometry[3214.436326,B]
721 -1
722 1
1158 1
J708 2	#stoichiometry[3214.436326,C]
722 -1
1159 1
J709 2	#stoichiometry[3240.0,A]
723 2.0
1160 1
J710 3	#stoichiometry[3240.0,B]
723 -1
724 1
1161 1
J711 2	#stoichiometry[3240.0,C]
724 -1
1162 1
J712 2	#stoichiometry[3251.163674,A]
725 2.0
1163 1
J713 3	#stoichiometry[3251.163674,B]
725 -1
726 1
1164 1
J714 2	#stoichiometry[3251.163674,C]
726 -1
1165 1
J715 2	#stoichiometry[3286.436326,A]
727 2.0
1166 1
J716 3	#stoichiometry[3286.436326,B]
727 -1
728 1
1167 1
J717 2	#stoichiometry[3286.436326,C]
728 -1
1168 1
J718 2	#stoichiometry[3312.0,A]
729 2.0
1169 1
J719 3	#stoichiometry[3312.0,B]
729 -1
730 1
1170 1
J720 2	#stoichiometry[3312.0,C]
730 -1
1171 1
J721 2	#stoichiometry[3323.163674,A]
731 2.0
1172 1
J722 3	#stoichiometry[3323.163674,B]
731 -1
732 1
1173 1
J723 2	#stoichiometry[3323.163674,C]
732 -1
1174 1
J724 2	#stoichiometry[3358.436326,A]
733 2.0
1175 1
J725 3	#stoichiometry[3358.436326,B]
733 -1
734 1
1176 1
J726 2	#stoichiometry[3358.436326,C]
734 -1
1177 1
J727 2	#stoichiometry[3384.0,A]
735 2.0
1178 1
J728 3	#stoichiometry[3384.0,B]
735 -1
736 1
1179 1
J729 2	#stoichiometry[3384.0,C]
736 -1
1180 1
J730 2	#stoichiometry[3395.163674,A]
737 2.0
1181 1
J731 3	#stoichiometry[3395.163674,B]
737 -1
738 1
1182 1
J732 2	#stoichiometry[3395.163674,C]
738 -1
1183 1
J733 2	#stoichiometry[3430.436326,A]
739 2.0
1184 1
J734 3	#stoichiometry[3430.436326,B]
739 -1
740 1
1185 1
J735 2	#stoichiometry[3430.436326,C]
740 -1
1186 1
J736 2	#stoichiometry[3456.0,A]
741 2.0
1187 1
J737 3	#stoichiometry[3456.0,B]
741 -1
742 1
1188 1
J738 2	#stoichiometry[3456.0,C]
742 -1
1189 1
J739 2	#stoichiometry[3467.163674,A]
743 2.0
1190 1
J740 3	#stoichiometry[3467.163674,B]
743 -1
744 1
1191 1
J741 2	#stoichiometry[3467.163674,C]
744 -1
1192 1
J742 2	#stoichiometry[3502.436326,A]
745 2.0
1193 1
J743 3	#stoichiometry[3502.436326,B]
745 -1
746 1
1194 1
J744 2	#stoichiometry[3502.436326,C]
746 -1
1195 1
J745 2	#stoichiometry[3528.0,A]
747 2.0
1196 1
J746 3	#stoichiometry[3528.0,B]
747 -1
748 1
1197 1
J747 2	#stoichiometry[3528.0,C]
748 -1
1198 1
J748 2	#stoichiometry[3539.163674,A]
749 2.0
1199 1
J749 3	#stoichiometry[3539.163674,B]
749 -1
750 1
1200 1
J750 2	#stoichiometry[3539.163674,C]
750 -1
1201 1
J751 2	#stoichiometry[3574.436326,A]
751 2.0
1202 1
J752 3	#stoichiometry[3574.436326,B]
751 -1
752 1
1203 1
J753 2	#stoichiometry[3574.436326,C]
752 -1
1204 1
J754 2	#stoichiometry[3600,A]
753 2.0
1205 1
J755 3	#stoichiometry[3600,B]
753 -1
754 1
1206 1
J756 2	#stoichiometry[3600,C]
754 -1
1207 1
J757 4	#dcdt_disc_eq[11.163674,A]
0 -0.04478812321377206
2 -0.016220001176255626
4 0.003516628676974733
758 1
J758 4	#dcdt_disc_eq[11.163674,B]
1 -0.04478812321377206
3 -0.016220001176255626
5 0.003516628676974733
759 1
J759 4	#dcdt_disc_eq[11.163674,C]
303 -0.04478812321377206
304 -0.016220001176255626
305 0.003516628676974733
760 1
J760 4	#dcdt_disc_eq[46.436326,A]
0 0.049553334509588945
2 -0.010767432341783465
4 -0.014627739788085856
761 1
J761 4	#dcdt_disc_eq[46.436326,B]
1 0.049553334509588945
3 -0.010767432341783465
5 -0.014627739788085856
762 1
J762 4	#dcdt_disc_eq[46.436326,C]
303 0.049553334509588945
304 -0.010767432341783465
305 -0.014627739788085856
763 1
J763 4	#dcdt_disc_eq[72.0,A]
0 -0.07683295343641396
2 0.10461073121419176
4 -0.06944444444444445
764 1
J764 4	#dcdt_disc_eq[72.0,B]
1 -0.07683295343641396
3 0.10461073121419176
5 -0.06944444444444445
765 1
J765 4	#dcdt_disc_eq[72.0,C]
303 -0.07683295343641396
304 0.10461073121419176
305 -0.06944444444444445
766 1
J766 5	#dcdt_disc_eq[83.163674,A]
4 0.057491495713052954
6 -0.04478812321377206
8 -0.016220001176255626
10 0.003516628676974733
767 1
J767 5	#dcdt_disc_eq[83.163674,B]
5 0.057491495713052954
7 -0.04478812321377206
9 -0.016220001176255626
11 0.003516628676974733
768 1
J768 5	#dcdt_disc_eq[83.163674,C]
305 0.057491495713052954
306 -0.04478812321377206
307 -0.016220001176255626
308 0.003516628676974733
769 1
J769 5	#dcdt_disc_eq[118.436326,A]
4 -0.02415816237971967
6 0.049553334509588945
8 -0.010767432341783465
10 -0.014627739788085856
770 1
J770 5	#dcdt_disc_eq[118.436326,B]
5 -0.02415816237971967
7 0.049553334509588945
9 -0.010767432341783465
11 -0.014627739788085856
771 1
J771 5	#dcdt_disc_eq[118.436326,C]
305 -0.02415816237971967
306 0.049553334509588945
307 -0.010767432341783465
308 -0.014627739788085856
772 1
J772 5	#dcdt_disc_eq[144.0,A]
4 0.04166666666666657
6 -0.07683295343641396
8 0.10461073121419176
10 -0.06944444444444445
773 1
J773 5	#dcdt_disc_eq[144.0,B]
5 0.04166666666666657
7 -0.07683295343641396
9 0.10461073121419176
11 -0.06944444444444445
774 1
J774 5	#dcdt_disc_eq[144.0,C]
305 0.04166666666666657
306 -0.07683295343641396
307 0.10461073121419176
308 -0.06944444444444445
775 1
J775 5	#dcdt_disc_eq[155.163674,A]
10 0.057491495713052954
12 -0.04478812321377206
14 -0.016220001176255626
16 0.003516628676974733
776 1
J776 5	#dcdt_disc_eq[155.163674,B]
11 0.057491495713052954
13 -0.04478812321377206
15 -0.016220001176255626
17 0.003516628676974733
777 1
J777 5	#dcdt_disc_eq[155.163674,C]
308 0.057491495713052954
309 -0.04478812321377206
310 -0.016220001176255626
311 0.003516628676974733
778 1
J778 5	#dcdt_disc_eq[190.436326,A]
10 -0.02415816237971967
12 0.049553334509588945
14 -0.010767432341783465
16 -0.014627739788085856
779 1
J779 5	#dcdt_disc_eq[190.436326,B]
11 -0.02415816237971967
13 0.049553334509588945
15 -0.010767432341783465
17 -0.014627739788085856
780 1
J780 5	#dcdt_disc_eq[190.436326,C]
308 -0.02415816237971967
309 0.049553334509588945
310 -0.010767432341783465
311 -0.014627739788085856
781 1
J781 5	#dcdt_disc_eq[216.0,A]
10 0.04166666666666657
12 -0.07683295343641396
14 0.10461073121419176
16 -0.06944444444444445
782 1
J782 5	#dcdt_disc_eq[216.0,B]
11 0.04166666666666657
13 -0.07683295343641396
15 0.10461073121419176
17 -0.06944444444444445
783 1
J783 5	#dcdt_disc_eq[216.0,C]
308 0.04166666666666657
309 -0.07683295343641396
310 0.10461073121419176
311 -0.06944444444444445
784 1
J784 5	#dcdt_disc_eq[227.163674,A]
16 0.057491495713052954
18 -0.04478812321377206
20 -0.016220001176255626
22 0.003516628676974733
785 1
J785 5	#dcdt_disc_eq[227.163674,B]
17 0.057491495713052954
19 -0.04478812321377206
21 -0.016220001176255626
23 0.003516628676974733
786 1
J786 5	#dcdt_disc_eq[227.163674,C]
311 0.057491495713052954
312 -0.04478812321377206
313 -0.016220001176255626
314 0.003516628676974733
787 1
J787 5	#dcdt_disc_eq[262.436326,A]
16 -0.02415816237971967
18 0.049553334509588945
20 -0.010767432341783465
22 -0.014627739788085856
788 1
J788 5	#dcdt_disc_eq[262.436326,B]
17 -0.02415816237971967
19 0.049553334509588945
21 -0.010767432341783465
23 -0.014627739788085856
789 1
J789 5	#dcdt_disc_eq[262.436326,C]
311 -0.02415816237971967
312 0.049553334509588945
313 -0.010767432341783465
314 -0.014627739788085856
790 1
J790 5	#dcdt_disc_eq[288.0,A]
16 0.04166666666666657
18 -0.07683295343641396
20 0.10461073121419176
22 -0.06944444444444445
791 1
J791 5	#dcdt_disc_eq[288.0,B]
17 0.04166666666666657
19 -0.07683295343641396
21 0.10461073121419176
23 -0.06944444444444445
792 1
J792 5	#dcdt_disc_eq[288.0,C]
311 0.04166666666666657
312 -0.07683295343641396
313 0.10461073121419176
314 -0.06944444444444445
793 1
J793 5	#dcdt_disc_eq[299.163674,A]
22 0.057491495713052954
24 -0.04478812321377206
26 -0.016220001176255626
28 0.003516628676974733
794 1
J794 5	#dcdt_disc_eq[299.163674,B]
23 0.057491495713052954
25 -0.04478812321377206
27 -0.016220001176255626
29 0.003516628676974733
795 1
J795 5	#dcdt_disc_eq[299.163674,C]
314 0.057491495713052954
315 -0.04478812321377206
316 -0.016220001176255626
317 0.003516628676974733
796 1
J796 5	#dcdt_disc_eq[334.436326,A]
22 -0.02415816237971967
24 0.049553334509588945
26 -0.010767432341783465
28 -0.014627739788085856
797 1
J797 5	#dcdt_disc_eq[334.436326,B]
23 -0.02415816237971967
25 0.049553334509588945
27 -0.010767432341783465
29 -0.014627739788085856
798 1
J798 5	#dcdt_disc_eq[334.436326,C]
314 -0.02415816237971967
315 0.049553334509588945
316 -0.010767432341783465
317 -0.014627739788085856
799 1
J799 5	#dcdt_disc_eq[360.0,A]
22 0.04166666666666657
24 -0.07683295343641396
26 0.10461073121419176
28 -0.06944444444444445
800 1
J800 5	#dcdt_disc_eq[360.0,B]
23 0.04166666666666657
25 -0.07683295343641396
27 0.10461073121419176
29 -0.06944444444444445
801 1
J801 5	#dcdt_disc_eq[360.0,C]
314 0.04166666666666657
315 -0.07683295343641396
316 0.10461073121419176
317 -0.06944444444444445
802 1
J802 5	#dcdt_disc_eq[371.163674,A]
28 0.057491495713052954
30 -0.04478812321377206
32 -0.016220001176255626
34 0.003516628676974733
803 1
J803 5	#dcdt_disc_eq[371.163674,B]
29 0.057491495713052954
31 -0.04478812321377206
33 -0.016220001176255626
35 0.003516628676974733
804 1
J804 5	#dcdt_disc_eq[371.163674,C]
317 0.057491495713052954
318 -0.04478812321377206
319 -0.016220001176255626
320 0.003516628676974733
805 1
J805 5	#dcdt_disc_eq[406.436326,A]
28 -0.02415816237971967
30 0.049553334509588945
32 -0.010767432341783465
34 -0.014627739788085856
806 1
J806 5	#dcdt_disc_eq[406.436326,B]
29 -0.02415816237971967
31 0.049553334509588945
33 -0.010767432341783465
35 -0.014627739788085856
807 1
J807 5	#dcdt_disc_eq[406.436326,C]
317 -0.02415816237971967
318 0.049553334509588945
319 -0.010767432341783465
320 -0.014627739788085856
808 1
J808 5	#dcdt_disc_eq[432.0,A]
28 0.04166666666666657
30 -0.07683295343641396
32 0.10461073121419176
34 -0.06944444444444445
809 1
J809 5	#dcdt_disc_eq[432.0,B]
29 0.04166666666666657
31 -0.07683295343641396
33 0.10461073121419176
35 -0.06944444444444445
810 1
J810 5	#dcdt_disc_eq[432.0,C]
317 0.04166666666666657
318 -0.07683295343641396
319 0.10461073121419176
320 -0.06944444444444445
811 1
J811 5	#dcdt_disc_eq[443.163674,A]
34 0.057491495713052954
36 -0.04478812321377206
38 -0.016220001176255626
40 0.003516628676974733
812 1
J812 5	#dcdt_disc_eq[443.163674,B]
35 0.057491495713052954
37 -0.04478812321377206
39 -0.016220001176255626
41 0.003516628676974733
813 1
J813 5	#dcdt_disc_eq[443.163674,C]
320 0.057491495713052954
321 -0.04478812321377206
322 -0.016220001176255626
323 0.003516628676974733
814 1
J814 5	#dcdt_disc_eq[478.436326,A]
34 -0.02415816237971967
36 0.049553334509588945
38 -0.010767432341783465
40 -0.014627739788085856
815 1
J815 5	#dcdt_disc_eq[478.436326,B]
35 -0.02415816237971967
37 0.049553334509588945
39 -0.010767432341783465
41 -0.014627739788085856
816 1
J816 5	#dcdt_disc_eq[478.436326,C]
320 -0.02415816237971967
321 0.049553334509588945
322 -0.010767432341783465
323 -0.014627739788085856
817 1
J817 5	#dcdt_disc_eq[504.0,A]
34 0.04166666666666657
36 -0.07683295343641396
38 0.10461073121419176
40 -0.06944444444444445
818 1
J818 5	#dcdt_disc_eq[504.0,B]
35 0.04166666666666657
37 -0.07683295343641396
39 0.10461073121419176
41 -0.06944444444444445
819 1
J819 5	#dcdt_disc_eq[504.0,C]
320 0.04166666666666657
321 -0.07683295343641396
322 0.10461073121419176
323 -0.06944444444444445
820 1
J820 5	#dcdt_disc_eq[515.163674,A]
40 0.057491495713052954
42 -0.04478812321377206
44 -0.016220001176255626
46 0.003516628676974733
821 1
J821 5	#dcdt_disc_eq[515.163674,B]
41 0.057491495713052954
43 -0.04478812321377206
45 -0.016220001176255626
47 0.003516628676974733
822 1
J822 5	#dcdt_disc_eq[515.163674,C]
323 0.057491495713052954
324 -0.04478812321377206
325 -0.016220001176255626
326 0.003516628676974733
823 1
J823 5	#dcdt_disc_eq[550.436326,A]
40 -0.02415816237971967
42 0.049553334509588945
44 -0.010767432341783465
46 -0.014627739788085856
824 1
J824 5	#dcdt_disc_eq[550.436326,B]
41 -0.02415816237971967
43 0.049553334509588945
45 -0.010767432341783465
47 -0.014627739788085856
825 1
J825 5	#dcdt_disc_eq[550.436326,C]
323 -0.02415816237971967
324 0.049553334509588945
325 -0.010767432341783465
326 -0.014627739788085856
826 1
J826 5	#dcdt_disc_eq[576.0,A]
40 0.04166666666666657
42 -0.07683295343641396
44 0.10461073121419176
46 -0.06944444444444445
827 1
J827 5	#dcdt_disc_eq[576.0,B]
41 0.04166666666666657
43 -0.07683295343641396
45 0.10461073121419176
47 -0.06944444444444445
828 1
J828 5	#dcdt_disc_eq[576.0,C]
323 0.04166666666666657
324 -0.07683295343641396
325 0.10461073121419176
326 -0.06944444444444445
829 1
J829 5	#dcdt_disc_eq[587.163674,A]
46 0.057491495713052954
48 -0.04478812321377206
50 -0.016220001176255626
52 0.003516628676974733
830 1
J830 5	#dcdt_disc_eq[587.163674,B]
47 0.057491495713052954
49 -0.04478812321377206
51 -0.016220001176255626
53 0.003516628676974733
831 1
J831 5	#dcdt_disc_eq[587.163674,C]
326 0.057491495713052954
327 -0.04478812321377206
328 -0.016220001176255626
329 0.003516628676974733
832 1
J832 5	#dcdt_disc_eq[622.436326,A]
46 -0.02415816237971967
48 0.049553334509588945
50 -0.010767432341783465
52 -0.014627739788085856
833 1
J833 5	#dcdt_disc_eq[622.436326,B]
47 -0.02415816237971967
49 0.049553334509588945
51 -0.010767432341783465
53 -0.014627739788085856
834 1
J834 5	#dcdt_disc_eq[622.436326,C]
326 -0.02415816237971967
327 0.049553334509588945
328 -0.010767432341783465
329 -0.014627739788085856
835 1
J835 5	#dcdt_disc_eq[648.0,A]
46 0.04166666666666657
48 -0.07683295343641396
50 0.10461073121419176
52 -0.06944444444444445
836 1
J836 5	#dcdt_disc_eq[648.0,B]
47 0.04166666666666657
49 -0.07683295343641396
51 0.10461073121419176
53 -0.06944444444444445
837 1
J837 5	#dcdt_disc_eq[648.0,C]
326 0.04166666666666657
327 -0.07683295343641396
328 0.10461073121419176
329 -0.06944444444444445
838 1
J838 5	#dcdt_disc_eq[659.163674,A]
52 0.057491495713052954
54 -0.04478812321377206
56 -0.016220001176255626
58 0.003516628676974733
839 1
J839 5	#dcdt_disc_eq[659.163674,B]
53 0.057491495713052954
55 -0.04478812321377206
57 -0.016220001176255626
59 0.003516628676974733
840 1
J840 5	#dcdt_disc_eq[659.163674,C]
329 0.057491495713052954
330 -0.04478812321377206
331 -0.016220001176255626
332 0.003516628676974733
841 1
J841 5	#dcdt_disc_eq[694.436326,A]
52 -0.02415816237971967
54 0.049553334509588945
56 -0.010767432341783465
58 -0.014627739788085856
842 1
J842 5	#dcdt_disc_eq[694.436326,B]
53 -0.02415816237971967
55 0.049553334509588945
57 -0.010767432341783465
59 -0.014627739788085856
843 1
J843 5	#dcdt_disc_eq[694.436326,C]
329 -0.02415816237971967
330 0.049553334509588945
331 -0.010767432341783465
332 -0.014627739788085856
844 1
J844 5	#dcdt_disc_eq[720.0,A]
52 0.04166666666666657
54 -0.07683295343641396
56 0.10461073121419176
58 -0.06944444444444445
845 1
J845 5	#dcdt_disc_eq[720.0,B]
53 0.04166666666666657
55 -0.07683295343641396
57 0.10461073121419176
59 -0.06944444444444445
846 1
J846 5	#dcdt_disc_eq[720.0,C]
329 0.04166666666666657
330 -0.07683295343641396
331 0.10461073121419176
332 -0.06944444444444445
847 1
J847 5	#dcdt_disc_eq[731.163674,A]
58 0.057491495713052954
60 -0.04478812321377206
62 -0.016220001176255626
64 0.003516628676974733
848 1
J848 5	#dcdt_disc_eq[731.163674,B]
59 0.057491495713052954
61 -0.04478812321377206
63 -0.016220001176255626
65 0.003516628676974733
849 1
J849 5	#dcdt_disc_eq[731.163674,C]
332 0.057491495713052954
333 -0.04478812321377206
334 -0.016220001176255626
335 0.003516628676974733
850 1
J850 5	#dcdt_disc_eq[766.436326,A]
58 -0.02415816237971967
60 0.049553334509588945
62 -0.010767432341783465
64 -0.014627739788085856
851 1
J851 5	#dcdt_disc_eq[766.436326,B]
59 -0.02415816237971967
61 0.049553334509588945
63 -0.010767432341783465
65 -0.014627739788085856
852 1
J852 5	#dcdt_disc_eq[766.436326,C]
332 -0.02415816237971967
333 0.049553334509588945
334 -0.010767432341783465
335 -0.014627739788085856
853 1
J853 5	#dcdt_disc_eq[792.0,A]
58 0.04166666666666657
60 -0.07683295343641396
62 0.10461073121419176
64 -0.06944444444444445
854 1
J854 5	#dcdt_disc_eq[792.0,B]
59 0.04166666666666657
61 -0.07683295343641396
63 0.10461073121419176
65 -0.06944444444444445
855 1
J855 5	#dcdt_disc_eq[792.0,C]
332 0.04166666666666657
333 -0.07683295343641396
334 0.10461073121419176
335 -0.06944444444444445
856 1
J856 5	#dcdt_disc_eq[803.163674,A]
64 0.057491495713052954
66 -0.04478812321377206
68 -0.016220001176255626
70 0.003516628676974733
857 1
J857 5	#dcdt_disc_eq[803.163674,B]
65 0.057491495713052954
67 -0.04478812321377206
69 -0.016220001176255626
71 0.003516628676974733
858 1
J858 5	#dcdt_disc_eq[803.163674,C]
335 0.057491495713052954
336 -0.04478812321377206
337 -0.016220001176255626
338 0.003516628676974733
859 1
J859 5	#dcdt_disc_eq[838.436326,A]
64 -0.02415816237971967
66 0.049553334509588945
68 -0.010767432341783465
70 -0.014627739788085856
860 1
J860 5	#dcdt_disc_eq[838.436326,B]
65 -0.02415816237971967
67 0.049553334509588945
69 -0.010767432341783465
71 -0.014627739788085856
861 1
J861 5	#dcdt_disc_eq[838.436326,C]
335 -0.02415816237971967
336 0.049553334509588945
337 -0.010767432341783465
338 -0.014627739788085856
862 1
J862 5	#dcdt_disc_eq[864.0,A]
64 0.04166666666666657
66 -0.07683295343641396
68 0.10461073121419176
70 -0.06944444444444445
863 1
J863 5	#dcdt_disc_eq[864.0,B]
65 0.04166666666666657
67 -0.07683295343641396
69 0.10461073121419176
71 -0.06944444444444445
864 1
J864 5	#dcdt_disc_eq[864.0,C]
335 0.04166666666666657
336 -0.07683295343641396
337 0.10461073121419176
338 -0.06944444444444445
865 1
J865 5	#dcdt_disc_eq[875.163674,A]
70 0.057491495713052954
72 -0.04478812321377206
74 -0.016220001176255626
76 0.003516628676974733
866 1
J866 5	#dcdt_disc_eq[875.163674,B]
71 0.057491495713052954
73 -0.04478812321377206
75 -0.016220001176255626
77 0.003516628676974733
867 1
J867 5	#dcdt_disc_eq[875.163674,C]
338 0.057491495713052954
339 -0.04478812321377206
340 -0.016220001176255626
341 0.003516628676974733
868 1
J868 5	#dcdt_disc_eq[910.436326,A]
70 -0.02415816237971967
72 0.049553334509588945
74 -0.010767432341783465
76 -0.014627739788085856
869 1
J869 5	#dcdt_disc_eq[910.436326,B]
71 -0.02415816237971967
73 0.049553334509588945
75 -0.010767432341783465
77 -0.014627739788085856
870 1
J870 5	#dcdt_disc_eq[910.436326,C]
338 -0.02415816237971967
339 0.049553334509588945
340 -0.010767432341783465
341 -0.014627739788085856
871 1
J871 5	#dcdt_disc_eq[936.0,A]
70 0.04166666666666657
72 -0.07683295343641396
74 0.10461073121419176
76 -0.06944444444444445
872 1
J872 5	#dcdt_disc_eq[936.0,B]
71 0.04166666666666657
73 -0.07683295343641396
75 0.10461073121419176
77 -0.06944444444444445
873 1
J873 5	#dcdt_disc_eq[936.0,C]
338 0.04166666666666657
339 -0.07683295343641396
340 0.10461073121419176
341 -0.06944444444444445
874 1
J874 5	#dcdt_disc_eq[947.163674,A]
76 0.057491495713052954
78 -0.04478812321377206
80 -0.016220001176255626
82 0.003516628676974733
875 1
J875 5	#dcdt_disc_eq[947.163674,B]
77 0.057491495713052954
79 -0.04478812321377206
81 -0.016220001176255626
83 0.003516628676974733
876 1
J876 5	#dcdt_disc_eq[947.163674,C]
341 0.057491495713052954
342 -0.04478812321377206
343 -0.016220001176255626
344 0.003516628676974733
877 1
J877 5	#dcdt_disc_eq[982.436326,A]
76 -0.02415816237971967
78 0.049553334509588945
80 -0.010767432341783465
82 -0.014627739788085856
878 1
J878 5	#dcdt_disc_eq[982.436326,B]
77 -0.02415816237971967
79 0.049553334509588945
81 -0.010767432341783465
83 -0.014627739788085856
879 1
J879 5	#dcdt_disc_eq[982.436326,C]
341 -0.02415816237971967
342 0.049553334509588945
343 -0.010767432341783465
344 -0.014627739788085856
880 1
J880 5	#dcdt_disc_eq[1008.0,A]
76 0.04166666666666657
78 -0.07683295343641396
80 0.10461073121419176
82 -0.06944444444444445
881 1
J881 5	#dcdt_disc_eq[1008.0,B]
77 0.04166666666666657
79 -0.07683295343641396
81 0.10461073121419176
83 -0.06944444444444445
882 1
J882 5	#dcdt_disc_eq[1008.0,C]
341 0.04166666666666657
342 -0.07683295343641396
343 0.10461073121419176
344 -0.06944444444444445
883 1
J883 5	#dcdt_disc_eq[1019.163674,A]
82 0.057491495713052954
84 -0.04478812321377206
86 -0.016220001176255626
88 0.003516628676974733
884 1
J884 5	#dcdt_disc_eq[1019.163674,B]
83 0.057491495713052954
85 -0.04478812321377206
87 -0.016220001176255626
89 0.003516628676974733
885 1
J885 5	#dcdt_disc_eq[1019.163674,C]
344 0.057491495713052954
345 -0.04478812321377206
346 -0.016220001176255626
347 0.003516628676974733
886 1
J886 5	#dcdt_disc_eq[1054.436326,A]
82 -0.02415816237971967
84 0.049553334509588945
86 -0.010767432341783465
88 -0.014627739788085856
887 1
J887 5	#dcdt_disc_eq[1054.436326,B]
83 -0.02415816237971967
85 0.049553334509588945
87 -0.010767432341783465
89 -0.014627739788085856
888 1
J888 5	#dcdt_disc_eq[1054.436326,C]
344 -0.02415816237971967
345 0.049553334509588945
346 -0.010767432341783465
347 -0.014627739788085856
889 1
J889 5	#dcdt_disc_eq[1080.0,A]
82 0.04166666666666657
84 -0.07683295343641396
86 0.10461073121419176
88 -0.06944444444444445
890 1
J890 5	#dcdt_disc_eq[1080.0,B]
83 0.04166666666666657
85 -0.07683295343641396
87 0.10461073121419176
89 -0.06944444444444445
891 1
J891 5	#dcdt_disc_eq[1080.0,C]
344 0.04166666666666657
345 -0.07683295343641396
346 0.10461073121419176
347 -0.06944444444444445
892 1
J892 5	#dcdt_disc_eq[1091.163674,A]
88 0.057491495713052954
90 -0.04478812321377206
92 -0.016220001176255626
94 0.003516628676974733
893 1
J893 5	#dcdt_disc_eq[1091.163674,B]
89 0.057491495713052954
91 -0.04478812321377206
93 -0.016220001176255626
95 0.003516628676974733
894 1
J894 5	#dcdt_disc_eq[1091.163674,C]
347 0.057491495713052954
348 -0.04478812321377206
349 -0.016220001176255626
350 0.003516628676974733
895 1
J895 5	#dcdt_disc_eq[1126.436326,A]
88 -0.02415816237971967
90 0.049553334509588945
92 -0.010767432341783465
94 -0.014627739788085856
896 1
J896 5	#dcdt_disc_eq[1126.436326,B]
89 -0.02415816237971967
91 0.049553334509588945
93 -0.010767432341783465
95 -0.014627739788085856
897 1
J897 5	#dcdt_disc_eq[1126.436326,C]
347 -0.02415816237971967
348 0.049553334509588945
349 -0.010767432341783465
350 -0.014627739788085856
898 1
J898 5	#dcdt_disc_eq[1152.0,A]
88 0.04166666666666657
90 -0.07683295343641396
92 0.10461073121419176
94 -0.06944444444444445
899 1
J899 5	#dcdt_disc_eq[1152.0,B]
89 0.04166666666666657
91 -0.07683295343641396
93 0.10461073121419176
95 -0.06944444444444445
900 1
J900 5	#dcdt_disc_eq[1152.0,C]
347 0.04166666666666657
348 -0.07683295343641396
349 0.10461073121419176
350 -0.06944444444444445
901 1
J901 5	#dcdt_disc_eq[1163.163674,A]
94 0.057491495713052954
96 -0.04478812321377206
98 -0.016220001176255626
100 0.003516628676974733
902 1
J902 5	#dcdt_disc_eq[1163.163674,B]
95 0.057491495713052954
97 -0.04478812321377206
99 -0.016220001176255626
101 0.003516628676974733
903 1
J903 5	#dcdt_disc_eq[1163.163674,C]
350 0.057491495713052954
351 -0.04478812321377206
352 -0.016220001176255626
353 0.003516628676974733
904 1
J904 5	#dcdt_disc_eq[1198.436326,A]
94 -0.02415816237971967
96 0.049553334509588945
98 -0.010767432341783465
100 -0.014627739788085856
905 1
J905 5	#dcdt_disc_eq[1198.436326,B]
95 -0.02415816237971967
97 0.049553334509588945
99 -0.010767432341783465
101 -0.014627739788085856
906 1
J906 5	#dcdt_disc_eq[1198.436326,C]
350 -0.02415816237971967
351 0.049553334509588945
352 -0.010767432341783465
353 -0.014627739788085856
907 1
J907 5	#dcdt_disc_eq[1224.0,A]
94 0.04166666666666657
96 -0.07683295343641396
98 0.10461073121419176
100 -0.06944444444444445
908 1
J908 5	#dcdt_disc_eq[1224.0,B]
95 0.04166666666666657
97 -0.07683295343641396
99 0.10461073121419176
101 -0.06944444444444445
909 1
J909 5	#dcdt_disc_eq[1224.0,C]
350 0.04166666666666657
351 -0.07683295343641396
352 0.10461073121419176
353 -0.06944444444444445
910 1
J910 5	#dcdt_disc_eq[1235.163674,A]
100 0.057491495713052954
102 -0.04478812321377206
104 -0.016220001176255626
106 0.003516628676974733
911 1
J911 5	#dcdt_disc_eq[1235.163674,B]
101 0.057491495713052954
103 -0.04478812321377206
105 -0.016220001176255626
107 0.003516628676974733
912 1
J912 5	#dcdt_disc_eq[1235.163674,C]
353 0.057491495713052954
354 -0.04478812321377206
355 -0.016220001176255626
356 0.003516628676974733
913 1
J913 5	#dcdt_disc_eq[1270.436326,A]
100 -0.02415816237971967
102 0.049553334509588945
104 -0.010767432341783465
106 -0.014627739788085856
914 1
J914 5	#dcdt_disc_eq[1270.436326,B]
101 -0.02415816237971967
103 0.049553334509588945
105 -0.010767432341783465
107 -0.014627739788085856
915 1
J915 5	#dcdt_disc_eq[1270.436326,C]
353 -0.02415816237971967
354 0.049553334509588945
355 -0.010767432341783465
356 -0.014627739788085856
916 1
J916 5	#dcdt_disc_eq[1296.0,A]
100 0.04166666666666657
102 -0.07683295343641396
104 0.10461073121419176
106 -0.06944444444444445
917 1
J917 5	#dcdt_disc_eq[1296.0,B]
101 0.04166666666666657
103 -0.07683295343641396
105 0.10461073121419176
107 -0.06944444444444445
918 1
J918 5	#dcdt_disc_eq[1296.0,C]
353 0.04166666666666657
354 -0.07683295343641396
355 0.10461073121419176
356 -0.06944444444444445
919 1
J919 5	#dcdt_disc_eq[1307.163674,A]
106 0.057491495713052954
108 -0.04478812321377206
110 -0.016220001176255626
112 0.003516628676974733
920 1
J920 5	#dcdt_disc_eq[1307.163674,B]
107 0.057491495713052954
109 -0.04478812321377206
111 -0.016220001176255626
113 0.003516628676974733
921 1
J921 5	#dcdt_disc_eq[1307.163674,C]
356 0.057491495713052954
357 -0.04478812321377206
358 -0.016220001176255626
359 0.003516628676974733
922 1
J922 5	#dcdt_disc_eq[1342.436326,A]
106 -0.02415816237971967
108 0.049553334509588945
110 -0.010767432341783465
112 -0.014627739788085856
923 1
J923 5	#dcdt_disc_eq[1342.436326,B]
107 -0.02415816237971967
109 0.049553334509588945
111 -0.010767432341783465
113 -0.014627739788085856
924 1
J924 5	#dcdt_disc_eq[1342.436326,C]
356 -0.02415816237971967
357 0.049553334509588945
358 -0.010767432341783465
359 -0.014627739788085856
925 1
J925 5	#dcdt_disc_eq[1368.0,A]
106 0.04166666666666657
108 -0.07683295343641396
110 0.10461073121419176
112 -0.06944444444444445
926 1
J926 5	#dcdt_disc_eq[1368.0,B]
107 0.04166666666666657
109 -0.07683295343641396
111 0.10461073121419176
113 -0.06944444444444445
927 1
J927 5	#dcdt_disc_eq[1368.0,C]
356 0.04166666666666657
357 -0.07683295343641396
358 0.10461073121419176
359 -0.06944444444444445
928 1
J928 5	#dcdt_disc_eq[1379.163674,A]
112 0.057491495713052954
114 -0.04478812321377206
116 -0.016220001176255626
118 0.003516628676974733
929 1
J929 5	#dcdt_disc_eq[1379.163674,B]
113 0.057491495713052954
115 -0.04478812321377206
117 -0.016220001176255626
119 0.003516628676974733
930 1
J930 5	#dcdt_disc_eq[1379.163674,C]
359 0.057491495713052954
360 -0.04478812321377206
361 -0.016220001176255626
362 0.003516628676974733
931 1
J931 5	#dcdt_disc_eq[1414.436326,A]
112 -0.02415816237971967
114 0.049553334509588945
116 -0.010767432341783465
118 -0.014627739788085856
932 1
J932 5	#dcdt_disc_eq[1414.436326,B]
113 -0.02415816237971967
115 0.049553334509588945
117 -0.010767432341783465
119 -0.014627739788085856
933 1
J933 5	#dcdt_disc_eq[1414.436326,C]
359 -0.02415816237971967
360 0.049553334509588945
361 -0.010767432341783465
362 -0.014627739788085856
934 1
J934 5	#dcdt_disc_eq[1440.0,A]
112 0.04166666666666657
114 -0.07683295343641396
116 0.10461073121419176
118 -0.06944444444444445
935 1
J935 5	#dcdt_disc_eq[1440.0,B]
113 0.04166666666666657
115 -0.07683295343641396
117 0.10461073121419176
119 -0.06944444444444445
936 1
J936 5	#dcdt_disc_eq[1440.0,C]
359 0.04166666666666657
360 -0.07683295343641396
361 0.10461073121419176
362 -0.06944444444444445
937 1
J937 5	#dcdt_disc_eq[1451.163674,A]
118 0.057491495713052954
120 -0.04478812321377206
122 -0.016220001176255626
124 0.003516628676974733
938 1
J938 5	#dcdt_disc_eq[1451.163674,B]
119 0.057491495713052954
121 -0.04478812321377206
123 -0.016220001176255626
125 0.003516628676974733
939 1
J939 5	#dcdt_disc_eq[1451.163674,C]
362 0.057491495713052954
363 -0.04478812321377206
364 -0.016220001176255626
365 0.003516628676974733
940 1
J940 5	#dcdt_disc_eq[1486.436326,A]
118 -0.02415816237971967
120 0.049553334509588945
122 -0.010767432341783465
124 -0.014627739788085856
941 1
J941 5	#dcdt_disc_eq[1486.436326,B]
119 -0.02415816237971967
121 0.049553334509588945
123 -0.010767432341783465
125 -0.014627739788085856
942 1
J942 5	#dcdt_disc_eq[1486.436326,C]
362 -0.02415816237971967
363 0.049553334509588945
364 -0.010767432341783465
365 -0.014627739788085856
943 1
J943 5	#dcdt_disc_eq[1512.0,A]
118 0.04166666666666657
120 -0.07683295343641396
122 0.10461073121419176
124 -0.06944444444444445
944 1
J944 5	#dcdt_disc_eq[1512.0,B]
119 0.04166666666666657
121 -0.07683295343641396
123 0.10461073121419176
125 -0.06944444444444445
945 1
J945 5	#dcdt_disc_eq[1512.0,C]
362 0.04166666666666657
363 -0.07683295343641396
364 0.10461073121419176
365 -0.06944444444444445
946 1
J946 5	#dcdt_disc_eq[1523.163674,A]
124 0.057491495713052954
126 -0.04478812321377206
128 -0.016220001176255626
130 0.003516628676974733
947 1
J947 5	#dcdt_disc_eq[1523.163674,B]
125 0.057491495713052954
127 -0.04478812321377206
129 -0.016220001176255626
131 0.003516628676974733
948 1
J948 5	#dcdt_disc_eq[1523.163674,C]
365 0.057491495713052954
366 -0.04478812321377206
367 -0.016220001176255626
368 0.003516628676974733
949 1
J949 5	#dcdt_disc_eq[1558.436326,A]
124 -0.02415816237971967
126 0.049553334509588945
128 -0.010767432341783465
130 -0.014627739788085856
950 1
J950 5	#dcdt_disc_eq[1558.436326,B]
125 -0.02415816237971967
127 0.049553334509588945
129 -0.010767432341783465
131 -0.014627739788085856
951 1
J951 5	#dcdt_disc_eq[1558.436326,C]
365 -0.02415816237971967
366 0.049553334509588945
367 -0.010767432341783465
368 -0.014627739788085856
952 1
J952 5	#dcdt_disc_eq[1584.0,A]
124 0.04166666666666657
126 -0.07683295343641396
128 0.10461073121419176
130 -0.06944444444444445
953 1
J953 5	#dcdt_disc_eq[1584.0,B]
125 0.04166666666666657
127 -0.07683295343641396
129 0.10461073121419176
131 -0.06944444444444445
954 1
J954 5	#dcdt_disc_eq[1584.0,C]
365 0.04166666666666657
366 -0.07683295343641396
367 0.10461073121419176
368 -0.06944444444444445
955 1
J955 5	#dcdt_disc_eq[1595.163674,A]
130 0.057491495713052954
132 -0.04478812321377206
134 -0.016220001176255626
136 0.003516628676974733
956 1
J956 5	#dcdt_disc_eq[1595.163674,B]
131 0.057491495713052954
133 -0.04478812321377206
135 -0.016220001176255626
137 0.003516628676974733
957 1
J957 5	#dcdt_disc_eq[1595.163674,C]
368 0.057491495713052954
369 -0.04478812321377206
370 -0.016220001176255626
371 0.003516628676974733
958 1
J958 5	#dcdt_disc_eq[1630.436326,A]
130 -0.02415816237971967
132 0.049553334509588945
134 -0.010767432341783465
136 -0.014627739788085856
959 1
J959 5	#dcdt_disc_eq[1630.436326,B]
131 -0.02415816237971967
133 0.049553334509588945
135 -0.010767432341783465
137 -0.014627739788085856
960 1
J960 5	#dcdt_disc_eq[1630.436326,C]
368 -0.02415816237971967
369 0.049553334509588945
370 -0.010767432341783465
371 -0.014627739788085856
961 1
J961 5	#dcdt_disc_eq[1656.0,A]
130 0.04166666666666657
132 -0.07683295343641396
134 0.10461073121419176
136 -0.06944444444444445
962 1
J962 5	#dcdt_disc_eq[1656.0,B]
131 0.04166666666666657
133 -0.07683295343641396
135 0.10461073121419176
137 -0.06944444444444445
963 1
J963 5	#dcdt_disc_eq[1656.0,C]
368 0.04166666666666657
369 -0.07683295343641396
370 0.10461073121419176
371 -0.06944444444444445
964 1
J964 5	#dcdt_disc_eq[1667.163674,A]
136 0.057491495713052954
138 -0.04478812321377206
140 -0.016220001176255626
142 0.003516628676974733
965 1
J965 5	#dcdt_disc_eq[1667.163674,B]
137 0.057491495713052954
139 -0.04478812321377206
141 -0.016220001176255626
143 0.003516628676974733
966 1
J966 5	#dcdt_disc_eq[1667.163674,C]
371 0.057491495713052954
372 -0.04478812321377206
373 -0.016220001176255626
374 0.003516628676974733
967 1
J967 5	#dcdt_disc_eq[1702.436326,A]
136 -0.02415816237971967
138 0.049553334509588945
140 -0.010767432341783465
142 -0.014627739788085856
968 1
J968 5	#dcdt_disc_eq[1702.436326,B]
137 -0.02415816237971967
139 0.049553334509588945
141 -0.010767432341783465
143 -0.014627739788085856
969 1
J969 5	#dcdt_disc_eq[1702.436326,C]
371 -0.02415816237971967
372 0.049553334509588945
373 -0.010767432341783465
374 -0.014627739788085856
970 1
J970 5	#dcdt_disc_eq[1728.0,A]
136 0.04166666666666657
138 -0.07683295343641396
140 0.10461073121419176
142 -0.06944444444444445
971 1
J971 5	#dcdt_disc_eq[1728.0,B]
137 0.04166666666666657
139 -0.07683295343641396
141 0.10461073121419176
143 -0.06944444444444445
972 1
J972 5	#dcdt_disc_eq[1728.0,C]
371 0.04166666666666657
372 -0.07683295343641396
373 0.10461073121419176
374 -0.06944444444444445
973 1
J973 5	#dcdt_disc_eq[1739.163674,A]
142 0.057491495713052954
144 -0.04478812321377206
146 -0.016220001176255626
148 0.003516628676974733
974 1
J974 5	#dcdt_disc_eq[1739.163674,B]
143 0.057491495713052954
145 -0.04478812321377206
147 -0.016220001176255626
149 0.003516628676974733
975 1
J975 5	#dcdt_disc_eq[1739.163674,C]
374 0.057491495713052954
375 -0.04478812321377206
376 -0.016220001176255626
377 0.003516628676974733
976 1
J976 5	#dcdt_disc_eq[1774.436326,A]
142 -0.02415816237971967
144 0.049553334509588945
146 -0.010767432341783465
148 -0.014627739788085856
977 1
J977 5	#dcdt_disc_eq[1774.436326,B]
143 -0.02415816237971967
145 0.049553334509588945
147 -0.010767432341783465
149 -0.014627739788085856
978 1
J978 5	#dcdt_disc_eq[1774.436326,C]
374 -0.02415816237971967
375 0.049553334509588945
376 -0.010767432341783465
377 -0.014627739788085856
979 1
J979 5	#dcdt_disc_eq[1800.0,A]
142 0.04166666666666657
144 -0.07683295343641396
146 0.10461073121419176
148 -0.06944444444444445
980 1
J980 5	#dcdt_disc_eq[1800.0,B]
143 0.04166666666666657
145 -0.07683295343641396
147 0.10461073121419176
149 -0.06944444444444445
981 1
J981 5	#dcdt_disc_eq[1800.0,C]
374 0.04166666666666657
375 -0.07683295343641396
376 0.10461073121419176
377 -0.06944444444444445
982 1
J982 5	#dcdt_disc_eq[1811.163674,A]
148 0.057491495713052954
150 -0.04478812321377206
152 -0.016220001176255626
154 0.003516628676974733
983 1
J983 5	#dcdt_disc_eq[1811.163674,B]
149 0.057491495713052954
151 -0.04478812321377206
153 -0.016220001176255626
155 0.003516628676974733
984 1
J984 5	#dcdt_disc_eq[1811.163674,C]
377 0.057491495713052954
378 -0.04478812321377206
379 -0.016220001176255626
380 0.003516628676974733
985 1
J985 5	#dcdt_disc_eq[1846.436326,A]
148 -0.02415816237971967
150 0.049553334509588945
152 -0.010767432341783465
154 -0.014627739788085856
986 1
J986 5	#dcdt_disc_eq[1846.436326,B]
149 -0.02415816237971967
151 0.049553334509588945
153 -0.010767432341783465
155 -0.014627739788085856
987 1
J987 5	#dcdt_disc_eq[1846.436326,C]
377 -0.02415816237971967
378 0.049553334509588945
379 -0.010767432341783465
380 -0.014627739788085856
988 1
J988 5	#dcdt_disc_eq[1872.0,A]
148 0.04166666666666657
150 -0.07683295343641396
152 0.10461073121419176
154 -0.06944444444444445
989 1
J989 5	#dcdt_disc_eq[1872.0,B]
149 0.04166666666666657
151 -0.07683295343641396
153 0.10461073121419176
155 -0.06944444444444445
990 1
J990 5	#dcdt_disc_eq[1872.0,C]
377 0.04166666666666657
378 -0.07683295343641396
379 0.10461073121419176
380 -0.06944444444444445
991 1
J991 5	#dcdt_disc_eq[1883.163674,A]
154 0.057491495713052954
156 -0.04478812321377206
158 -0.016220001176255626
160 0.003516628676974733
992 1
J992 5	#dcdt_disc_eq[1883.163674,B]
155 0.057491495713052954
157 -0.04478812321377206
159 -0.016220001176255626
161 0.003516628676974733
993 1
J993 5	#dcdt_disc_eq[1883.163674,C]
380 0.057491495713052954
381 -0.04478812321377206
382 -0.016220001176255626
383 0.003516628676974733
994 1
J994 5	#dcdt_disc_eq[1918.436326,A]
154 -0.02415816237971967
156 0.049553334509588945
158 -0.010767432341783465
160 -0.014627739788085856
995 1
J995 5	#dcdt_disc_eq[1918.436326,B]
155 -0.02415816237971967
157 0.049553334509588945
159 -0.010767432341783465
161 -0.014627739788085856
996 1
J996 5	#dcdt_disc_eq[1918.436326,C]
380 -0.02415816237971967
381 0.049553334509588945
382 -0.010767432341783465
383 -0.014627739788085856
997 1
J997 5	#dcdt_disc_eq[1944.0,A]
154 0.04166666666666657
156 -0.07683295343641396
158 0.10461073121419176
160 -0.06944444444444445
998 1
J998 5	#dcdt_disc_eq[1944.0,B]
155 0.04166666666666657
157 -0.07683295343641396
159 0.10461073121419176
161 -0.06944444444444445
999 1
J999 5	#dcdt_disc_eq[1944.0,C]
380 0.04166666666666657
381 -0.07683295343641396
382 0.10461073121419176
383 -0.06944444444444445
1000 1
J1000 5	#dcdt_disc_eq[1955.163674,A]
160 0.057491495713052954
162 -0.04478812321377206
164 -0.016220001176255626
166 0.003516628676974733
1001 1
J1001 5	#dcdt_disc_eq[1955.163674,B]
161 0.057491495713052954
163 -0.04478812321377206
165 -0.016220001176255626
167 0.003516628676974733
1002 1
J1002 5	#dcdt_disc_eq[1955.163674,C]
383 0.057491495713052954
384 -0.04478812321377206
385 -0.016220001176255626
386 0.003516628676974733
1003 1
J1003 5	#dcdt_disc_eq[1990.436326,A]
160 -0.02415816237971967
162 0.049553334509588945
164 -0.010767432341783465
166 -0.014627739788085856
1004 1
J1004 5	#dcdt_disc_eq[1990.436326,B]
161 -0.02415816237971967
163 0.049553334509588945
165 -0.010767432341783465
167 -0.014627739788085856
1005 1
J1005 5	#dcdt_disc_eq[1990.436326,C]
383 -0.02415816237971967
384 0.049553334509588945
385 -0.010767432341783465
386 -0.014627739788085856
1006 1
J1006 5	#dcdt_disc_eq[2016.0,A]
160 0.04166666666666657
162 -0.07683295343641396
164 0.10461073121419176
166 -0.06944444444444445
1007 1
J1007 5	#dcdt_disc_eq[2016.0,B]
161 0.04166666666666657
163 -0.07683295343641396
165 0.10461073121419176
167 -0.06944444444444445
1008 1
J1008 5	#dcdt_disc_eq[2016.0,C]
383 0.04166666666666657
384 -0.07683295343641396
385 0.10461073121419176
386 -0.06944444444444445
1009 1
J1009 5	#dcdt_disc_eq[2027.163674,A]
166 0.057491495713052954
168 -0.04478812321377206
170 -0.016220001176255626
172 0.003516628676974733
1010 1
J1010 5	#dcdt_disc_eq[2027.163674,B]
167 0.057491495713052954
169 -0.04478812321377206
171 -0.016220001176255626
173 0.003516628676974733
1011 1
J1011 5	#dcdt_disc_eq[2027.163674,C]
386 0.057491495713052954
387 -0.04478812321377206
388 -0.016220001176255626
389 0.003516628676974733
1012 1
J1012 5	#dcdt_disc_eq[2062.436326,A]
166 -0.02415816237971967
168 0.049553334509588945
170 -0.010767432341783465
172 -0.014627739788085856
1013 1
J1013 5	#dcdt_disc_eq[2062.436326,B]
167 -0.02415816237971967
169 0.049553334509588945
171 -0.010767432341783465
173 -0.014627739788085856
1014 1
J1014 5	#dcdt_disc_eq[2062.436326,C]
386 -0.02415816237971967
387 0.049553334509588945
388 -0.010767432341783465
389 -0.014627739788085856
1015 1
J1015 5	#dcdt_disc_eq[2088.0,A]
166 0.04166666666666657
168 -0.07683295343641396
170 0.10461073121419176
172 -0.06944444444444445
1016 1
J1016 5	#dcdt_disc_eq[2088.0,B]
167 0.04166666666666657
169 -0.07683295343641396
171 0.10461073121419176
173 -0.06944444444444445
1017 1
J1017 5	#dcdt_disc_eq[2088.0,C]
386 0.04166666666666657
387 -0.07683295343641396
388 0.10461073121419176
389 -0.06944444444444445
1018 1
J1018 5	#dcdt_disc_eq[2099.163674,A]
172 0.057491495713052954
174 -0.04478812321377206
176 -0.016220001176255626
178 0.003516628676974733
1019 1
J1019 5	#dcdt_disc_eq[2099.163674,B]
173 0.057491495713052954
175 -0.04478812321377206
177 -0.016220001176255626
179 0.003516628676974733
1020 1
J1020 5	#dcdt_disc_eq[2099.163674,C]
389 0.057491495713052954
390 -0.04478812321377206
391 -0.016220001176255626
392 0.003516628676974733
1021 1
J1021 5	#dcdt_disc_eq[2134.436326,A]
172 -0.02415816237971967
174 0.049553334509588945
176 -0.010767432341783465
178 -0.014627739788085856
1022 1
J1022 5	#dcdt_disc_eq[2134.436326,B]
173 -0.02415816237971967
175 0.049553334509588945
177 -0.010767432341783465
179 -0.014627739788085856
1023 1
J1023 5	#dcdt_disc_eq[2134.436326,C]
389 -0.02415816237971967
390 0.049553334509588945
391 -0.010767432341783465
392 -0.014627739788085856
1024 1
J1024 5	#dcdt_disc_eq[2160.0,A]
172 0.04166666666666657
174 -0.07683295343641396
176 0.10461073121419176
178 -0.06944444444444445
1025 1
J1025 5	#dcdt_disc_eq[2160.0,B]
173 0.04166666666666657
175 -0.07683295343641396
177 0.10461073121419176
179 -0.06944444444444445
1026 1
J1026 5	#dcdt_disc_eq[2160.0,C]
389 0.04166666666666657
390 -0.07683295343641396
391 0.10461073121419176
392 -0.06944444444444445
1027 1
J1027 5	#dcdt_disc_eq[2171.163674,A]
178 0.057491495713052954
180 -0.04478812321377206
182 -0.016220001176255626
184 0.003516628676974733
1028 1
J1028 5	#dcdt_disc_eq[2171.163674,B]
179 0.057491495713052954
181 -0.04478812321377206
183 -0.016220001176255626
185 0.003516628676974733
1029 1
J1029 5	#dcdt_disc_eq[2171.163674,C]
392 0.057491495713052954
393 -0.04478812321377206
394 -0.016220001176255626
395 0.003516628676974733
1030 1
J1030 5	#dcdt_disc_eq[2206.436326,A]
178 -0.02415816237971967
180 0.049553334509588945
182 -0.010767432341783465
184 -0.014627739788085856
1031 1
J1031 5	#dcdt_disc_eq[2206.436326,B]
179 -0.02415816237971967
181 0.049553334509588945
183 -0.010767432341783465
185 -0.014627739788085856
1032 1
J1032 5	#dcdt_disc_eq[2206.436326,C]
392 -0.02415816237971967
393 0.049553334509588945
394 -0.010767432341783465
395 -0.014627739788085856
1033 1
J1033 5	#dcdt_disc_eq[2232.0,A]
178 0.04166666666666657
180 -0.07683295343641396
182 0.10461073121419176
184 -0.06944444444444445
1034 1
J1034 5	#dcdt_disc_eq[2232.0,B]
179 0.04166666666666657
181 -0.07683295343641396
183 0.10461073121419176
185 -0.06944444444444445
1035 1
J1035 5	#dcdt_disc_eq[2232.0,C]
392 0.04166666666666657
393 -0.07683295343641396
394 0.10461073121419176
395 -0.06944444444444445
1036 1
J1036 5	#dcdt_disc_eq[2243.163674,A]
184 0.057491495713052954
186 -0.04478812321377206
188 -0.016220001176255626
190 0.003516628676974733
1037 1
J1037 5	#dcdt_disc_eq[2243.163674,B]
185 0.057491495713052954
187 -0.04478812321377206
189 -0.016220001176255626
191 0.003516628676974733
1038 1
J1038 5	#dcdt_disc_eq[2243.163674,C]
395 0.057491495713052954
396 -0.04478812321377206
397 -0.016220001176255626
398 0.003516628676974733
1039 1
J1039 5	#dcdt_disc_eq[2278.436326,A]
184 -0.02415816237971967
186 0.049553334509588945
188 -0.010767432341783465
190 -0.014627739788085856
1040 1
J1040 5	#dcdt_disc_eq[2278.436326,B]
185 -0.02415816237971967
187 0.049553334509588945
189 -0.010767432341783465
191 -0.014627739788085856
1041 1
J1041 5	#dcdt_disc_eq[2278.436326,C]
395 -0.02415816237971967
396 0.049553334509588945
397 -0.010767432341783465
398 -0.014627739788085856
1042 1
J1042 5	#dcdt_disc_eq[2304.0,A]
184 0.04166666666666657
186 -0.07683295343641396
188 0.10461073121419176
190 -0.06944444444444445
1043 1
J1043 5	#dcdt_disc_eq[2304.0,B]
185 0.04166666666666657
187 -0.07683295343641396
189 0.10461073121419176
191 -0.06944444444444445
1044 1
J1044 5	#dcdt_disc_eq[2304.0,C]
395 0.04166666666666657
396 -0.07683295343641396
397 0.10461073121419176
398 -0.06944444444444445
1045 1
J1045 5	#dcdt_disc_eq[2315.163674,A]
190 0.057491495713052954
192 -0.04478812321377206
194 -0.016220001176255626
196 0.003516628676974733
1046 1
J1046 5	#dcdt_disc_eq[2315.163674,B]
191 0.057491495713052954
193 -0.04478812321377206
195 -0.016220001176255626
197 0.003516628676974733
1047 1
J1047 5	#dcdt_disc_eq[2315.163674,C]
398 0.057491495713052954
399 -0.04478812321377206
400 -0.016220001176255626
401 0.003516628676974733
1048 1
J1048 5	#dcdt_disc_eq[2350.436326,A]
190 -0.02415816237971967
192 0.049553334509588945
194 -0.010767432341783465
196 -0.014627739788085856
1049 1
J1049 5	#dcdt_disc_eq[2350.436326,B]
191 -0.02415816237971967
193 0.049553334509588945
195 -0.010767432341783465
197 -0.014627739788085856
1050 1
J1050 5	#dcdt_disc_eq[2350.436326,C]
398 -0.02415816237971967
399 0.049553334509588945
400 -0.010767432341783465
401 -0.014627739788085856
1051 1
J1051 5	#dcdt_disc_eq[2376.0,A]
190 0.04166666666666657
192 -0.07683295343641396
194 0.10461073121419176
196 -0.06944444444444445
1052 1
J1052 5	#dcdt_disc_eq[2376.0,B]
191 0.04166666666666657
193 -0.07683295343641396
195 0.10461073121419176
197 -0.06944444444444445
1053 1
J1053 5	#dcdt_disc_eq[2376.0,C]
398 0.04166666666666657
399 -0.07683295343641396
400 0.10461073121419176
401 -0.06944444444444445
1054 1
J1054 5	#dcdt_disc_eq[2387.163674,A]
196 0.057491495713052954
198 -0.04478812321377206
200 -0.016220001176255626
202 0.003516628676974733
1055 1
J1055 5	#dcdt_disc_eq[2387.163674,B]
197 0.057491495713052954
199 -0.04478812321377206
201 -0.016220001176255626
203 0.003516628676974733
1056 1
J1056 5	#dcdt_disc_eq[2387.163674,C]
401 0.057491495713052954
402 -0.04478812321377206
403 -0.016220001176255626
404 0.003516628676974733
1057 1
J1057 5	#dcdt_disc_eq[2422.436326,A]
196 -0.02415816237971967
198 0.049553334509588945
200 -0.010767432341783465
202 -0.014627739788085856
1058 1
J1058 5	#dcdt_disc_eq[2422.436326,B]
197 -0.02415816237971967
199 0.049553334509588945
201 -0.010767432341783465
203 -0.014627739788085856
1059 1
J1059 5	#dcdt_disc_eq[2422.436326,C]
401 -0.02415816237971967
402 0.049553334509588945
403 -0.010767432341783465
404 -0.014627739788085856
1060 1
J1060 5	#dcdt_disc_eq[2448.0,A]
196 0.04166666666666657
198 -0.07683295343641396
200 0.10461073121419176
202 -0.06944444444444445
1061 1
J1061 5	#dcdt_disc_eq[2448.0,B]
197 0.04166666666666657
199 -0.07683295343641396
201 0.10461073121419176
203 -0.06944444444444445
1062 1
J1062 5	#dcdt_disc_eq[2448.0,C]
401 0.04166666666666657
402 -0.07683295343641396
403 0.10461073121419176
404 -0.06944444444444445
1063 1
J1063 5	#dcdt_disc_eq[2459.163674,A]
202 0.057491495713052954
204 -0.04478812321377206
206 -0.016220001176255626
208 0.003516628676974733
1064 1
J1064 5	#dcdt_disc_eq[2459.163674,B]
203 0.057491495713052954
205 -0.04478812321377206
207 -0.016220001176255626
209 0.003516628676974733
1065 1
J1065 5	#dcdt_disc_eq[2459.163674,C]
404 0.057491495713052954
405 -0.04478812321377206
406 -0.016220001176255626
407 0.003516628676974733
1066 1
J1066 5	#dcdt_disc_eq[2494.436326,A]
202 -0.02415816237971967
204 0.049553334509588945
206 -0.010767432341783465
208 -0.014627739788085856
1067 1
J1067 5	#dcdt_disc_eq[2494.436326,B]
203 -0.02415816237971967
205 0.049553334509588945
207 -0.010767432341783465
209 -0.014627739788085856
1068 1
J1068 5	#dcdt_disc_eq[2494.436326,C]
404 -0.02415816237971967
405 0.049553334509588945
406 -0.010767432341783465
407 -0.014627739788085856
1069 1
J1069 5	#dcdt_disc_eq[2520.0,A]
202 0.04166666666666657
204 -0.07683295343641396
206 0.10461073121419176
208 -0.06944444444444445
1070 1
J1070 5	#dcdt_disc_eq[2520.0,B]
203 0.04166666666666657
205 -0.07683295343641396
207 0.10461073121419176
209 -0.06944444444444445
1071 1
J1071 5	#dcdt_disc_eq[2520.0,C]
404 0.04166666666666657
405 -0.07683295343641396
406 0.10461073121419176
407 -0.06944444444444445
1072 1
J1072 5	#dcdt_disc_eq[2531.163674,A]
208 0.057491495713052954
210 -0.04478812321377206
212 -0.016220001176255626
214 0.003516628676974733
1073 1
J1073 5	#dcdt_disc_eq[2531.163674,B]
209 0.057491495713052954
211 -0.04478812321377206
213 -0.016220001176255626
215 0.003516628676974733
1074 1
J1074 5	#dcdt_disc_eq[2531.163674,C]
407 0.057491495713052954
408 -0.04478812321377206
409 -0.016220001176255626
410 0.003516628676974733
1075 1
J1075 5	#dcdt_disc_eq[2566.436326,A]
208 -0.02415816237971967
210 0.049553334509588945
212 -0.010767432341783465
214 -0.014627739788085856
1076 1
J1076 5	#dcdt_disc_eq[2566.436326,B]
209 -0.02415816237971967
211 0.049553334509588945
213 -0.010767432341783465
215 -0.014627739788085856
1077 1
J1077 5	#dcdt_disc_eq[2566.436326,C]
407 -0.02415816237971967
408 0.049553334509588945
409 -0.010767432341783465
410 -0.014627739788085856
1078 1
J1078 5	#dcdt_disc_eq[2592.0,A]
208 0.04166666666666657
210 -0.07683295343641396
212 0.10461073121419176
214 -0.06944444444444445
1079 1
J1079 5	#dcdt_disc_eq[2592.0,B]
209 0.04166666666666657
211 -0.07683295343641396
213 0.10461073121419176
215 -0.06944444444444445
1080 1
J1080 5	#dcdt_disc_eq[2592.0,C]
407 0.04166666666666657
408 -0.07683295343641396
409 0.10461073121419176
410 -0.06944444444444445
1081 1
J1081 5	#dcdt_disc_eq[2603.163674,A]
214 0.057491495713052954
216 -0.04478812321377206
218 -0.016220001176255626
220 0.003516628676974733
1082 1
J1082 5	#dcdt_disc_eq[2603.163674,B]
215 0.057491495713052954
217 -0.04478812321377206
219 -0.016220001176255626
221 0.003516628676974733
1083 1
J1083 5	#dcdt_disc_eq[2603.163674,C]
410 0.057491495713052954
411 -0.04478812321377206
412 -0.016220001176255626
413 0.003516628676974733
1084 1
J1084 5	#dcdt_disc_eq[2638.436326,A]
214 -0.02415816237971967
216 0.049553334509588945
218 -0.010767432341783465
220 -0.014627739788085856
1085 1
J1085 5	#dcdt_disc_eq[2638.436326,B]
215 -0.02415816237971967
217 0.049553334509588945
219 -0.010767432341783465
221 -0.014627739788085856
1086 1
J1086 5	#dcdt_disc_eq[2638.436326,C]
410 -0.02415816237971967
411 0.049553334509588945
412 -0.010767432341783465
413 -0.014627739788085856
1087 1
J1087 5	#dcdt_disc_eq[2664.0,A]
214 0.04166666666666657
216 -0.07683295343641396
218 0.10461073121419176
220 -0.06944444444444445
1088 1
J1088 5	#dcdt_disc_eq[2664.0,B]
215 0.04166666666666657
217 -0.07683295343641396
219 0.10461073121419176
221 -0.06944444444444445
1089 1
J1089 5	#dcdt_disc_eq[2664.0,C]
410 0.04166666666666657
411 -0.07683295343641396
412 0.10461073121419176
413 -0.06944444444444445
1090 1
J1090 5	#dcdt_disc_eq[2675.163674,A]
220 0.057491495713052954
222 -0.04478812321377206
224 -0.016220001176255626
226 0.003516628676974733
1091 1
J1091 5	#dcdt_disc_eq[2675.163674,B]
221 0.057491495713052954
223 -0.04478812321377206
225 -0.016220001176255626
227 0.003516628676974733
1092 1
J1092 5	#dcdt_disc_eq[2675.163674,C]
413 0.057491495713052954
414 -0.04478812321377206
415 -0.016220001176255626
416 0.003516628676974733
1093 1
J1093 5	#dcdt_disc_eq[2710.436326,A]
220 -0.02415816237971967
222 0.049553334509588945
224 -0.010767432341783465
226 -0.014627739788085856
1094 1
J1094 5	#dcdt_disc_eq[2710.436326,B]
221 -0.02415816237971967
223 0.049553334509588945
225 -0.010767432341783465
227 -0.014627739788085856
1095 1
J1095 5	#dcdt_disc_eq[2710.436326,C]
413 -0.02415816237971967
414 0.049553334509588945
415 -0.010767432341783465
416 -0.014627739788085856
1096 1
J1096 5	#dcdt_disc_eq[2736.0,A]
220 0.04166666666666657
222 -0.07683295343641396
224 0.10461073121419176
226 -0.06944444444444445
1097 1
J1097 5	#dcdt_disc_eq[2736.0,B]
221 0.04166666666666657
223 -0.07683295343641396
225 0.10461073121419176
227 -0.06944444444444445
1098 1
J1098 5	#dcdt_disc_eq[2736.0,C]
413 0.04166666666666657
414 -0.07683295343641396
415 0.10461073121419176
416 -0.06944444444444445
1099 1
J1099 5	#dcdt_disc_eq[2747.163674,A]
226 0.057491495713052954
228 -0.04478812321377206
230 -0.016220001176255626
232 0.003516628676974733
1100 1
J1100 5	#dcdt_disc_eq[2747.163674,B]
227 0.057491495713052954
229 -0.04478812321377206
231 -0.016220001176255626
233 0.003516628676974733
1101 1
J1101 5	#dcdt_disc_eq[2747.163674,C]
416 0.057491495713052954
417 -0.04478812321377206
418 -0.016220001176255626
419 0.003516628676974733
1102 1
J1102 5	#dcdt_disc_eq[2782.436326,A]
226 -0.02415816237971967
228 0.049553334509588945
230 -0.010767432341783465
232 -0.014627739788085856
1103 1
J1103 5	#dcdt_disc_eq[2782.436326,B]
227 -0.02415816237971967
229 0.049553334509588945
231 -0.010767432341783465
233 -0.014627739788085856
1104 1
J1104 5	#dcdt_disc_eq[2782.436326,C]
416 -0.02415816237971967
417 0.049553334509588945
418 -0.010767432341783465
419 -0.014627739788085856
1105 1
J1105 5	#dcdt_disc_eq[2808.0,A]
226 0.04166666666666657
228 -0.07683295343641396
230 0.10461073121419176
232 -0.06944444444444445
1106 1
J1106 5	#dcdt_disc_eq[2808.0,B]
227 0.04166666666666657
229 -0.07683295343641396
231 0.10461073121419176
233 -0.06944444444444445
1107 1
J1107 5	#dcdt_disc_eq[2808.0,C]
416 0.04166666666666657
417 -0.07683295343641396
418 0.10461073121419176
419 -0.06944444444444445
1108 1
J1108 5	#dcdt_disc_eq[2819.163674,A]
232 0.057491495713052954
234 -0.04478812321377206
236 -0.016220001176255626
238 0.003516628676974733
1109 1
J1109 5	#dcdt_disc_eq[2819.163674,B]
233 0.057491495713052954
235 -0.04478812321377206
237 -0.016220001176255626
239 0.003516628676974733
1110 1
J1110 5	#dcdt_disc_eq[2819.163674,C]
419 0.057491495713052954
420 -0.04478812321377206
421 -0.016220001176255626
422 0.003516628676974733
1111 1
J1111 5	#dcdt_disc_eq[2854.436326,A]
232 -0.02415816237971967
234 0.049553334509588945
236 -0.010767432341783465
238 -0.014627739788085856
1112 1
J1112 5	#dcdt_disc_eq[2854.436326,B]
233 -0.02415816237971967
235 0.049553334509588945
237 -0.010767432341783465
239 -0.014627739788085856
1113 1
J1113 5	#dcdt_disc_eq[2854.436326,C]
419 -0.02415816237971967
420 0.049553334509588945
421 -0.010767432341783465
422 -0.014627739788085856
1114 1
J1114 5	#dcdt_disc_eq[2880.0,A]
232 0.04166666666666657
234 -0.07683295343641396
236 0.10461073121419176
238 -0.06944444444444445
1115 1
J1115 5	#dcdt_disc_eq[2880.0,B]
233 0.04166666666666657
235 -0.07683295343641396
237 0.10461073121419176
239 -0.06944444444444445
1116 1
J1116 5	#dcdt_disc_eq[2880.0,C]
419 0.04166666666666657
420 -0.07683295343641396
421 0.10461073121419176
422 -0.06944444444444445
1117 1
J1117 5	#dcdt_disc_eq[2891.163674,A]
238 0.057491495713052954
240 -0.04478812321377206
242 -0.016220001176255626
244 0.003516628676974733
1118 1
J1118 5	#dcdt_disc_eq[2891.163674,B]
239 0.057491495713052954
241 -0.04478812321377206
243 -0.016220001176255626
245 0.003516628676974733
1119 1
J1119 5	#dcdt_disc_eq[2891.163674,C]
422 0.057491495713052954
423 -0.04478812321377206
424 -0.016220001176255626
425 0.003516628676974733
1120 1
J1120 5	#dcdt_disc_eq[2926.436326,A]
238 -0.02415816237971967
240 0.049553334509588945
242 -0.010767432341783465
244 -0.014627739788085856
1121 1
J1121 5	#dcdt_disc_eq[2926.436326,B]
239 -0.02415816237971967
241 0.049553334509588945
243 -0.010767432341783465
245 -0.014627739788085856
1122 1
J1122 5	#dcdt_disc_eq[2926.436326,C]
422 -0.02415816237971967
423 0.049553334509588945
424 -0.010767432341783465
425 -0.014627739788085856
1123 1
J1123 5	#dcdt_disc_eq[2952.0,A]
238 0.04166666666666657
240 -0.07683295343641396
242 0.10461073121419176
244 -0.06944444444444445
1124 1
J1124 5	#dcdt_disc_eq[2952.0,B]
239 0.04166666666666657
241 -0.07683295343641396
243 0.10461073121419176
245 -0.06944444444444445
1125 1
J1125 5	#dcdt_disc_eq[2952.0,C]
422 0.04166666666666657
423 -0.07683295343641396
424 0.10461073121419176
425 -0.06944444444444445
1126 1
J1126 5	#dcdt_disc_eq[2963.163674,A]
244 0.057491495713052954
246 -0.04478812321377206
248 -0.016220001176255626
250 0.003516628676974733
1127 1
J1127 5	#dcdt_disc_eq[2963.163674,B]
245 0.057491495713052954
247 -0.04478812321377206
249 -0.016220001176255626
251 0.003516628676974733
1128 1
J1128 5	#dcdt_disc_eq[2963.163674,C]
425 0.057491495713052954
426 -0.04478812321377206
427 -0.016220001176255626
428 0.003516628676974733
1129 1
J1129 5	#dcdt_disc_eq[2998.436326,A]
244 -0.02415816237971967
246 0.049553334509588945
248 -0.010767432341783465
250 -0.014627739788085856
1130 1
J1130 5	#dcdt_disc_eq[2998.436326,B]
245 -0.02415816237971967
247 0.049553334509588945
249 -0.010767432341783465
251 -0.014627739788085856
1131 1
J1131 5	#dcdt_disc_eq[2998.436326,C]
425 -0.02415816237971967
426 0.049553334509588945
427 -0.010767432341783465
428 -0.014627739788085856
1132 1
J1132 5	#dcdt_disc_eq[3024.0,A]
244 0.04166666666666657
246 -0.07683295343641396
248 0.10461073121419176
250 -0.06944444444444445
1133 1
J1133 5	#dcdt_disc_eq[3024.0,B]
245 0.04166666666666657
247 -0.07683295343641396
249 0.10461073121419176
251 -0.06944444444444445
1134 1
J1134 5	#dcdt_disc_eq[3024.0,C]
425 0.04166666666666657
426 -0.07683295343641396
427 0.10461073121419176
428 -0.06944444444444445
1135 1
J1135 5	#dcdt_disc_eq[3035.163674,A]
250 0.057491495713052954
252 -0.04478812321377206
254 -0.016220001176255626
256 0.003516628676974733
1136 1
J1136 5	#dcdt_disc_eq[3035.163674,B]
251 0.057491495713052954
253 -0.04478812321377206
255 -0.016220001176255626
257 0.003516628676974733
1137 1
J1137 5	#dcdt_disc_eq[3035.163674,C]
428 0.057491495713052954
429 -0.04478812321377206
430 -0.016220001176255626
431 0.003516628676974733
1138 1
J1138 5	#dcdt_disc_eq[3070.436326,A]
250 -0.02415816237971967
252 0.049553334509588945
254 -0.010767432341783465
256 -0.014627739788085856
1139 1
J1139 5	#dcdt_disc_eq[3070.436326,B]
251 -0.02415816237971967
253 0.049553334509588945
255 -0.010767432341783465
257 -0.014627739788085856
1140 1
J1140 5	#dcdt_disc_eq[3070.436326,C]
428 -0.02415816237971967
429 0.049553334509588945
430 -0.010767432341783465
431 -0.014627739788085856
1141 1
J1141 5	#dcdt_disc_eq[3096.0,A]
250 0.04166666666666657
252 -0.07683295343641396
254 0.10461073121419176
256 -0.06944444444444445
1142 1
J1142 5	#dcdt_disc_eq[3096.0,B]
251 0.04166666666666657
253 -0.07683295343641396
255 0.10461073121419176
257 -0.06944444444444445
1143 1
J1143 5	#dcdt_disc_eq[3096.0,C]
428 0.04166666666666657
429 -0.07683295343641396
430 0.10461073121419176
431 -0.06944444444444445
1144 1
J1144 5	#dcdt_disc_eq[3107.163674,A]
256 0.057491495713052954
258 -0.04478812321377206
260 -0.016220001176255626
262 0.003516628676974733
1145 1
J1145 5	#dcdt_disc_eq[3107.163674,B]
257 0.057491495713052954
259 -0.04478812321377206
261 -0.016220001176255626
263 0.003516628676974733
1146 1
J1146 5	#dcdt_disc_eq[3107.163674,C]
431 0.057491495713052954
432 -0.04478812321377206
433 -0.016220001176255626
434 0.003516628676974733
1147 1
J1147 5	#dcdt_disc_eq[3142.436326,A]
256 -0.02415816237971967
258 0.049553334509588945
260 -0.010767432341783465
262 -0.014627739788085856
1148 1
J1148 5	#dcdt_disc_eq[3142.436326,B]
257 -0.02415816237971967
259 0.049553334509588945
261 -0.010767432341783465
263 -0.014627739788085856
1149 1
J1149 5	#dcdt_disc_eq[3142.436326,C]
431 -0.02415816237971967
432 0.049553334509588945
433 -0.010767432341783465
434 -0.014627739788085856
1150 1
J1150 5	#dcdt_disc_eq[3168.0,A]
256 0.04166666666666657
258 -0.07683295343641396
260 0.10461073121419176
262 -0.06944444444444445
1151 1
J1151 5	#dcdt_disc_eq[3168.0,B]
257 0.04166666666666657
259 -0.07683295343641396
261 0.10461073121419176
263 -0.06944444444444445
1152 1
J1152 5	#dcdt_disc_eq[3168.0,C]
431 0.04166666666666657
432 -0.07683295343641396
433 0.10461073121419176
434 -0.06944444444444445
1153 1
J1153 5	#dcdt_disc_eq[3179.163674,A]
262 0.057491495713052954
264 -0.04478812321377206
266 -0.016220001176255626
268 0.003516628676974733
1154 1
J1154 5	#dcdt_disc_eq[3179.163674,B]
263 0.057491495713052954
265 -0.04478812321377206
267 -0.016220001176255626
269 0.003516628676974733
1155 1
J1155 5	#dcdt_disc_eq[3179.163674,C]
434 0.057491495713052954
435 -0.04478812321377206
436 -0.016220001176255626
437 0.003516628676974733
1156 1
J1156 5	#dcdt_disc_eq[3214.436326,A]
262 -0.02415816237971967
264 0.049553334509588945
266 -0.010767432341783465
268 -0.014627739788085856
1157 1
J1157 5	#dcdt_disc_eq[3214.436326,B]
263 -0.02415816237971967
265 0.049553334509588945
267 -0.010767432341783465
269 -0.014627739788085856
1158 1
J1158 5	#dcdt_disc_eq[3214.436326,C]
434 -0.02415816237971967
435 0.049553334509588945
436 -0.010767432341783465
437 -0.014627739788085856
1159 1
J1159 5	#dcdt_disc_eq[3240.0,A]
262 0.04166666666666657
264 -0.07683295343641396
266 0.10461073121419176
268 -0.06944444444444445
1160 1
J1160 5	#dcdt_disc_eq[3240.0,B]
263 0.04166666666666657
265 -0.07683295343641396
267 0.10461073121419176
269 -0.06944444444444445
1161 1
J1161 5	#dcdt_disc_eq[3240.0,C]
434 0.04166666666666657
435 -0.07683295343641396
436 0.10461073121419176
437 -0.06944444444444445
1162 1
J1162 5	#dcdt_disc_eq[3251.163674,A]
268 0.057491495713052954
270 -0.04478812321377206
272 -0.016220001176255626
274 0.003516628676974733
1163 1
J1163 5	#dcdt_disc_eq[3251.163674,B]
269 0.057491495713052954
271 -0.04478812321377206
273 -0.016220001176255626
275 0.003516628676974733
1164 1
J1164 5	#dcdt_disc_eq[3251.163674,C]
437 0.057491495713052954
438 -0.04478812321377206
439 -0.016220001176255626
440 0.003516628676974733
1165 1
J1165 5	#dcdt_disc_eq[3286.436326,A]
268 -0.02415816237971967
270 0.049553334509588945
272 -0.010767432341783465
274 -0.014627739788085856
1166 1
J1166 5	#dcdt_disc_eq[3286.436326,B]
269 -0.02415816237971967
271 0.049553334509588945
273 -0.010767432341783465
275 -0.014627739788085856
1167 1
J1167 5	#dcdt_disc_eq[3286.436326,C]
437 -0.02415816237971967
438 0.049553334509588945
439 -0.010767432341783465
440 -0.014627739788085856
1168 1
J1168 5	#dcdt_disc_eq[3312.0,A]
268 0.04166666666666657
270 -0.07683295343641396
272 0.10461073121419176
274 -0.06944444444444445
1169 1
J1169 5	#dcdt_disc_eq[3312.0,B]
269 0.04166666666666657
271 -0.07683295343641396
273 0.10461073121419176
275 -0.06944444444444445
1170 1
J1170 5	#dcdt_disc_eq[3312.0,C]
437 0.04166666666666657
438 -0.07683295343641396
439 0.10461073121419176
440 -0.06944444444444445
1171 1
J1171 5	#dcdt_disc_eq[3323.163674,A]
274 0.057491495713052954
276 -0.04478812321377206
278 -0.016220001176255626
280 0.003516628676974733
1172 1
J1172 5	#dcdt_disc_eq[3323.163674,B]
275 0.057491495713052954
277 -0.04478812321377206
279 -0.016220001176255626
281 0.003516628676974733
1173 1
J1173 5	#dcdt_disc_eq[3323.163674,C]
440 0.057491495713052954
441 -0.04478812321377206
442 -0.016220001176255626
443 0.003516628676974733
1174 1
J1174 5	#dcdt_disc_eq[3358.436326,A]
274 -0.02415816237971967
276 0.049553334509588945
278 -0.010767432341783465
280 -0.014627739788085856
1175 1
J1175 5	#dcdt_disc_eq[3358.436326,B]
275 -0.02415816237971967
277 0.049553334509588945
279 -0.010767432341783465
281 -0.014627739788085856
1176 1
J1176 5	#dcdt_disc_eq[3358.436326,C]
440 -0.02415816237971967
441 0.049553334509588945
442 -0.010767432341783465
443 -0.014627739788085856
1177 1
J1177 5	#dcdt_disc_eq[3384.0,A]
274 0.04166666666666657
276 -0.07683295343641396
278 0.10461073121419176
280 -0.06944444444444445
1178 1
J1178 5	#dcdt_disc_eq[3384.0,B]
275 0.04166666666666657
277 -0.07683295343641396
279 0.10461073121419176
281 -0.06944444444444445
1179 1
J1179 5	#dcdt_disc_eq[3384.0,C]
440 0.04166666666666657
441 -0.07683295343641396
442 0.10461073121419176
443 -0.06944444444444445
1180 1
J1180 5	#dcdt_disc_eq[3395.163674,A]
280 0.057491495713052954
282 -0.04478812321377206
284 -0.016220001176255626
286 0.003516628676974733
1181 1
J1181 5	#dcdt_disc_eq[3395.163674,B]
281 0.057491495713052954
283 -0.04478812321377206
285 -0.016220001176255626
287 0.003516628676974733
1182 1
J1182 5	#dcdt_disc_eq[3395.163674,C]
443 0.057491495713052954
444 -0.04478812321377206
445 -0.016220001176255626
446 0.003516628676974733
1183 1
J1183 5	#dcdt_disc_eq[3430.436326,A]
280 -0.02415816237971967
282 0.049553334509588945
284 -0.010767432341783465
286 -0.014627739788085856
1184 1
J1184 5	#dcdt_disc_eq[3430.436326,B]
281 -0.02415816237971967
283 0.049553334509588945
285 -0.010767432341783465
287 -0.014627739788085856
1185 1
J1185 5	#dcdt_disc_eq[3430.436326,C]
443 -0.02415816237971967
444 0.049553334509588945
445 -0.010767432341783465
446 -0.014627739788085856
1186 1
J1186 5	#dcdt_disc_eq[3456.0,A]
280 0.04166666666666657
282 -0.07683295343641396
284 0.10461073121419176
286 -0.06944444444444445
1187 1
J1187 5	#dcdt_disc_eq[3456.0,B]
281 0.04166666666666657
283 -0.07683295343641396
285 0.10461073121419176
287 -0.06944444444444445
1188 1
J1188 5	#dcdt_disc_eq[3456.0,C]
443 0.04166666666666657
444 -0.07683295343641396
445 0.10461073121419176
446 -0.06944444444444445
1189 1
J1189 5	#dcdt_disc_eq[3467.163674,A]
286 0.057491495713052954
288 -0.04478812321377206
290 -0.016220001176255626
292 0.003516628676974733
1190 1
J1190 5	#dcdt_disc_eq[3467.163674,B]
287 0.057491495713052954
289 -0.04478812321377206
291 -0.016220001176255626
293 0.003516628676974733
1191 1
J1191 5	#dcdt_disc_eq[3467.163674,C]
446 0.057491495713052954
447 -0.04478812321377206
448 -0.016220001176255626
449 0.003516628676974733
1192 1
J1192 5	#dcdt_disc_eq[3502.436326,A]
286 -0.02415816237971967
288 0.049553334509588945
290 -0.010767432341783465
292 -0.014627739788085856
1193 1
J1193 5	#dcdt_disc_eq[3502.436326,B]
287 -0.02415816237971967
289 0.049553334509588945
291 -0.010767432341783465
293 -0.014627739788085856
1194 1
J1194 5	#dcdt_disc_eq[3502.436326,C]
446 -0.02415816237971967
447 0.049553334509588945
448 -0.010767432341783465
449 -0.014627739788085856
1195 1
J1195 5	#dcdt_disc_eq[3528.0,A]
286 0.04166666666666657
288 -0.07683295343641396
290 0.10461073121419176
292 -0.06944444444444445
1196 1
J1196 5	#dcdt_disc_eq[3528.0,B]
287 0.04166666666666657
289 -0.07683295343641396
291 0.10461073121419176
293 -0.06944444444444445
1197 1
J1197 5	#dcdt_disc_eq[3528.0,C]
446 0.04166666666666657
447 -0.07683295343641396
448 0.10461073121419176
449 -0.06944444444444445
1198 1
J1198 5	#dcdt_disc_eq[3539.163674,A]
292 0.057491495713052954
294 -0.04478812321377206
296 -0.016220001176255626
298 0.003516628676974733
1199 1
J1199 5	#dcdt_disc_eq[3539.163674,B]
293 0.057491495713052954
295 -0.04478812321377206
297 -0.016220001176255626
299 0.003516628676974733
1200 1
J1200 5	#dcdt_disc_eq[3539.163674,C]
449 0.057491495713052954
450 -0.04478812321377206
451 -0.016220001176255626
452 0.003516628676974733
1201 1
J1201 5	#dcdt_disc_eq[3574.436326,A]
292 -0.02415816237971967
294 0.049553334509588945
296 -0.010767432341783465
298 -0.014627739788085856
1202 1
J1202 5	#dcdt_disc_eq[3574.436326,B]
293 -0.02415816237971967
295 0.049553334509588945
297 -0.010767432341783465
299 -0.014627739788085856
1203 1
J1203 5	#dcdt_disc_eq[3574.436326,C]
449 -0.02415816237971967
450 0.049553334509588945
451 -0.010767432341783465
452 -0.014627739788085856
1204 1
J1204 5	#dcdt_disc_eq[3600,A]
292 0.04166666666666657
294 -0.07683295343641396
296 0.10461073121419176
298 -0.06944444444444445
1205 1
J1205 5	#dcdt_disc_eq[3600,B]
293 0.04166666666666657
295 -0.07683295343641396
297 0.10461073121419176
299 -0.06944444444444445
1206 1
J1206 5	#dcdt_disc_eq[3600,C]
449 0.04166666666666657
450 -0.07683295343641396
451 0.10461073121419176
452 -0.06944444444444445
1207 1
G0 1	#obj
299 1
