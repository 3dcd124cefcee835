g3 1 1 0	# problem unknown
 1499 1000 1 0 1000 	# vars, constraints, objectives, ranges, eqns
 500 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 499 1000 499 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 3994 1000 	# nonzeros in Jacobian, obj. gradient
 10 6	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#cons1[0]
o2	#*
n-0.001
o41	#sin
v0	#t[1]
C1	#cons1[1]
o2	#*
n-0.001
o0	#+
o41	#sin
v1	#t[2]
o41	#sin
v0	#t[1]
C2	#cons1[2]
o2	#*
n-0.001
o0	#+
o41	#sin
v2	#t[3]
o41	#sin
v1	#t[2]
C3	#cons1[3]
o2	#*
n-0.001
o0	#+
o41	#sin
v3	#t[4]
o41	#sin
v2	#t[3]
C4	#cons1[4]
o2	#*
n-0.001
o0	#+
o41	#sin
v4	#t[5]
o41	#sin
v3	#t[4]
C5	#cons1[5]
o2	#*
n-0.001
o0	#+
o41	#sin
v5	#t[6]
o41	#sin
v4	#t[5]
C6	#cons1[6]
o2	#*
n-0.001
o0	#+
o41	#sin
v6	#t[7]
o41	#sin
v5	#t[6]
C7	#cons1[7]
o2	#*
n-0.001
o0	#+
o41	#sin
v7	#t[8]
o41	#sin
v6	#t[7]
C8	#cons1[8]
o2	#*
n-0.001
o0	#+
o41	#sin
v8	#t[9]
o41	#sin
v7	#t[8]
C9	#cons1[9]
o2	#*
n-0.001
o0	#+
o41	#sin
v9	#t[10]
o41	#sin
v8	#t[9]
C10	#cons1[10]
o2	#*
n-0.001
o0	#+
o41	#sin
v10	#t[11]
o41	#sin
v9	#t[10]
C11	#cons1[11]
o2	#*
n-0.001
o0	#+
o41	#sin
v11	#t[12]
o41	#sin
v10	#t[11]
C12	#cons1[12]
o2	#*
n-0.001
o0	#+
o41	#sin
v12	#t[13]
o41	#sin
v11	#t[12]
C13	#cons1[13]
o2	#*
n-0.001
o0	#+
o41	#sin
v13	#t[14]
o41	#sin
v12	#t[13]
C14	#cons1[14]
o2	#*
n-0.001
o0	#+
o41	#sin
v14	#t[15]
o41	#sin
v13	#t[14]
C15	#cons1[15]
o2	#*
n-0.001
o0	#+
o41	#sin
v15	#t[16]
o41	#sin
v14	#t[15]
C16	#cons1[16]
o2	#*
n-0.001
o0	#+
o41	#sin
v16	#t[17]
o41	#sin
v15	#t[16]
C17	#cons1[17]
o2	#*
n-0.001
o0	#+
o41	#sin
v17	#t[18]
o41	#sin
v16	#t[17]
C18	#cons1[18]
o2	#*
n-0.001
o0	#+
o41	#sin
v18	#t[19]
o41	#sin
v17	#t[18]
C19	#cons1[19]
o2	#*
n-0.001
o0	#+
o41	#sin
v19	#t[20]
o41	#sin
v18	#t[19]
C20	#cons1[20]
o2	#*
n-0.001
o0	#+
o41	#sin
v20	#t[21]
o41	#sin
v19	#t[20]
C21	#cons1[21]
o2	#*
n-0.001
o0	#+
o41	#sin
v21	#t[22]
o41	#sin
v20	#t[21]
C22	#cons1[22]
o2	#*
n-0.001
o0	#+
o41	#sin
v22	#t[23]
o41	#sin
v21	#t[22]
C23	#cons1[23]
o2	#*
n-0.001
o0	#+
o41	#sin
v23	#t[24]
o41	#sin
v22	#t[23]
C24	#cons1[24]
o2	#*
n-0.001
o0	#+
o41	#sin
v24	#t[25]
o41	#sin
v23	#t[24]
C25	#cons1[25]
o2	#*
n-0.001
o0	#+
o41	#sin
v25	#t[26]
o41	#sin
v24	#t[25]
C26	#cons1[26]
o2	#*
n-0.001
o0	#+
o41	#sin
v26	#t[27]
o41	#sin
v25	#t[26]
C27	#cons1[27]
o2	#*
n-0.001
o0	#+
o41	#sin
v27	#t[28]
o41	#sin
v26	#t[27]
C28	#cons1[28]
o2	#*
n-0.001
o0	#+
o41	#sin
v28	#t[29]
o41	#sin
v27	#t[28]
C29	#cons1[29]
o2	#*
n-0.001
o0	#+
o41	#sin
v29	#t[30]
o41	#sin
v28	#t[29]
C30	#cons1[30]
o2	#*
n-0.001
o0	#+
o41	#sin
v30	#t[31]
o41	#sin
v29	#t[30]
C31	#cons1[31]
o2	#*
n-0.001
o0	#+
o41	#sin
v31	#t[32]
o41	#sin
v30	#t[31]
C32	#cons1[32]
o2	#*
n-0.001
o0	#+
o41	#sin
v32	#t[33]
o41	#sin
v31	#t[32]
C33	#cons1[33]
o2	#*
n-0.001
o0	#+
o41	#sin
v33	#t[34]
o41	#sin
v32	#t[33]
C34	#cons1[34]
o2	#*
n-0.001
o0	#+
o41	#sin
v34	#t[35]
o41	#sin
v33	#t[34]
C35	#cons1[35]
o2	#*
n-0.001
o0	#+
o41	#sin
v35	#t[36]
o41	#sin
v34	#t[35]
C36	#cons1[36]
o2	#*
n-0.001
o0	#+
o41	#sin
v36	#t[37]
o41	#sin
v35	#t[36]
C37	#cons1[37]
o2	#*
n-0.001
o0	#+
o41	#sin
v37	#t[38]
o41	#sin
v36	#t[37]
C38	#cons1[38]
o2	#*
n-0.001
o0	#+
o41	#sin
v38	#t[39]
o41	#sin
v37	#t[38]
C39	#cons1[39]
o2	#*
n-0.001
o0	#+
o41	#sin
v39	#t[40]
o41	#sin
v38	#t[39]
C40	#cons1[40]
o2	#*
n-0.001
o0	#+
o41	#sin
v40	#t[41]
o41	#sin
v39	#t[40]
C41	#cons1[41]
o2	#*
n-0.001
o0	#+
o41	#sin
v41	#t[42]
o41	#sin
v40	#t[41]
C42	#cons1[42]
o2	#*
n-0.001
o0	#+
o41	#sin
v42	#t[43]
o41	#sin
v41	#t[42]
C43	#cons1[43]
o2	#*
n-0.001
o0	#+
o41	#sin
v43	#t[44]
o41	#sin
v42	#t[43]
C44	#cons1[44]
o2	#*
n-0.001
o0	#+
o41	#sin
v44	#t[45]
o41	#sin
v43	#t[44]
C45	#cons1[45]
o2	#*
n-0.001
o0	#+
o41	#sin
v45	#t[46]
o41	#sin
v44	#t[45]
C46	#cons1[46]
o2	#*
n-0.001
o0	#+
o41	#sin
v46	#t[47]
o41	#sin
v45	#t[46]
C47	#cons1[47]
o2	#*
n-0.001
o0	#+
o41	#sin
v47	#t[48]
o41	#sin
v46	#t[47]
C48	#cons1[48]
o2	#*
n-0.001
o0	#+
o41	#sin
v48	#t[49]
o41	#sin
v47	#t[48]
C49	#cons1[49]
o2	#*
n-0.001
o0	#+
o41	#sin
v49	#t[50]
o41	#sin
v48	#t[49]
C50	#cons1[50]
o2	#*
n-0.001
o0	#+
o41	#sin
v50	#t[51]
o41	#sin
v49	#t[50]
C51	#cons1[51]
o2	#*
n-0.001
o0	#+
o41	#sin
v51	#t[52]
o41	#sin
v50	#t[51]
C52	#cons1[52]
o2	#*
n-0.001
o0	#+
o41	#sin
v52	#t[53]
o41	#sin
v51	#t[52]
C53	#cons1[53]
o2	#*
n-0.001
o0	#+
o41	#sin
v53	#t[54]
o41	#sin
v52	#t[53]
C54	#cons1[54]
o2	#*
n-0.001
o0	#+
o41	#sin
v54	#t[55]
o41	#sin
v53	#t[54]
C55	#cons1[55]
o2	#*
n-0.001
o0	#+
o41	#sin
v55	#t[56]
o41	#sin
v54	#t[55]
C56	#cons1[56]
o2	#*
n-0.001
o0	#+
o41	#sin
v56	#t[57]
o41	#sin
v55	#t[56]
C57	#cons1[57]
o2	#*
n-0.001
o0	#+
o41	#sin
v57	#t[58]
o41	#sin
v56	#t[57]
C58	#cons1[58]
o2	#*
n-0.001
o0	#+
o41	#sin
v58	#t[59]
o41	#sin
v57	#t[58]
C59	#cons1[59]
o2	#*
n-0.001
o0	#+
o41	#sin
v59	#t[60]
o41	#sin
v58	#t[59]
C60	#cons1[60]
o2	#*
n-0.001
o0	#+
o41	#sin
v60	#t[61]
o41	#sin
v59	#t[60]
C61	#cons1[61]
o2	#*
n-0.001
o0	#+
o41	#sin
v61	#t[62]
o41	#sin
v60	#t[61]
C62	#cons1[62]
o2	#*
n-0.001
o0	#+
o41	#sin
v62	#t[63]
o41	#sin
v61	#t[62]
C63	#cons1[63]
o2	#*
n-0.001
o0	#+
o41	#sin
v63	#t[64]
o41	#sin
v62	#t[63]
C64	#cons1[64]
o2	#*
n-0.001
o0	#+
o41	#sin
v64	#t[65]
o41	#sin
v63	#t[64]
C65	#cons1[65]
o2	#*
n-0.001
o0	#+
o41	#sin
v65	#t[66]
o41	#sin
v64	#t[65]
C66	#cons1[66]
o2	#*
n-0.001
o0	#+
o41	#sin
v66	#t[67]
o41	#sin
v65	#t[66]
C67	#cons1[67]
o2	#*
n-0.001
o0	#+
o41	#sin
v67	#t[68]
o41	#sin
v66	#t[67]
C68	#cons1[68]
o2	#*
n-0.001
o0	#+
o41	#sin
v68	#t[69]
o41	#sin
v67	#t[68]
C69	#cons1[69]
o2	#*
n-0.001
o0	#+
o41	#sin
v69	#t[70]
o41	#sin
v68	#t[69]
C70	#cons1[70]
o2	#*
n-0.001
o0	#+
o41	#sin
v70	#t[71]
o41	#sin
v69	#t[70]
C71	#cons1[71]
o2	#*
n-0.001
o0	#+
o41	#sin
v71	#t[72]
o41	#sin
v70	#t[71]
C72	#cons1[72]
o2	#*
n-0.001
o0	#+
o41	#sin
v72	#t[73]
o41	#sin
v71	#t[72]
C73	#cons1[73]
o2	#*
n-0.001
o0	#+
o41	#sin
v73	#t[74]
o41	#sin
v72	#t[73]
C74	#cons1[74]
o2	#*
n-0.001
o0	#+
o41	#sin
v74	#t[75]
o41	#sin
v73	#t[74]
C75	#cons1[75]
o2	#*
n-0.001
o0	#+
o41	#sin
v75	#t[76]
o41	#sin
v74	#t[75]
C76	#cons1[76]
o2	#*
n-0.001
o0	#+
o41	#sin
v76	#t[77]
o41	#sin
v75	#t[76]
C77	#cons1[77]
o2	#*
n-0.001
o0	#+
o41	#sin
v77	#t[78]
o41	#sin
v76	#t[77]
C78	#cons1[78]
o2	#*
n-0.001
o0	#+
o41	#sin
v78	#t[79]
o41	#sin
v77	#t[78]
C79	#cons1[79]
o2	#*
n-0.001
o0	#+
o41	#sin
v79	#t[80]
o41	#sin
v78	#t[79]
C80	#cons1[80]
o2	#*
n-0.001
o0	#+
o41	#sin
v80	#t[81]
o41	#sin
v79	#t[80]
C81	#cons1[81]
o2	#*
n-0.001
o0	#+
o41	#sin
v81	#t[82]
o41	#sin
v80	#t[81]
C82	#cons1[82]
o2	#*
n-0.001
o0	#+
o41	#sin
v82	#t[83]
o41	#sin
v81	#t[82]
C83	#cons1[83]
o2	#*
n-0.001
o0	#+
o41	#sin
v83	#t[84]
o41	#sin
v82	#t[83]
C84	#cons1[84]
o2	#*
n-0.001
o0	#+
o41	#sin
v84	#t[85]
o41	#sin
v83	#t[84]
C85	#cons1[85]
o2	#*
n-0.001
o0	#+
o41	#sin
v85	#t[86]
o41	#sin
v84	#t[85]
C86	#cons1[86]
o2	#*
n-0.001
o0	#+
o41	#sin
v86	#t[87]
o41	#sin
v85	#t[86]
C87	#cons1[87]
o2	#*
n-0.001
o0	#+
o41	#sin
v87	#t[88]
o41	#sin
v86	#t[87]
C88	#cons1[88]
o2	#*
n-0.001
o0	#+
o41	#sin
v88	#t[89]
o41	#sin
v87	#t[88]
C89	#cons1[89]
o2	#*
n-0.001
o0	#+
o41	#sin
v89	#t[90]
o41	#sin
v88	#t[89]
C90	#cons1[90]
o2	#*
n-0.001
o0	#+
o41	#sin
v90	#t[91]
o41	#sin
v89	#t[90]
C91	#cons1[91]
o2	#*
n-0.001
o0	#+
o41	#sin
v91	#t[92]
o41	#sin
v90	#t[91]
C92	#cons1[92]
o2	#*
n-0.001
o0	#+
o41	#sin
v92	#t[93]
o41	#sin
v91	#t[92]
C93	#cons1[93]
o2	#*
n-0.001
o0	#+
o41	#sin
v93	#t[94]
o41	#sin
v92	#t[93]
C94	#cons1[94]
o2	#*
n-0.001
o0	#+
o41	#sin
v94	#t[95]
o41	#sin
v93	#t[94]
C95	#cons1[95]
o2	#*
n-0.001
o0	#+
o41	#sin
v95	#t[96]
o41	#sin
v94	#t[95]
C96	#cons1[96]
o2	#*
n-0.001
o0	#+
o41	#sin
v96	#t[97]
o41	#sin
v95	#t[96]
C97	#cons1[97]
o2	#*
n-0.001
o0	#+
o41	#sin
v97	#t[98]
o41	#sin
v96	#t[97]
C98	#cons1[98]
o2	#*
n-0.001
o0	#+
o41	#sin
v98	#t[99]
o41	#sin
v97	#t[98]
C99	#cons1[99]
o2	#*
n-0.001
o0	#+
o41	#sin
v99	#t[100]
o41	#sin
v98	#t[99]
C100	#cons1[100]
o2	#*
n-0.001
o0	#+
o41	#sin
v100	#t[101]
o41	#sin
v99	#t[100]
C101	#cons1[101]
o2	#*
n-0.001
o0	#+
o41	#sin
v101	#t[102]
o41	#sin
v100	#t[101]
C102	#cons1[102]
o2	#*
n-0.001
o0	#+
o41	#sin
v102	#t[103]
o41	#sin
v101	#t[102]
C103	#cons1[103]
o2	#*
n-0.001
o0	#+
o41	#sin
v103	#t[104]
o41	#sin
v102	#t[103]
C104	#cons1[104]
o2	#*
n-0.001
o0	#+
o41	#sin
v104	#t[105]
o41	#sin
v103	#t[104]
C105	#cons1[105]
o2	#*
n-0.001
o0	#+
o41	#sin
v105	#t[106]
o41	#sin
v104	#t[105]
C106	#cons1[106]
o2	#*
n-0.001
o0	#+
o41	#sin
v106	#t[107]
o41	#sin
v105	#t[106]
C107	#cons1[107]
o2	#*
n-0.001
o0	#+
o41	#sin
v107	#t[108]
o41	#sin
v106	#t[107]
C108	#cons1[108]
o2	#*
n-0.001
o0	#+
o41	#sin
v108	#t[109]
o41	#sin
v107	#t[108]
C109	#cons1[109]
o2	#*
n-0.001
o0	#+
o41	#sin
v109	#t[110]
o41	#sin
v108	#t[109]
C110	#cons1[110]
o2	#*
n-0.001
o0	#+
o41	#sin
v110	#t[111]
o41	#sin
v109	#t[110]
C111	#cons1[111]
o2	#*
n-0.001
o0	#+
o41	#sin
v111	#t[112]
o41	#sin
v110	#t[111]
C112	#cons1[112]
o2	#*
n-0.001
o0	#+
o41	#sin
v112	#t[113]
o41	#sin
v111	#t[112]
C113	#cons1[113]
o2	#*
n-0.001
o0	#+
o41	#sin
v113	#t[114]
o41	#sin
v112	#t[113]
C114	#cons1[114]
o2	#*
n-0.001
o0	#+
o41	#sin
v114	#t[115]
o41	#sin
v113	#t[114]
C115	#cons1[115]
o2	#*
n-0.001
o0	#+
o41	#sin
v115	#t[116]
o41	#sin
v114	#t[115]
C116	#cons1[116]
o2	#*
n-0.001
o0	#+
o41	#sin
v116	#t[117]
o41	#sin
v115	#t[116]
C117	#cons1[117]
o2	#*
n-0.001
o0	#+
o41	#sin
v117	#t[118]
o41	#sin
v116	#t[117]
C118	#cons1[118]
o2	#*
n-0.001
o0	#+
o41	#sin
v118	#t[119]
o41	#sin
v117	#t[118]
C119	#cons1[119]
o2	#*
n-0.001
o0	#+
o41	#sin
v119	#t[120]
o41	#sin
v118	#t[119]
C120	#cons1[120]
o2	#*
n-0.001
o0	#+
o41	#sin
v120	#t[121]
o41	#sin
v119	#t[120]
C121	#cons1[121]
o2	#*
n-0.001
o0	#+
o41	#sin
v121	#t[122]
o41	#sin
v120	#t[121]
C122	#cons1[122]
o2	#*
n-0.001
o0	#+
o41	#sin
v122	#t[123]
o41	#sin
v121	#t[122]
C123	#cons1[123]
o2	#*
n-0.001
o0	#+
o41	#sin
v123	#t[124]
o41	#sin
v122	#t[123]
C124	#cons1[124]
o2	#*
n-0.001
o0	#+
o41	#sin
v124	#t[125]
o41	#sin
v123	#t[124]
C125	#cons1[125]
o2	#*
n-0.001
o0	#+
o41	#sin
v125	#t[126]
o41	#sin
v124	#t[125]
C126	#cons1[126]
o2	#*
n-0.001
o0	#+
o41	#sin
v126	#t[127]
o41	#sin
v125	#t[126]
C127	#cons1[127]
o2	#*
n-0.001
o0	#+
o41	#sin
v127	#t[128]
o41	#sin
v126	#t[127]
C128	#cons1[128]
o2	#*
n-0.001
o0	#+
o41	#sin
v128	#t[129]
o41	#sin
v127	#t[128]
C129	#cons1[129]
o2	#*
n-0.001
o0	#+
o41	#sin
v129	#t[130]
o41	#sin
v128	#t[129]
C130	#cons1[130]
o2	#*
n-0.001
o0	#+
o41	#sin
v130	#t[131]
o41	#sin
v129	#t[130]
C131	#cons1[131]
o2	#*
n-0.001
o0	#+
o41	#sin
v131	#t[132]
o41	#sin
v130	#t[131]
C132	#cons1[132]
o2	#*
n-0.001
o0	#+
o41	#sin
v132	#t[133]
o41	#sin
v131	#t[132]
C133	#cons1[133]
o2	#*
n-0.001
o0	#+
o41	#sin
v133	#t[134]
o41	#sin
v132	#t[133]
C134	#cons1[134]
o2	#*
n-0.001
o0	#+
o41	#sin
v134	#t[135]
o41	#sin
v133	#t[134]
C135	#cons1[135]
o2	#*
n-0.001
o0	#+
o41	#sin
v135	#t[136]
o41	#sin
v134	#t[135]
C136	#cons1[136]
o2	#*
n-0.001
o0	#+
o41	#sin
v136	#t[137]
o41	#sin
v135	#t[136]
C137	#cons1[137]
o2	#*
n-0.001
o0	#+
o41	#sin
v137	#t[138]
o41	#sin
v136	#t[137]
C138	#cons1[138]
o2	#*
n-0.001
o0	#+
o41	#sin
v138	#t[139]
o41	#sin
v137	#t[138]
C139	#cons1[139]
o2	#*
n-0.001
o0	#+
o41	#sin
v139	#t[140]
o41	#sin
v138	#t[139]
C140	#cons1[140]
o2	#*
n-0.001
o0	#+
o41	#sin
v140	#t[141]
o41	#sin
v139	#t[140]
C141	#cons1[141]
o2	#*
n-0.001
o0	#+
o41	#sin
v141	#t[142]
o41	#sin
v140	#t[141]
C142	#cons1[142]
o2	#*
n-0.001
o0	#+
o41	#sin
v142	#t[143]
o41	#sin
v141	#t[142]
C143	#cons1[143]
o2	#*
n-0.001
o0	#+
o41	#sin
v143	#t[144]
o41	#sin
v142	#t[143]
C144	#cons1[144]
o2	#*
n-0.001
o0	#+
o41	#sin
v144	#t[145]
o41	#sin
v143	#t[144]
C145	#cons1[145]
o2	#*
n-0.001
o0	#+
o41	#sin
v145	#t[146]
o41	#sin
v144	#t[145]
C146	#cons1[146]
o2	#*
n-0.001
o0	#+
o41	#sin
v146	#t[147]
o41	#sin
v145	#t[146]
C147	#cons1[147]
o2	#*
n-0.001
o0	#+
o41	#sin
v147	#t[148]
o41	#sin
v146	#t[147]
C148	#cons1[148]
o2	#*
n-0.001
o0	#+
o41	#sin
v148	#t[149]
o41	#sin
v147	#t[148]
C149	#cons1[149]
o2	#*
n-0.001
o0	#+
o41	#sin
v149	#t[150]
o41	#sin
v148	#t[149]
C150	#cons1[150]
o2	#*
n-0.001
o0	#+
o41	#sin
v150	#t[151]
o41	#sin
v149	#t[150]
C151	#cons1[151]
o2	#*
n-0.001
o0	#+
o41	#sin
v151	#t[152]
o41	#sin
v150	#t[151]
C152	#cons1[152]
o2	#*
n-0.001
o0	#+
o41	#sin
v152	#t[153]
o41	#sin
v151	#t[152]
C153	#cons1[153]
o2	#*
n-0.001
o0	#+
o41	#sin
v153	#t[154]
o41	#sin
v152	#t[153]
C154	#cons1[154]
o2	#*
n-0.001
o0	#+
o41	#sin
v154	#t[155]
o41	#sin
v153	#t[154]
C155	#cons1[155]
o2	#*
n-0.001
o0	#+
o41	#sin
v155	#t[156]
o41	#sin
v154	#t[155]
C156	#cons1[156]
o2	#*
n-0.001
o0	#+
o41	#sin
v156	#t[157]
o41	#sin
v155	#t[156]
C157	#cons1[157]
o2	#*
n-0.001
o0	#+
o41	#sin
v157	#t[158]
o41	#sin
v156	#t[157]
C158	#cons1[158]
o2	#*
n-0.001
o0	#+
o41	#sin
v158	#t[159]
o41	#sin
v157	#t[158]
C159	#cons1[159]
o2	#*
n-0.001
o0	#+
o41	#sin
v159	#t[160]
o41	#sin
v158	#t[159]
C160	#cons1[160]
o2	#*
n-0.001
o0	#+
o41	#sin
v160	#t[161]
o41	#sin
v159	#t[160]
C161	#cons1[161]
o2	#*
n-0.001
o0	#+
o41	#sin
v161	#t[162]
o41	#sin
v160	#t[161]
C162	#cons1[162]
o2	#*
n-0.001
o0	#+
o41	#sin
v162	#t[163]
o41	#sin
v161	#t[162]
C163	#cons1[163]
o2	#*
n-0.001
o0	#+
o41	#sin
v163	#t[164]
o41	#sin
v162	#t[163]
C164	#cons1[164]
o2	#*
n-0.001
o0	#+
o41	#sin
v164	#t[165]
o41	#sin
v163	#t[164]
C165	#cons1[165]
o2	#*
n-0.001
o0	#+
o41	#sin
v165	#t[166]
o41	#sin
v164	#t[165]
C166	#cons1[166]
o2	#*
n-0.001
o0	#+
o41	#sin
v166	#t[167]
o41	#sin
v165	#t[166]
C167	#cons1[167]
o2	#*
n-0.001
o0	#+
o41	#sin
v167	#t[168]
o41	#sin
v166	#t[167]
C168	#cons1[168]
o2	#*
n-0.001
o0	#+
o41	#sin
v168	#t[169]
o41	#sin
v167	#t[168]
C169	#cons1[169]
o2	#*
n-0.001
o0	#+
o41	#sin
v169	#t[170]
o41	#sin
v168	#t[169]
C170	#cons1[170]
o2	#*
n-0.001
o0	#+
o41	#sin
v170	#t[171]
o41	#sin
v169	#t[170]
C171	#cons1[171]
o2	#*
n-0.001
o0	#+
o41	#sin
v171	#t[172]
o41	#sin
v170	#t[171]
C172	#cons1[172]
o2	#*
n-0.001
o0	#+
o41	#sin
v172	#t[173]
o41	#sin
v171	#t[172]
C173	#cons1[173]
o2	#*
n-0.001
o0	#+
o41	#sin
v173	#t[174]
o41	#sin
v172	#t[173]
C174	#cons1[174]
o2	#*
n-0.001
o0	#+
o41	#sin
v174	#t[175]
o41	#sin
v173	#t[174]
C175	#cons1[175]
o2	#*
n-0.001
o0	#+
o41	#sin
v175	#t[176]
o41	#sin
v174	#t[175]
C176	#cons1[176]
o2	#*
n-0.001
o0	#+
o41	#sin
v176	#t[177]
o41	#sin
v175	#t[176]
C177	#cons1[177]
o2	#*
n-0.001
o0	#+
o41	#sin
v177	#t[178]
o41	#sin
v176	#t[177]
C178	#cons1[178]
o2	#*
n-0.001
o0	#+
o41	#sin
v178	#t[179]
o41	#sin
v177	#t[178]
C179	#cons1[179]
o2	#*
n-0.001
o0	#+
o41	#sin
v179	#t[180]
o41	#sin
v178	#t[179]
C180	#cons1[180]
o2	#*
n-0.001
o0	#+
o41	#sin
v180	#t[181]
o41	#sin
v179	#t[180]
C181	#cons1[181]
o2	#*
n-0.001
o0	#+
o41	#sin
v181	#t[182]
o41	#sin
v180	#t[181]
C182	#cons1[182]
o2	#*
n-0.001
o0	#+
o41	#sin
v182	#t[183]
o41	#sin
v181	#t[182]
C183	#cons1[183]
o2	#*
n-0.001
o0	#+
o41	#sin
v183	#t[184]
o41	#sin
v182	#t[183]
C184	#cons1[184]
o2	#*
n-0.001
o0	#+
o41	#sin
v184	#t[185]
o41	#sin
v183	#t[184]
C185	#cons1[185]
o2	#*
n-0.001
o0	#+
o41	#sin
v185	#t[186]
o41	#sin
v184	#t[185]
C186	#cons1[186]
o2	#*
n-0.001
o0	#+
o41	#sin
v186	#t[187]
o41	#sin
v185	#t[186]
C187	#cons1[187]
o2	#*
n-0.001
o0	#+
o41	#sin
v187	#t[188]
o41	#sin
v186	#t[187]
C188	#cons1[188]
o2	#*
n-0.001
o0	#+
o41	#sin
v188	#t[189]
o41	#sin
v187	#t[188]
C189	#cons1[189]
o2	#*
n-0.001
o0	#+
o41	#sin
v189	#t[190]
o41	#sin
v188	#t[189]
C190	#cons1[190]
o2	#*
n-0.001
o0	#+
o41	#sin
v190	#t[191]
o41	#sin
v189	#t[190]
C191	#cons1[191]
o2	#*
n-0.001
o0	#+
o41	#sin
v191	#t[192]
o41	#sin
v190	#t[191]
C192	#cons1[192]
o2	#*
n-0.001
o0	#+
o41	#sin
v192	#t[193]
o41	#sin
v191	#t[192]
C193	#cons1[193]
o2	#*
n-0.001
o0	#+
o41	#sin
v193	#t[194]
o41	#sin
v192	#t[193]
C194	#cons1[194]
o2	#*
n-0.001
o0	#+
o41	#sin
v194	#t[195]
o41	#sin
v193	#t[194]
C195	#cons1[195]
o2	#*
n-0.001
o0	#+
o41	#sin
v195	#t[196]
o41	#sin
v194	#t[195]
C196	#cons1[196]
o2	#*
n-0.001
o0	#+
o41	#sin
v196	#t[197]
o41	#sin
v195	#t[196]
C197	#cons1[197]
o2	#*
n-0.001
o0	#+
o41	#sin
v197	#t[198]
o41	#sin
v196	#t[197]
C198	#cons1[198]
o2	#*
n-0.001
o0	#+
o41	#sin
v198	#t[199]
o41	#sin
v197	#t[198]
C199	#cons1[199]
o2	#*
n-0.001
o0	#+
o41	#sin
v199	#t[200]
o41	#sin
v198	#t[199]
C200	#cons1[200]
o2	#*
n-0.001
o0	#+
o41	#sin
v200	#t[201]
o41	#sin
v199	#t[200]
C201	#cons1[201]
o2	#*
n-0.001
o0	#+
o41	#sin
v201	#t[202]
o41	#sin
v200	#t[201]
C202	#cons1[202]
o2	#*
n-0.001
o0	#+
o41	#sin
v202	#t[203]
o41	#sin
v201	#t[202]
C203	#cons1[203]
o2	#*
n-0.001
o0	#+
o41	#sin
v203	#t[204]
o41	#sin
v202	#t[203]
C204	#cons1[204]
o2	#*
n-0.001
o0	#+
o41	#sin
v204	#t[205]
o41	#sin
v203	#t[204]
C205	#cons1[205]
o2	#*
n-0.001
o0	#+
o41	#sin
v205	#t[206]
o41	#sin
v204	#t[205]
C206	#cons1[206]
o2	#*
n-0.001
o0	#+
o41	#sin
v206	#t[207]
o41	#sin
v205	#t[206]
C207	#cons1[207]
o2	#*
n-0.001
o0	#+
o41	#sin
v207	#t[208]
o41	#sin
v206	#t[207]
C208	#cons1[208]
o2	#*
n-0.001
o0	#+
o41	#sin
v208	#t[209]
o41	#sin
v207	#t[208]
C209	#cons1[209]
o2	#*
n-0.001
o0	#+
o41	#sin
v209	#t[210]
o41	#sin
v208	#t[209]
C210	#cons1[210]
o2	#*
n-0.001
o0	#+
o41	#sin
v210	#t[211]
o41	#sin
v209	#t[210]
C211	#cons1[211]
o2	#*
n-0.001
o0	#+
o41	#sin
v211	#t[212]
o41	#sin
v210	#t[211]
C212	#cons1[212]
o2	#*
n-0.001
o0	#+
o41	#sin
v212	#t[213]
o41	#sin
v211	#t[212]
C213	#cons1[213]
o2	#*
n-0.001
o0	#+
o41	#sin
v213	#t[214]
o41	#sin
v212	#t[213]
C214	#cons1[214]
o2	#*
n-0.001
o0	#+
o41	#sin
v214	#t[215]
o41	#sin
v213	#t[214]
C215	#cons1[215]
o2	#*
n-0.001
o0	#+
o41	#sin
v215	#t[216]
o41	#sin
v214	#t[215]
C216	#cons1[216]
o2	#*
n-0.001
o0	#+
o41	#sin
v216	#t[217]
o41	#sin
v215	#t[216]
C217	#cons1[217]
o2	#*
n-0.001
o0	#+
o41	#sin
v217	#t[218]
o41	#sin
v216	#t[217]
C218	#cons1[218]
o2	#*
n-0.001
o0	#+
o41	#sin
v218	#t[219]
o41	#sin
v217	#t[218]
C219	#cons1[219]
o2	#*
n-0.001
o0	#+
o41	#sin
v219	#t[220]
o41	#sin
v218	#t[219]
C220	#cons1[220]
o2	#*
n-0.001
o0	#+
o41	#sin
v220	#t[221]
o41	#sin
v219	#t[220]
C221	#cons1[221]
o2	#*
n-0.001
o0	#+
o41	#sin
v221	#t[222]
o41	#sin
v220	#t[221]
C222	#cons1[222]
o2	#*
n-0.001
o0	#+
o41	#sin
v222	#t[223]
o41	#sin
v221	#t[222]
C223	#cons1[223]
o2	#*
n-0.001
o0	#+
o41	#sin
v223	#t[224]
o41	#sin
v222	#t[223]
C224	#cons1[224]
o2	#*
n-0.001
o0	#+
o41	#sin
v224	#t[225]
o41	#sin
v223	#t[224]
C225	#cons1[225]
o2	#*
n-0.001
o0	#+
o41	#sin
v225	#t[226]
o41	#sin
v224	#t[225]
C226	#cons1[226]
o2	#*
n-0.001
o0	#+
o41	#sin
v226	#t[227]
o41	#sin
v225	#t[226]
C227	#cons1[227]
o2	#*
n-0.001
o0	#+
o41	#sin
v227	#t[228]
o41	#sin
v226	#t[227]
C228	#cons1[228]
o2	#*
n-0.001
o0	#+
o41	#sin
v228	#t[229]
o41	#sin
v227	#t[228]
C229	#cons1[229]
o2	#*
n-0.001
o0	#+
o41	#sin
v229	#t[230]
o41	#sin
v228	#t[229]
C230	#cons1[230]
o2	#*
n-0.001
o0	#+
o41	#sin
v230	#t[231]
o41	#sin
v229	#t[230]
C231	#cons1[231]
o2	#*
n-0.001
o0	#+
o41	#sin
v231	#t[232]
o41	#sin
v230	#t[231]
C232	#cons1[232]
o2	#*
n-0.001
o0	#+
o41	#sin
v232	#t[233]
o41	#sin
v231	#t[232]
C233	#cons1[233]
o2	#*
n-0.001
o0	#+
o41	#sin
v233	#t[234]
o41	#sin
v232	#t[233]
C234	#cons1[234]
o2	#*
n-0.001
o0	#+
o41	#sin
v234	#t[235]
o41	#sin
v233	#t[234]
C235	#cons1[235]
o2	#*
n-0.001
o0	#+
o41	#sin
v235	#t[236]
o41	#sin
v234	#t[235]
C236	#cons1[236]
o2	#*
n-0.001
o0	#+
o41	#sin
v236	#t[237]
o41	#sin
v235	#t[236]
C237	#cons1[237]
o2	#*
n-0.001
o0	#+
o41	#sin
v237	#t[238]
o41	#sin
v236	#t[237]
C238	#cons1[238]
o2	#*
n-0.001
o0	#+
o41	#sin
v238	#t[239]
o41	#sin
v237	#t[238]
C239	#cons1[239]
o2	#*
n-0.001
o0	#+
o41	#sin
v239	#t[240]
o41	#sin
v238	#t[239]
C240	#cons1[240]
o2	#*
n-0.001
o0	#+
o41	#sin
v240	#t[241]
o41	#sin
v239	#t[240]
C241	#cons1[241]
o2	#*
n-0.001
o0	#+
o41	#sin
v241	#t[242]
o41	#sin
v240	#t[241]
C242	#cons1[242]
o2	#*
n-0.001
o0	#+
o41	#sin
v242	#t[243]
o41	#sin
v241	#t[242]
C243	#cons1[243]
o2	#*
n-0.001
o0	#+
o41	#sin
v243	#t[244]
o41	#sin
v242	#t[243]
C244	#cons1[244]
o2	#*
n-0.001
o0	#+
o41	#sin
v244	#t[245]
o41	#sin
v243	#t[244]
C245	#cons1[245]
o2	#*
n-0.001
o0	#+
o41	#sin
v245	#t[246]
o41	#sin
v244	#t[245]
C246	#cons1[246]
o2	#*
n-0.001
o0	#+
o41	#sin
v246	#t[247]
o41	#sin
v245	#t[246]
C247	#cons1[247]
o2	#*
n-0.001
o0	#+
o41	#sin
v247	#t[248]
o41	#sin
v246	#t[247]
C248	#cons1[248]
o2	#*
n-0.001
o0	#+
o41	#sin
v248	#t[249]
o41	#sin
v247	#t[248]
C249	#cons1[249]
o2	#*
n-0.001
o0	#+
o41	#sin
v249	#t[250]
o41	#sin
v248	#t[249]
C250	#cons1[250]
o2	#*
n-0.001
o0	#+
o41	#sin
v250	#t[251]
o41	#sin
v249	#t[250]
C251	#cons1[251]
o2	#*
n-0.001
o0	#+
o41	#sin
v251	#t[252]
o41	#sin
v250	#t[251]
C252	#cons1[252]
o2	#*
n-0.001
o0	#+
o41	#sin
v252	#t[253]
o41	#sin
v251	#t[252]
C253	#cons1[253]
o2	#*
n-0.001
o0	#+
o41	#sin
v253	#t[254]
o41	#sin
v252	#t[253]
C254	#cons1[254]
o2	#*
n-0.001
o0	#+
o41	#sin
v254	#t[255]
o41	#sin
v253	#t[254]
C255	#cons1[255]
o2	#*
n-0.001
o0	#+
o41	#sin
v255	#t[256]
o41	#sin
v254	#t[255]
C256	#cons1[256]
o2	#*
n-0.001
o0	#+
o41	#sin
v256	#t[257]
o41	#sin
v255	#t[256]
C257	#cons1[257]
o2	#*
n-0.001
o0	#+
o41	#sin
v257	#t[258]
o41	#sin
v256	#t[257]
C258	#cons1[258]
o2	#*
n-0.001
o0	#+
o41	#sin
v258	#t[259]
o41	#sin
v257	#t[258]
C259	#cons1[259]
o2	#*
n-0.001
o0	#+
o41	#sin
v259	#t[260]
o41	#sin
v258	#t[259]
C260	#cons1[260]
o2	#*
n-0.001
o0	#+
o41	#sin
v260	#t[261]
o41	#sin
v259	#t[260]
C261	#cons1[261]
o2	#*
n-0.001
o0	#+
o41	#sin
v261	#t[262]
o41	#sin
v260	#t[261]
C262	#cons1[262]
o2	#*
n-0.001
o0	#+
o41	#sin
v262	#t[263]
o41	#sin
v261	#t[262]
C263	#cons1[263]
o2	#*
n-0.001
o0	#+
o41	#sin
v263	#t[264]
o41	#sin
v262	#t[263]
C264	#cons1[264]
o2	#*
n-0.001
o0	#+
o41	#sin
v264	#t[265]
o41	#sin
v263	#t[264]
C265	#cons1[265]
o2	#*
n-0.001
o0	#+
o41	#sin
v265	#t[266]
o41	#sin
v264	#t[265]
C266	#cons1[266]
o2	#*
n-0.001
o0	#+
o41	#sin
v266	#t[267]
o41	#sin
v265	#t[266]
C267	#cons1[267]
o2	#*
n-0.001
o0	#+
o41	#sin
v267	#t[268]
o41	#sin
v266	#t[267]
C268	#cons1[268]
o2	#*
n-0.001
o0	#+
o41	#sin
v268	#t[269]
o41	#sin
v267	#t[268]
C269	#cons1[269]
o2	#*
n-0.001
o0	#+
o41	#sin
v269	#t[270]
o41	#sin
v268	#t[269]
C270	#cons1[270]
o2	#*
n-0.001
o0	#+
o41	#sin
v270	#t[271]
o41	#sin
v269	#t[270]
C271	#cons1[271]
o2	#*
n-0.001
o0	#+
o41	#sin
v271	#t[272]
o41	#sin
v270	#t[271]
C272	#cons1[272]
o2	#*
n-0.001
o0	#+
o41	#sin
v272	#t[273]
o41	#sin
v271	#t[272]
C273	#cons1[273]
o2	#*
n-0.001
o0	#+
o41	#sin
v273	#t[274]
o41	#sin
v272	#t[273]
C274	#cons1[274]
o2	#*
n-0.001
o0	#+
o41	#sin
v274	#t[275]
o41	#sin
v273	#t[274]
C275	#cons1[275]
o2	#*
n-0.001
o0	#+
o41	#sin
v275	#t[276]
o41	#sin
v274	#t[275]
C276	#cons1[276]
o2	#*
n-0.001
o0	#+
o41	#sin
v276	#t[277]
o41	#sin
v275	#t[276]
C277	#cons1[277]
o2	#*
n-0.001
o0	#+
o41	#sin
v277	#t[278]
o41	#sin
v276	#t[277]
C278	#cons1[278]
o2	#*
n-0.001
o0	#+
o41	#sin
v278	#t[279]
o41	#sin
v277	#t[278]
C279	#cons1[279]
o2	#*
n-0.001
o0	#+
o41	#sin
v279	#t[280]
o41	#sin
v278	#t[279]
C280	#cons1[280]
o2	#*
n-0.001
o0	#+
o41	#sin
v280	#t[281]
o41	#sin
v279	#t[280]
C281	#cons1[281]
o2	#*
n-0.001
o0	#+
o41	#sin
v281	#t[282]
o41	#sin
v280	#t[281]
C282	#cons1[282]
o2	#*
n-0.001
o0	#+
o41	#sin
v282	#t[283]
o41	#sin
v281	#t[282]
C283	#cons1[283]
o2	#*
n-0.001
o0	#+
o41	#sin
v283	#t[284]
o41	#sin
v282	#t[283]
C284	#cons1[284]
o2	#*
n-0.001
o0	#+
o41	#sin
v284	#t[285]
o41	#sin
v283	#t[284]
C285	#cons1[285]
o2	#*
n-0.001
o0	#+
o41	#sin
v285	#t[286]
o41	#sin
v284	#t[285]
C286	#cons1[286]
o2	#*
n-0.001
o0	#+
o41	#sin
v286	#t[287]
o41	#sin
v285	#t[286]
C287	#cons1[287]
o2	#*
n-0.001
o0	#+
o41	#sin
v287	#t[288]
o41	#sin
v286	#t[287]
C288	#cons1[288]
o2	#*
n-0.001
o0	#+
o41	#sin
v288	#t[289]
o41	#sin
v287	#t[288]
C289	#cons1[289]
o2	#*
n-0.001
o0	#+
o41	#sin
v289	#t[290]
o41	#sin
v288	#t[289]
C290	#cons1[290]
o2	#*
n-0.001
o0	#+
o41	#sin
v290	#t[291]
o41	#sin
v289	#t[290]
C291	#cons1[291]
o2	#*
n-0.001
o0	#+
o41	#sin
v291	#t[292]
o41	#sin
v290	#t[291]
C292	#cons1[292]
o2	#*
n-0.001
o0	#+
o41	#sin
v292	#t[293]
o41	#sin
v291	#t[292]
C293	#cons1[293]
o2	#*
n-0.001
o0	#+
o41	#sin
v293	#t[294]
o41	#sin
v292	#t[293]
C294	#cons1[294]
o2	#*
n-0.001
o0	#+
o41	#sin
v294	#t[295]
o41	#sin
v293	#t[294]
C295	#cons1[295]
o2	#*
n-0.001
o0	#+
o41	#sin
v295	#t[296]
o41	#sin
v294	#t[295]
C296	#cons1[296]
o2	#*
n-0.001
o0	#+
o41	#sin
v296	#t[297]
o41	#sin
v295	#t[296]
C297	#cons1[297]
o2	#*
n-0.001
o0	#+
o41	#sin
v297	#t[298]
o41	#sin
v296	#t[297]
C298	#cons1[298]
o2	#*
n-0.001
o0	#+
o41	#sin
v298	#t[299]
o41	#sin
v297	#t[298]
C299	#cons1[299]
o2	#*
n-0.001
o0	#+
o41	#sin
v299	#t[300]
o41	#sin
v298	#t[299]
C300	#cons1[300]
o2	#*
n-0.001
o0	#+
o41	#sin
v300	#t[301]
o41	#sin
v299	#t[300]
C301	#cons1[301]
o2	#*
n-0.001
o0	#+
o41	#sin
v301	#t[302]
o41	#sin
v300	#t[301]
C302	#cons1[302]
o2	#*
n-0.001
o0	#+
o41	#sin
v302	#t[303]
o41	#sin
v301	#t[302]
C303	#cons1[303]
o2	#*
n-0.001
o0	#+
o41	#sin
v303	#t[304]
o41	#sin
v302	#t[303]
C304	#cons1[304]
o2	#*
n-0.001
o0	#+
o41	#sin
v304	#t[305]
o41	#sin
v303	#t[304]
C305	#cons1[305]
o2	#*
n-0.001
o0	#+
o41	#sin
v305	#t[306]
o41	#sin
v304	#t[305]
C306	#cons1[306]
o2	#*
n-0.001
o0	#+
o41	#sin
v306	#t[307]
o41	#sin
v305	#t[306]
C307	#cons1[307]
o2	#*
n-0.001
o0	#+
o41	#sin
v307	#t[308]
o41	#sin
v306	#t[307]
C308	#cons1[308]
o2	#*
n-0.001
o0	#+
o41	#sin
v308	#t[309]
o41	#sin
v307	#t[308]
C309	#cons1[309]
o2	#*
n-0.001
o0	#+
o41	#sin
v309	#t[310]
o41	#sin
v308	#t[309]
C310	#cons1[310]
o2	#*
n-0.001
o0	#+
o41	#sin
v310	#t[311]
o41	#sin
v309	#t[310]
C311	#cons1[311]
o2	#*
n-0.001
o0	#+
o41	#sin
v311	#t[312]
o41	#sin
v310	#t[311]
C312	#cons1[312]
o2	#*
n-0.001
o0	#+
o41	#sin
v312	#t[313]
o41	#sin
v311	#t[312]
C313	#cons1[313]
o2	#*
n-0.001
o0	#+
o41	#sin
v313	#t[314]
o41	#sin
v312	#t[313]
C314	#cons1[314]
o2	#*
n-0.001
o0	#+
o41	#sin
v314	#t[315]
o41	#sin
v313	#t[314]
C315	#cons1[315]
o2	#*
n-0.001
o0	#+
o41	#sin
v315	#t[316]
o41	#sin
v314	#t[315]
C316	#cons1[316]
o2	#*
n-0.001
o0	#+
o41	#sin
v316	#t[317]
o41	#sin
v315	#t[316]
C317	#cons1[317]
o2	#*
n-0.001
o0	#+
o41	#sin
v317	#t[318]
o41	#sin
v316	#t[317]
C318	#cons1[318]
o2	#*
n-0.001
o0	#+
o41	#sin
v318	#t[319]
o41	#sin
v317	#t[318]
C319	#cons1[319]
o2	#*
n-0.001
o0	#+
o41	#sin
v319	#t[320]
o41	#sin
v318	#t[319]
C320	#cons1[320]
o2	#*
n-0.001
o0	#+
o41	#sin
v320	#t[321]
o41	#sin
v319	#t[320]
C321	#cons1[321]
o2	#*
n-0.001
o0	#+
o41	#sin
v321	#t[322]
o41	#sin
v320	#t[321]
C322	#cons1[322]
o2	#*
n-0.001
o0	#+
o41	#sin
v322	#t[323]
o41	#sin
v321	#t[322]
C323	#cons1[323]
o2	#*
n-0.001
o0	#+
o41	#sin
v323	#t[324]
o41	#sin
v322	#t[323]
C324	#cons1[324]
o2	#*
n-0.001
o0	#+
o41	#sin
v324	#t[325]
o41	#sin
v323	#t[324]
C325	#cons1[325]
o2	#*
n-0.001
o0	#+
o41	#sin
v325	#t[326]
o41	#sin
v324	#t[325]
C326	#cons1[326]
o2	#*
n-0.001
o0	#+
o41	#sin
v326	#t[327]
o41	#sin
v325	#t[326]
C327	#cons1[327]
o2	#*
n-0.001
o0	#+
o41	#sin
v327	#t[328]
o41	#sin
v326	#t[327]
C328	#cons1[328]
o2	#*
n-0.001
o0	#+
o41	#sin
v328	#t[329]
o41	#sin
v327	#t[328]
C329	#cons1[329]
o2	#*
n-0.001
o0	#+
o41	#sin
v329	#t[330]
o41	#sin
v328	#t[329]
C330	#cons1[330]
o2	#*
n-0.001
o0	#+
o41	#sin
v330	#t[331]
o41	#sin
v329	#t[330]
C331	#cons1[331]
o2	#*
n-0.001
o0	#+
o41	#sin
v331	#t[332]
o41	#sin
v330	#t[331]
C332	#cons1[332]
o2	#*
n-0.001
o0	#+
o41	#sin
v332	#t[333]
o41	#sin
v331	#t[332]
C333	#cons1[333]
o2	#*
n-0.001
o0	#+
o41	#sin
v333	#t[334]
o41	#sin
v332	#t[333]
C334	#cons1[334]
o2	#*
n-0.001
o0	#+
o41	#sin
v334	#t[335]
o41	#sin
v333	#t[334]
C335	#cons1[335]
o2	#*
n-0.001
o0	#+
o41	#sin
v335	#t[336]
o41	#sin
v334	#t[335]
C336	#cons1[336]
o2	#*
n-0.001
o0	#+
o41	#sin
v336	#t[337]
o41	#sin
v335	#t[336]
C337	#cons1[337]
o2	#*
n-0.001
o0	#+
o41	#sin
v337	#t[338]
o41	#sin
v336	#t[337]
C338	#cons1[338]
o2	#*
n-0.001
o0	#+
o41	#sin
v338	#t[339]
o41	#sin
v337	#t[338]
C339	#cons1[339]
o2	#*
n-0.001
o0	#+
o41	#sin
v339	#t[340]
o41	#sin
v338	#t[339]
C340	#cons1[340]
o2	#*
n-0.001
o0	#+
o41	#sin
v340	#t[341]
o41	#sin
v339	#t[340]
C341	#cons1[341]
o2	#*
n-0.001
o0	#+
o41	#sin
v341	#t[342]
o41	#sin
v340	#t[341]
C342	#cons1[342]
o2	#*
n-0.001
o0	#+
o41	#sin
v342	#t[343]
o41	#sin
v341	#t[342]
C343	#cons1[343]
o2	#*
n-0.001
o0	#+
o41	#sin
v343	#t[344]
o41	#sin
v342	#t[343]
C344	#cons1[344]
o2	#*
n-0.001
o0	#+
o41	#sin
v344	#t[345]
o41	#sin
v343	#t[344]
C345	#cons1[345]
o2	#*
n-0.001
o0	#+
o41	#sin
v345	#t[346]
o41	#sin
v344	#t[345]
C346	#cons1[346]
o2	#*
n-0.001
o0	#+
o41	#sin
v346	#t[347]
o41	#sin
v345	#t[346]
C347	#cons1[347]
o2	#*
n-0.001
o0	#+
o41	#sin
v347	#t[348]
o41	#sin
v346	#t[347]
C348	#cons1[348]
o2	#*
n-0.001
o0	#+
o41	#sin
v348	#t[349]
o41	#sin
v347	#t[348]
C349	#cons1[349]
o2	#*
n-0.001
o0	#+
o41	#sin
v349	#t[350]
o41	#sin
v348	#t[349]
C350	#cons1[350]
o2	#*
n-0.001
o0	#+
o41	#sin
v350	#t[351]
o41	#sin
v349	#t[350]
C351	#cons1[351]
o2	#*
n-0.001
o0	#+
o41	#sin
v351	#t[352]
o41	#sin
v350	#t[351]
C352	#cons1[352]
o2	#*
n-0.001
o0	#+
o41	#sin
v352	#t[353]
o41	#sin
v351	#t[352]
C353	#cons1[353]
o2	#*
n-0.001
o0	#+
o41	#sin
v353	#t[354]
o41	#sin
v352	#t[353]
C354	#cons1[354]
o2	#*
n-0.001
o0	#+
o41	#sin
v354	#t[355]
o41	#sin
v353	#t[354]
C355	#cons1[355]
o2	#*
n-0.001
o0	#+
o41	#sin
v355	#t[356]
o41	#sin
v354	#t[355]
C356	#cons1[356]
o2	#*
n-0.001
o0	#+
o41	#sin
v356	#t[357]
o41	#sin
v355	#t[356]
C357	#cons1[357]
o2	#*
n-0.001
o0	#+
o41	#sin
v357	#t[358]
o41	#sin
v356	#t[357]
C358	#cons1[358]
o2	#*
n-0.001
o0	#+
o41	#sin
v358	#t[359]
o41	#sin
v357	#t[358]
C359	#cons1[359]
o2	#*
n-0.001
o0	#+
o41	#sin
v359	#t[360]
o41	#sin
v358	#t[359]
C360	#cons1[360]
o2	#*
n-0.001
o0	#+
o41	#sin
v360	#t[361]
o41	#sin
v359	#t[360]
C361	#cons1[361]
o2	#*
n-0.001
o0	#+
o41	#sin
v361	#t[362]
o41	#sin
v360	#t[361]
C362	#cons1[362]
o2	#*
n-0.001
o0	#+
o41	#sin
v362	#t[363]
o41	#sin
v361	#t[362]
C363	#cons1[363]
o2	#*
n-0.001
o0	#+
o41	#sin
v363	#t[364]
o41	#sin
v362	#t[363]
C364	#cons1[364]
o2	#*
n-0.001
o0	#+
o41	#sin
v364	#t[365]
o41	#sin
v363	#t[364]
C365	#cons1[365]
o2	#*
n-0.001
o0	#+
o41	#sin
v365	#t[366]
o41	#sin
v364	#t[365]
C366	#cons1[366]
o2	#*
n-0.001
o0	#+
o41	#sin
v366	#t[367]
o41	#sin
v365	#t[366]
C367	#cons1[367]
o2	#*
n-0.001
o0	#+
o41	#sin
v367	#t[368]
o41	#sin
v366	#t[367]
C368	#cons1[368]
o2	#*
n-0.001
o0	#+
o41	#sin
v368	#t[369]
o41	#sin
v367	#t[368]
C369	#cons1[369]
o2	#*
n-0.001
o0	#+
o41	#sin
v369	#t[370]
o41	#sin
v368	#t[369]
C370	#cons1[370]
o2	#*
n-0.001
o0	#+
o41	#sin
v370	#t[371]
o41	#sin
v369	#t[370]
C371	#cons1[371]
o2	#*
n-0.001
o0	#+
o41	#sin
v371	#t[372]
o41	#sin
v370	#t[371]
C372	#cons1[372]
o2	#*
n-0.001
o0	#+
o41	#sin
v372	#t[373]
o41	#sin
v371	#t[372]
C373	#cons1[373]
o2	#*
n-0.001
o0	#+
o41	#sin
v373	#t[374]
o41	#sin
v372	#t[373]
C374	#cons1[374]
o2	#*
n-0.001
o0	#+
o41	#sin
v374	#t[375]
o41	#sin
v373	#t[374]
C375	#cons1[375]
o2	#*
n-0.001
o0	#+
o41	#sin
v375	#t[376]
o41	#sin
v374	#t[375]
C376	#cons1[376]
o2	#*
n-0.001
o0	#+
o41	#sin
v376	#t[377]
o41	#sin
v375	#t[376]
C377	#cons1[377]
o2	#*
n-0.001
o0	#+
o41	#sin
v377	#t[378]
o41	#sin
v376	#t[377]
C378	#cons1[378]
o2	#*
n-0.001
o0	#+
o41	#sin
v378	#t[379]
o41	#sin
v377	#t[378]
C379	#cons1[379]
o2	#*
n-0.001
o0	#+
o41	#sin
v379	#t[380]
o41	#sin
v378	#t[379]
C380	#cons1[380]
o2	#*
n-0.001
o0	#+
o41	#sin
v380	#t[381]
o41	#sin
v379	#t[380]
C381	#cons1[381]
o2	#*
n-0.001
o0	#+
o41	#sin
v381	#t[382]
o41	#sin
v380	#t[381]
C382	#cons1[382]
o2	#*
n-0.001
o0	#+
o41	#sin
v382	#t[383]
o41	#sin
v381	#t[382]
C383	#cons1[383]
o2	#*
n-0.001
o0	#+
o41	#sin
v383	#t[384]
o41	#sin
v382	#t[383]
C384	#cons1[384]
o2	#*
n-0.001
o0	#+
o41	#sin
v384	#t[385]
o41	#sin
v383	#t[384]
C385	#cons1[385]
o2	#*
n-0.001
o0	#+
o41	#sin
v385	#t[386]
o41	#sin
v384	#t[385]
C386	#cons1[386]
o2	#*
n-0.001
o0	#+
o41	#sin
v386	#t[387]
o41	#sin
v385	#t[386]
C387	#cons1[387]
o2	#*
n-0.001
o0	#+
o41	#sin
v387	#t[388]
o41	#sin
v386	#t[387]
C388	#cons1[388]
o2	#*
n-0.001
o0	#+
o41	#sin
v388	#t[389]
o41	#sin
v387	#t[388]
C389	#cons1[389]
o2	#*
n-0.001
o0	#+
o41	#sin
v389	#t[390]
o41	#sin
v388	#t[389]
C390	#cons1[390]
o2	#*
n-0.001
o0	#+
o41	#sin
v390	#t[391]
o41	#sin
v389	#t[390]
C391	#cons1[391]
o2	#*
n-0.001
o0	#+
o41	#sin
v391	#t[392]
o41	#sin
v390	#t[391]
C392	#cons1[392]
o2	#*
n-0.001
o0	#+
o41	#sin
v392	#t[393]
o41	#sin
v391	#t[392]
C393	#cons1[393]
o2	#*
n-0.001
o0	#+
o41	#sin
v393	#t[394]
o41	#sin
v392	#t[393]
C394	#cons1[394]
o2	#*
n-0.001
o0	#+
o41	#sin
v394	#t[395]
o41	#sin
v393	#t[394]
C395	#cons1[395]
o2	#*
n-0.001
o0	#+
o41	#sin
v395	#t[396]
o41	#sin
v394	#t[395]
C396	#cons1[396]
o2	#*
n-0.001
o0	#+
o41	#sin
v396	#t[397]
o41	#sin
v395	#t[396]
C397	#cons1[397]
o2	#*
n-0.001
o0	#+
o41	#sin
v397	#t[398]
o41	#sin
v396	#t[397]
C398	#cons1[398]
o2	#*
n-0.001
o0	#+
o41	#sin
v398	#t[399]
o41	#sin
v397	#t[398]
C399	#cons1[399]
o2	#*
n-0.001
o0	#+
o41	#sin
v399	#t[400]
o41	#sin
v398	#t[399]
C400	#cons1[400]
o2	#*
n-0.001
o0	#+
o41	#sin
v400	#t[401]
o41	#sin
v399	#t[400]
C401	#cons1[401]
o2	#*
n-0.001
o0	#+
o41	#sin
v401	#t[402]
o41	#sin
v400	#t[401]
C402	#cons1[402]
o2	#*
n-0.001
o0	#+
o41	#sin
v402	#t[403]
o41	#sin
v401	#t[402]
C403	#cons1[403]
o2	#*
n-0.001
o0	#+
o41	#sin
v403	#t[404]
o41	#sin
v402	#t[403]
C404	#cons1[404]
o2	#*
n-0.001
o0	#+
o41	#sin
v404	#t[405]
o41	#sin
v403	#t[404]
C405	#cons1[405]
o2	#*
n-0.001
o0	#+
o41	#sin
v405	#t[406]
o41	#sin
v404	#t[405]
C406	#cons1[406]
o2	#*
n-0.001
o0	#+
o41	#sin
v406	#t[407]
o41	#sin
v405	#t[406]
C407	#cons1[407]
o2	#*
n-0.001
o0	#+
o41	#sin
v407	#t[408]
o41	#sin
v406	#t[407]
C408	#cons1[408]
o2	#*
n-0.001
o0	#+
o41	#sin
v408	#t[409]
o41	#sin
v407	#t[408]
C409	#cons1[409]
o2	#*
n-0.001
o0	#+
o41	#sin
v409	#t[410]
o41	#sin
v408	#t[409]
C410	#cons1[410]
o2	#*
n-0.001
o0	#+
o41	#sin
v410	#t[411]
o41	#sin
v409	#t[410]
C411	#cons1[411]
o2	#*
n-0.001
o0	#+
o41	#sin
v411	#t[412]
o41	#sin
v410	#t[411]
C412	#cons1[412]
o2	#*
n-0.001
o0	#+
o41	#sin
v412	#t[413]
o41	#sin
v411	#t[412]
C413	#cons1[413]
o2	#*
n-0.001
o0	#+
o41	#sin
v413	#t[414]
o41	#sin
v412	#t[413]
C414	#cons1[414]
o2	#*
n-0.001
o0	#+
o41	#sin
v414	#t[415]
o41	#sin
v413	#t[414]
C415	#cons1[415]
o2	#*
n-0.001
o0	#+
o41	#sin
v415	#t[416]
o41	#sin
v414	#t[415]
C416	#cons1[416]
o2	#*
n-0.001
o0	#+
o41	#sin
v416	#t[417]
o41	#sin
v415	#t[416]
C417	#cons1[417]
o2	#*
n-0.001
o0	#+
o41	#sin
v417	#t[418]
o41	#sin
v416	#t[417]
C418	#cons1[418]
o2	#*
n-0.001
o0	#+
o41	#sin
v418	#t[419]
o41	#sin
v417	#t[418]
C419	#cons1[419]
o2	#*
n-0.001
o0	#+
o41	#sin
v419	#t[420]
o41	#sin
v418	#t[419]
C420	#cons1[420]
o2	#*
n-0.001
o0	#+
o41	#sin
v420	#t[421]
o41	#sin
v419	#t[420]
C421	#cons1[421]
o2	#*
n-0.001
o0	#+
o41	#sin
v421	#t[422]
o41	#sin
v420	#t[421]
C422	#cons1[422]
o2	#*
n-0.001
o0	#+
o41	#sin
v422	#t[423]
o41	#sin
v421	#t[422]
C423	#cons1[423]
o2	#*
n-0.001
o0	#+
o41	#sin
v423	#t[424]
o41	#sin
v422	#t[423]
C424	#cons1[424]
o2	#*
n-0.001
o0	#+
o41	#sin
v424	#t[425]
o41	#sin
v423	#t[424]
C425	#cons1[425]
o2	#*
n-0.001
o0	#+
o41	#sin
v425	#t[426]
o41	#sin
v424	#t[425]
C426	#cons1[426]
o2	#*
n-0.001
o0	#+
o41	#sin
v426	#t[427]
o41	#sin
v425	#t[426]
C427	#cons1[427]
o2	#*
n-0.001
o0	#+
o41	#sin
v427	#t[428]
o41	#sin
v426	#t[427]
C428	#cons1[428]
o2	#*
n-0.001
o0	#+
o41	#sin
v428	#t[429]
o41	#sin
v427	#t[428]
C429	#cons1[429]
o2	#*
n-0.001
o0	#+
o41	#sin
v429	#t[430]
o41	#sin
v428	#t[429]
C430	#cons1[430]
o2	#*
n-0.001
o0	#+
o41	#sin
v430	#t[431]
o41	#sin
v429	#t[430]
C431	#cons1[431]
o2	#*
n-0.001
o0	#+
o41	#sin
v431	#t[432]
o41	#sin
v430	#t[431]
C432	#cons1[432]
o2	#*
n-0.001
o0	#+
o41	#sin
v432	#t[433]
o41	#sin
v431	#t[432]
C433	#cons1[433]
o2	#*
n-0.001
o0	#+
o41	#sin
v433	#t[434]
o41	#sin
v432	#t[433]
C434	#cons1[434]
o2	#*
n-0.001
o0	#+
o41	#sin
v434	#t[435]
o41	#sin
v433	#t[434]
C435	#cons1[435]
o2	#*
n-0.001
o0	#+
o41	#sin
v435	#t[436]
o41	#sin
v434	#t[435]
C436	#cons1[436]
o2	#*
n-0.001
o0	#+
o41	#sin
v436	#t[437]
o41	#sin
v435	#t[436]
C437	#cons1[437]
o2	#*
n-0.001
o0	#+
o41	#sin
v437	#t[438]
o41	#sin
v436	#t[437]
C438	#cons1[438]
o2	#*
n-0.001
o0	#+
o41	#sin
v438	#t[439]
o41	#sin
v437	#t[438]
C439	#cons1[439]
o2	#*
n-0.001
o0	#+
o41	#sin
v439	#t[440]
o41	#sin
v438	#t[439]
C440	#cons1[440]
o2	#*
n-0.001
o0	#+
o41	#sin
v440	#t[441]
o41	#sin
v439	#t[440]
C441	#cons1[441]
o2	#*
n-0.001
o0	#+
o41	#sin
v441	#t[442]
o41	#sin
v440	#t[441]
C442	#cons1[442]
o2	#*
n-0.001
o0	#+
o41	#sin
v442	#t[443]
o41	#sin
v441	#t[442]
C443	#cons1[443]
o2	#*
n-0.001
o0	#+
o41	#sin
v443	#t[444]
o41	#sin
v442	#t[443]
C444	#cons1[444]
o2	#*
n-0.001
o0	#+
o41	#sin
v444	#t[445]
o41	#sin
v443	#t[444]
C445	#cons1[445]
o2	#*
n-0.001
o0	#+
o41	#sin
v445	#t[446]
o41	#sin
v444	#t[445]
C446	#cons1[446]
o2	#*
n-0.001
o0	#+
o41	#sin
v446	#t[447]
o41	#sin
v445	#t[446]
C447	#cons1[447]
o2	#*
n-0.001
o0	#+
o41	#sin
v447	#t[448]
o41	#sin
v446	#t[447]
C448	#cons1[448]
o2	#*
n-0.001
o0	#+
o41	#sin
v448	#t[449]
o41	#sin
v447	#t[448]
C449	#cons1[449]
o2	#*
n-0.001
o0	#+
o41	#sin
v449	#t[450]
o41	#sin
v448	#t[449]
C450	#cons1[450]
o2	#*
n-0.001
o0	#+
o41	#sin
v450	#t[451]
o41	#sin
v449	#t[450]
C451	#cons1[451]
o2	#*
n-0.001
o0	#+
o41	#sin
v451	#t[452]
o41	#sin
v450	#t[451]
C452	#cons1[452]
o2	#*
n-0.001
o0	#+
o41	#sin
v452	#t[453]
o41	#sin
v451	#t[452]
C453	#cons1[453]
o2	#*
n-0.001
o0	#+
o41	#sin
v453	#t[454]
o41	#sin
v452	#t[453]
C454	#cons1[454]
o2	#*
n-0.001
o0	#+
o41	#sin
v454	#t[455]
o41	#sin
v453	#t[454]
C455	#cons1[455]
o2	#*
n-0.001
o0	#+
o41	#sin
v455	#t[456]
o41	#sin
v454	#t[455]
C456	#cons1[456]
o2	#*
n-0.001
o0	#+
o41	#sin
v456	#t[457]
o41	#sin
v455	#t[456]
C457	#cons1[457]
o2	#*
n-0.001
o0	#+
o41	#sin
v457	#t[458]
o41	#sin
v456	#t[457]
C458	#cons1[458]
o2	#*
n-0.001
o0	#+
o41	#sin
v458	#t[459]
o41	#sin
v457	#t[458]
C459	#cons1[459]
o2	#*
n-0.001
o0	#+
o41	#sin
v459	#t[460]
o41	#sin
v458	#t[459]
C460	#cons1[460]
o2	#*
n-0.001
o0	#+
o41	#sin
v460	#t[461]
o41	#sin
v459	#t[460]
C461	#cons1[461]
o2	#*
n-0.001
o0	#+
o41	#sin
v461	#t[462]
o41	#sin
v460	#t[461]
C462	#cons1[462]
o2	#*
n-0.001
o0	#+
o41	#sin
v462	#t[463]
o41	#sin
v461	#t[462]
C463	#cons1[463]
o2	#*
n-0.001
o0	#+
o41	#sin
v463	#t[464]
o41	#sin
v462	#t[463]
C464	#cons1[464]
o2	#*
n-0.001
o0	#+
o41	#sin
v464	#t[465]
o41	#sin
v463	#t[464]
C465	#cons1[465]
o2	#*
n-0.001
o0	#+
o41	#sin
v465	#t[466]
o41	#sin
v464	#t[465]
C466	#cons1[466]
o2	#*
n-0.001
o0	#+
o41	#sin
v466	#t[467]
o41	#sin
v465	#t[466]
C467	#cons1[467]
o2	#*
n-0.001
o0	#+
o41	#sin
v467	#t[468]
o41	#sin
v466	#t[467]
C468	#cons1[468]
o2	#*
n-0.001
o0	#+
o41	#sin
v468	#t[469]
o41	#sin
v467	#t[468]
C469	#cons1[469]
o2	#*
n-0.001
o0	#+
o41	#sin
v469	#t[470]
o41	#sin
v468	#t[469]
C470	#cons1[470]
o2	#*
n-0.001
o0	#+
o41	#sin
v470	#t[471]
o41	#sin
v469	#t[470]
C471	#cons1[471]
o2	#*
n-0.001
o0	#+
o41	#sin
v471	#t[472]
o41	#sin
v470	#t[471]
C472	#cons1[472]
o2	#*
n-0.001
o0	#+
o41	#sin
v472	#t[473]
o41	#sin
v471	#t[472]
C473	#cons1[473]
o2	#*
n-0.001
o0	#+
o41	#sin
v473	#t[474]
o41	#sin
v472	#t[473]
C474	#cons1[474]
o2	#*
n-0.001
o0	#+
o41	#sin
v474	#t[475]
o41	#sin
v473	#t[474]
C475	#cons1[475]
o2	#*
n-0.001
o0	#+
o41	#sin
v475	#t[476]
o41	#sin
v474	#t[475]
C476	#cons1[476]
o2	#*
n-0.001
o0	#+
o41	#sin
v476	#t[477]
o41	#sin
v475	#t[476]
C477	#cons1[477]
o2	#*
n-0.001
o0	#+
o41	#sin
v477	#t[478]
o41	#sin
v476	#t[477]
C478	#cons1[478]
o2	#*
n-0.001
o0	#+
o41	#sin
v478	#t[479]
o41	#sin
v477	#t[478]
C479	#cons1[479]
o2	#*
n-0.001
o0	#+
o41	#sin
v479	#t[480]
o41	#sin
v478	#t[479]
C480	#cons1[480]
o2	#*
n-0.001
o0	#+
o41	#sin
v480	#t[481]
o41	#sin
v479	#t[480]
C481	#cons1[481]
o2	#*
n-0.001
o0	#+
o41	#sin
v481	#t[482]
o41	#sin
v480	#t[481]
C482	#cons1[482]
o2	#*
n-0.001
o0	#+
o41	#sin
v482	#t[483]
o41	#sin
v481	#t[482]
C483	#cons1[483]
o2	#*
n-0.001
o0	#+
o41	#sin
v483	#t[484]
o41	#sin
v482	#t[483]
C484	#cons1[484]
o2	#*
n-0.001
o0	#+
o41	#sin
v484	#t[485]
o41	#sin
v483	#t[484]
C485	#cons1[485]
o2	#*
n-0.001
o0	#+
o41	#sin
v485	#t[486]
o41	#sin
v484	#t[485]
C486	#cons1[486]
o2	#*
n-0.001
o0	#+
o41	#sin
v486	#t[487]
o41	#sin
v485	#t[486]
C487	#cons1[487]
o2	#*
n-0.001
o0	#+
o41	#sin
v487	#t[488]
o41	#sin
v486	#t[487]
C488	#cons1[488]
o2	#*
n-0.001
o0	#+
o41	#sin
v488	#t[489]
o41	#sin
v487	#t[488]
C489	#cons1[489]
o2	#*
n-0.001
o0	#+
o41	#sin
v489	#t[490]
o41	#sin
v488	#t[489]
C490	#cons1[490]
o2	#*
n-0.001
o0	#+
o41	#sin
v490	#t[491]
o41	#sin
v489	#t[490]
C491	#cons1[491]
o2	#*
n-0.001
o0	#+
o41	#sin
v491	#t[492]
o41	#sin
v490	#t[491]
C492	#cons1[492]
o2	#*
n-0.001
o0	#+
o41	#sin
v492	#t[493]
o41	#sin
v491	#t[492]
C493	#cons1[493]
o2	#*
n-0.001
o0	#+
o41	#sin
v493	#t[494]
o41	#sin
v492	#t[493]
C494	#cons1[494]
o2	#*
n-0.001
o0	#+
o41	#sin
v494	#t[495]
o41	#sin
v493	#t[494]
C495	#cons1[495]
o2	#*
n-0.001
o0	#+
o41	#sin
v495	#t[496]
o41	#sin
v494	#t[495]
C496	#cons1[496]
o2	#*
n-0.001
o0	#+
o41	#sin
v496	#t[497]
o41	#sin
v495	#t[496]
C497	#cons1[497]
o2	#*
n-0.001
o0	#+
o41	#sin
v497	#t[498]
o41	#sin
v496	#t[497]
C498	#cons1[498]
o2	#*
n-0.001
o0	#+
o41	#sin
v498	#t[499]
o41	#sin
v497	#t[498]
C499	#cons1[499]
o2	#*
n-0.001
o41	#sin
v498	#t[499]
C500	#cons2[0]
n0
C501	#cons2[1]
n0
C502	#cons2[2]
n0
C503	#cons2[3]
n0
C504	#cons2[4]
n0
C505	#cons2[5]
n0
C506	#cons2[6]
n0
C507	#cons2[7]
n0
C508	#cons2[8]
n0
C509	#cons2[9]
n0
C510	#cons2[10]
n0
C511	#cons2[11]
n0
C512	#cons2[12]
n0
C513	#cons2[13]
n0
C514	#cons2[14]
n0
C515	#cons2[15]
n0
C516	#cons2[16]
n0
C517	#cons2[17]
n0
C518	#cons2[18]
n0
C519	#cons2[19]
n0
C520	#cons2[20]
n0
C521	#cons2[21]
n0
C522	#cons2[22]
n0
C523	#cons2[23]
n0
C524	#cons2[24]
n0
C525	#cons2[25]
n0
C526	#cons2[26]
n0
C527	#cons2[27]
n0
C528	#cons2[28]
n0
C529	#cons2[29]
n0
C530	#cons2[30]
n0
C531	#cons2[31]
n0
C532	#cons2[32]
n0
C533	#cons2[33]
n0
C534	#cons2[34]
n0
C535	#cons2[35]
n0
C536	#cons2[36]
n0
C537	#cons2[37]
n0
C538	#cons2[38]
n0
C539	#cons2[39]
n0
C540	#cons2[40]
n0
C541	#cons2[41]
n0
C542	#cons2[42]
n0
C543	#cons2[43]
n0
C544	#cons2[44]
n0
C545	#cons2[45]
n0
C546	#cons2[46]
n0
C547	#cons2[47]
n0
C548	#cons2[48]
n0
C549	#cons2[49]
n0
C550	#cons2[50]
n0
C551	#cons2[51]
n0
C552	#cons2[52]
n0
C553	#cons2[53]
n0
C554	#cons2[54]
n0
C555	#cons2[55]
n0
C556	#cons2[56]
n0
C557	#cons2[57]
n0
C558	#cons2[58]
n0
C559	#cons2[59]
n0
C560	#cons2[60]
n0
C561	#cons2[61]
n0
C562	#cons2[62]
n0
C563	#cons2[63]
n0
C564	#cons2[64]
n0
C565	#cons2[65]
n0
C566	#cons2[66]
n0
C567	#cons2[67]
n0
C568	#cons2[68]
n0
C569	#cons2[69]
n0
C570	#cons2[70]
n0
C571	#cons2[71]
n0
C572	#cons2[72]
n0
C573	#cons2[73]
n0
C574	#cons2[74]
n0
C575	#cons2[75]
n0
C576	#cons2[76]
n0
C577	#cons2[77]
n0
C578	#cons2[78]
n0
C579	#cons2[79]
n0
C580	#cons2[80]
n0
C581	#cons2[81]
n0
C582	#cons2[82]
n0
C583	#cons2[83]
n0
C584	#cons2[84]
n0
C585	#cons2[85]
n0
C586	#cons2[86]
n0
C587	#cons2[87]
n0
C588	#cons2[88]
n0
C589	#cons2[89]
n0
C590	#cons2[90]
n0
C591	#cons2[91]
n0
C592	#cons2[92]
n0
C593	#cons2[93]
n0
C594	#cons2[94]
n0
C595	#cons2[95]
n0
C596	#cons2[96]
n0
C597	#cons2[97]
n0
C598	#cons2[98]
n0
C599	#cons2[99]
n0
C600	#cons2[100]
n0
C601	#cons2[101]
n0
C602	#cons2[102]
n0
C603	#cons2[103]
n0
C604	#cons2[104]
n0
C605	#cons2[105]
n0
C606	#cons2[106]
n0
C607	#cons2[107]
n0
C608	#cons2[108]
n0
C609	#cons2[109]
n0
C610	#cons2[110]
n0
C611	#cons2[111]
n0
C612	#cons2[112]
n0
C613	#cons2[113]
n0
C614	#cons2[114]
n0
C615	#cons2[115]
n0
C616	#cons2[116]
n0
C617	#cons2[117]
n0
C618	#cons2[118]
n0
C619	#cons2[119]
n0
C620	#cons2[120]
n0
C621	#cons2[121]
n0
C622	#cons2[122]
n0
C623	#cons2[123]
n0
C624	#cons2[124]
n0
C625	#cons2[125]
n0
C626	#cons2[126]
n0
C627	#cons2[127]
n0
C628	#cons2[128]
n0
C629	#cons2[129]
n0
C630	#cons2[130]
n0
C631	#cons2[131]
n0
C632	#cons2[132]
n0
C633	#cons2[133]
n0
C634	#cons2[134]
n0
C635	#cons2[135]
n0
C636	#cons2[136]
n0
C637	#cons2[137]
n0
C638	#cons2[138]
n0
C639	#cons2[139]
n0
C640	#cons2[140]
n0
C641	#cons2[141]
n0
C642	#cons2[142]
n0
C643	#cons2[143]
n0
C644	#cons2[144]
n0
C645	#cons2[145]
n0
C646	#cons2[146]
n0
C647	#cons2[147]
n0
C648	#cons2[148]
n0
C649	#cons2[149]
n0
C650	#cons2[150]
n0
C651	#cons2[151]
n0
C652	#cons2[152]
n0
C653	#cons2[153]
n0
C654	#cons2[154]
n0
C655	#cons2[155]
n0
C656	#cons2[156]
n0
C657	#cons2[157]
n0
C658	#cons2[158]
n0
C659	#cons2[159]
n0
C660	#cons2[160]
n0
C661	#cons2[161]
n0
C662	#cons2[162]
n0
C663	#cons2[163]
n0
C664	#cons2[164]
n0
C665	#cons2[165]
n0
C666	#cons2[166]
n0
C667	#cons2[167]
n0
C668	#cons2[168]
n0
C669	#cons2[169]
n0
C670	#cons2[170]
n0
C671	#cons2[171]
n0
C672	#cons2[172]
n0
C673	#cons2[173]
n0
C674	#cons2[174]
n0
C675	#cons2[175]
n0
C676	#cons2[176]
n0
C677	#cons2[177]
n0
C678	#cons2[178]
n0
C679	#cons2[179]
n0
C680	#cons2[180]
n0
C681	#cons2[181]
n0
C682	#cons2[182]
n0
C683	#cons2[183]
n0
C684	#cons2[184]
n0
C685	#cons2[185]
n0
C686	#cons2[186]
n0
C687	#cons2[187]
n0
C688	#cons2[188]
n0
C689	#cons2[189]
n0
C690	#cons2[190]
n0
C691	#cons2[191]
n0
C692	#cons2[192]
n0
C693	#cons2[193]
n0
C694	#cons2[194]
n0
C695	#cons2[195]
n0
C696	#cons2[196]
n0
C697	#cons2[197]
n0
C698	#cons2[198]
n0
C699	#cons2[199]
n0
C700	#cons2[200]
n0
C701	#cons2[201]
n0
C702	#cons2[202]
n0
C703	#cons2[203]
n0
C704	#cons2[204]
n0
C705	#cons2[205]
n0
C706	#cons2[206]
n0
C707	#cons2[207]
n0
C708	#cons2[208]
n0
C709	#cons2[209]
n0
C710	#cons2[210]
n0
C711	#cons2[211]
n0
C712	#cons2[212]
n0
C713	#cons2[213]
n0
C714	#cons2[214]
n0
C715	#cons2[215]
n0
C716	#cons2[216]
n0
C717	#cons2[217]
n0
C718	#cons2[218]
n0
C719	#cons2[219]
n0
C720	#cons2[220]
n0
C721	#cons2[221]
n0
C722	#cons2[222]
n0
C723	#cons2[223]
n0
C724	#cons2[224]
n0
C725	#cons2[225]
n0
C726	#cons2[226]
n0
C727	#cons2[227]
n0
C728	#cons2[228]
n0
C729	#cons2[229]
n0
C730	#cons2[230]
n0
C731	#cons2[231]
n0
C732	#cons2[232]
n0
C733	#cons2[233]
n0
C734	#cons2[234]
n0
C735	#cons2[235]
n0
C736	#cons2[236]
n0
C737	#cons2[237]
n0
C738	#cons2[238]
n0
C739	#cons2[239]
n0
C740	#cons2[240]
n0
C741	#cons2[241]
n0
C742	#cons2[242]
n0
C743	#cons2[243]
n0
C744	#cons2[244]
n0
C745	#cons2[245]
n0
C746	#cons2[246]
n0
C747	#cons2[247]
n0
C748	#cons2[248]
n0
C749	#cons2[249]
n0
C750	#cons2[250]
n0
C751	#cons2[251]
n0
C752	#cons2[252]
n0
C753	#cons2[253]
n0
C754	#cons2[254]
n0
C755	#cons2[255]
n0
C756	#cons2[256]
n0
C757	#cons2[257]
n0
C758	#cons2[258]
n0
C759	#cons2[259]
n0
C760	#cons2[260]
n0
C761	#cons2[261]
n0
C762	#cons2[262]
n0
C763	#cons2[263]
n0
C764	#cons2[264]
n0
C765	#cons2[265]
n0
C766	#cons2[266]
n0
C767	#cons2[267]
n0
C768	#cons2[268]
n0
C769	#cons2[269]
n0
C770	#cons2[270]
n0
C771	#cons2[271]
n0
C772	#cons2[272]
n0
C773	#cons2[273]
n0
C774	#cons2[274]
n0
C775	#cons2[275]
n0
C776	#cons2[276]
n0
C777	#cons2[277]
n0
C778	#cons2[278]
n0
C779	#cons2[279]
n0
C780	#cons2[280]
n0
C781	#cons2[281]
n0
C782	#cons2[282]
n0
C783	#cons2[283]
n0
C784	#cons2[284]
n0
C785	#cons2[285]
n0
C786	#cons2[286]
n0
C787	#cons2[287]
n0
C788	#cons2[288]
n0
C789	#cons2[289]
n0
C790	#cons2[290]
n0
C791	#cons2[291]
n0
C792	#cons2[292]
n0
C793	#cons2[293]
n0
C794	#cons2[294]
n0
C795	#cons2[295]
n0
C796	#cons2[296]
n0
C797	#cons2[297]
n0
C798	#cons2[298]
n0
C799	#cons2[299]
n0
C800	#cons2[300]
n0
C801	#cons2[301]
n0
C802	#cons2[302]
n0
C803	#cons2[303]
n0
C804	#cons2[304]
n0
C805	#cons2[305]
n0
C806	#cons2[306]
n0
C807	#cons2[307]
n0
C808	#cons2[308]
n0
C809	#cons2[309]
n0
C810	#cons2[310]
n0
C811	#cons2[311]
n0
C812	#cons2[312]
n0
C813	#cons2[313]
n0
C814	#cons2[314]
n0
C815	#cons2[315]
n0
C816	#cons2[316]
n0
C817	#cons2[317]
n0
C818	#cons2[318]
n0
C819	#cons2[319]
n0
C820	#cons2[320]
n0
C821	#cons2[321]
n0
C822	#cons2[322]
n0
C823	#cons2[323]
n0
C824	#cons2[324]
n0
C825	#cons2[325]
n0
C826	#cons2[326]
n0
C827	#cons2[327]
n0
C828	#cons2[328]
n0
C829	#cons2[329]
n0
C830	#cons2[330]
n0
C831	#cons2[331]
n0
C832	#cons2[332]
n0
C833	#cons2[333]
n0
C834	#cons2[334]
n0
C835	#cons2[335]
n0
C836	#cons2[336]
n0
C837	#cons2[337]
n0
C838	#cons2[338]
n0
C839	#cons2[339]
n0
C840	#cons2[340]
n0
C841	#cons2[341]
n0
C842	#cons2[342]
n0
C843	#cons2[343]
n0
C844	#cons2[344]
n0
C845	#cons2[345]
n0
C846	#cons2[346]
n0
C847	#cons2[347]
n0
C848	#cons2[348]
n0
C849	#cons2[349]
n0
C850	#cons2[350]
n0
C851	#cons2[351]
n0
C852	#cons2[352]
n0
C853	#cons2[353]
n0
C854	#cons2[354]
n0
C855	#cons2[355]
n0
C856	#cons2[356]
n0
C857	#cons2[357]
n0
C858	#cons2[358]
n0
C859	#cons2[359]
n0
C860	#cons2[360]
n0
C861	#cons2[361]
n0
C862	#cons2[362]
n0
C863	#cons2[363]
n0
C864	#cons2[364]
n0
C865	#cons2[365]
n0
C866	#cons2[366]
n0
C867	#cons2[367]
n0
C868	#cons2[368]
n0
C869	#cons2[369]
n0
C870	#cons2[370]
n0
C871	#cons2[371]
n0
C872	#cons2[372]
n0
C873	#cons2[373]
n0
C874	#cons2[374]
n0
C875	#cons2[375]
n0
C876	#cons2[376]
n0
C877	#cons2[377]
n0
C878	#cons2[378]
n0
C879	#cons2[379]
n0
C880	#cons2[380]
n0
C881	#cons2[381]
n0
C882	#cons2[382]
n0
C883	#cons2[383]
n0
C884	#cons2[384]
n0
C885	#cons2[385]
n0
C886	#cons2[386]
n0
C887	#cons2[387]
n0
C888	#cons2[388]
n0
C889	#cons2[389]
n0
C890	#cons2[390]
n0
C891	#cons2[391]
n0
C892	#cons2[392]
n0
C893	#cons2[393]
n0
C894	#cons2[394]
n0
C895	#cons2[395]
n0
C896	#cons2[396]
n0
C897	#cons2[397]
n0
C898	#cons2[398]
n0
C899	#cons2[399]
n0
C900	#cons2[400]
n0
C901	#cons2[401]
n0
C902	#cons2[402]
n0
C903	#cons2[403]
n0
C904	#cons2[404]
n0
C905	#cons2[405]
n0
C906	#cons2[406]
n0
C907	#cons2[407]
n0
C908	#cons2[408]
n0
C909	#cons2[409]
n0
C910	#cons2[410]
n0
C911	#cons2[411]
n0
C912	#cons2[412]
n0
C913	#cons2[413]
n0
C914	#cons2[414]
n0
C915	#cons2[415]
n0
C916	#cons2[416]
n0
C917	#cons2[417]
n0
C918	#cons2[418]
n0
C919	#cons2[419]
n0
C920	#cons2[420]
n0
C921	#cons2[421]
n0
C922	#cons2[422]
n0
C923	#cons2[423]
n0
C924	#cons2[424]
n0
C925	#cons2[425]
n0
C926	#cons2[426]
n0
C927	#cons2[427]
n0
C928	#cons2[428]
n0
C929	#cons2[429]
n0
C930	#cons2[430]
n0
C931	#cons2[431]
n0
C932	#cons2[432]
n0
C933	#cons2[433]
n0
C934	#cons2[434]
n0
C935	#cons2[435]
n0
C936	#cons2[436]
n0
C937	#cons2[437]
n0
C938	#cons2[438]
n0
C939	#cons2[439]
n0
C940	#cons2[440]
n0
C941	#cons2[441]
n0
C942	#cons2[442]
n0
C943	#cons2[443]
n0
C944	#cons2[444]
n0
C945	#cons2[445]
n0
C946	#cons2[446]
n0
C947	#cons2[447]
n0
C948	#cons2[448]
n0
C949	#cons2[449]
n0
C950	#cons2[450]
n0
C951	#cons2[451]
n0
C952	#cons2[452]
n0
C953	#cons2[453]
n0
C954	#cons2[454]
n0
C955	#cons2[455]
n0
C956	#cons2[456]
n0
C957	#cons2[457]
n0
C958	#cons2[458]
n0
C959	#cons2[459]
n0
C960	#cons2[460]
n0
C961	#cons2[461]
n0
C962	#cons2[462]
n0
C963	#cons2[463]
n0
C964	#cons2[464]
n0
C965	#cons2[465]
n0
C966	#cons2[466]
n0
C967	#cons2[467]
n0
C968	#cons2[468]
n0
C969	#cons2[469]
n0
C970	#cons2[470]
n0
C971	#cons2[471]
n0
C972	#cons2[472]
n0
C973	#cons2[473]
n0
C974	#cons2[474]
n0
C975	#cons2[475]
n0
C976	#cons2[476]
n0
C977	#cons2[477]
n0
C978	#cons2[478]
n0
C979	#cons2[479]
n0
C980	#cons2[480]
n0
C981	#cons2[481]
n0
C982	#cons2[482]
n0
C983	#cons2[483]
n0
C984	#cons2[484]
n0
C985	#cons2[485]
n0
C986	#cons2[486]
n0
C987	#cons2[487]
n0
C988	#cons2[488]
n0
C989	#cons2[489]
n0
C990	#cons2[490]
n0
C991	#cons2[491]
n0
C992	#cons2[492]
n0
C993	#cons2[493]
n0
C994	#cons2[494]
n0
C995	#cons2[495]
n0
C996	#cons2[496]
n0
C997	#cons2[497]
n0
C998	#cons2[498]
n0
C999	#cons2[499]
n0
O0 0	#f
o0	#+
o54	# sumlist
1000	# (n)
o2	#*
n0.001
o0	#+
o5	#^
v500	#u[1]
n2
o5	#^
v499	#u[0]
n2
o2	#*
n0.35000000000000003
o46	#cos
v0	#t[1]
o2	#*
n0.001
o0	#+
o5	#^
v501	#u[2]
n2
o5	#^
v500	#u[1]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v1	#t[2]
o46	#cos
v0	#t[1]
o2	#*
n0.001
o0	#+
o5	#^
v502	#u[3]
n2
o5	#^
v501	#u[2]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v2	#t[3]
o46	#cos
v1	#t[2]
o2	#*
n0.001
o0	#+
o5	#^
v503	#u[4]
n2
o5	#^
v502	#u[3]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v3	#t[4]
o46	#cos
v2	#t[3]
o2	#*
n0.001
o0	#+
o5	#^
v504	#u[5]
n2
o5	#^
v503	#u[4]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v4	#t[5]
o46	#cos
v3	#t[4]
o2	#*
n0.001
o0	#+
o5	#^
v505	#u[6]
n2
o5	#^
v504	#u[5]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v5	#t[6]
o46	#cos
v4	#t[5]
o2	#*
n0.001
o0	#+
o5	#^
v506	#u[7]
n2
o5	#^
v505	#u[6]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v6	#t[7]
o46	#cos
v5	#t[6]
o2	#*
n0.001
o0	#+
o5	#^
v507	#u[8]
n2
o5	#^
v506	#u[7]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v7	#t[8]
o46	#cos
v6	#t[7]
o2	#*
n0.001
o0	#+
o5	#^
v508	#u[9]
n2
o5	#^
v507	#u[8]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v8	#t[9]
o46	#cos
v7	#t[8]
o2	#*
n0.001
o0	#+
o5	#^
v509	#u[10]
n2
o5	#^
v508	#u[9]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v9	#t[10]
o46	#cos
v8	#t[9]
o2	#*
n0.001
o0	#+
o5	#^
v510	#u[11]
n2
o5	#^
v509	#u[10]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v10	#t[11]
o46	#cos
v9	#t[10]
o2	#*
n0.001
o0	#+
o5	#^
v511	#u[12]
n2
o5	#^
v510	#u[11]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v11	#t[12]
o46	#cos
v10	#t[11]
o2	#*
n0.001
o0	#+
o5	#^
v512	#u[13]
n2
o5	#^
v511	#u[12]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v12	#t[13]
o46	#cos
v11	#t[12]
o2	#*
n0.001
o0	#+
o5	#^
v513	#u[14]
n2
o5	#^
v512	#u[13]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v13	#t[14]
o46	#cos
v12	#t[13]
o2	#*
n0.001
o0	#+
o5	#^
v514	#u[15]
n2
o5	#^
v513	#u[14]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v14	#t[15]
o46	#cos
v13	#t[14]
o2	#*
n0.001
o0	#+
o5	#^
v515	#u[16]
n2
o5	#^
v514	#u[15]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v15	#t[16]
o46	#cos
v14	#t[15]
o2	#*
n0.001
o0	#+
o5	#^
v516	#u[17]
n2
o5	#^
v515	#u[16]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v16	#t[17]
o46	#cos
v15	#t[16]
o2	#*
n0.001
o0	#+
o5	#^
v517	#u[18]
n2
o5	#^
v516	#u[17]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v17	#t[18]
o46	#cos
v16	#t[17]
o2	#*
n0.001
o0	#+
o5	#^
v518	#u[19]
n2
o5	#^
v517	#u[18]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v18	#t[19]
o46	#cos
v17	#t[18]
o2	#*
n0.001
o0	#+
o5	#^
v519	#u[20]
n2
o5	#^
v518	#u[19]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v19	#t[20]
o46	#cos
v18	#t[19]
o2	#*
n0.001
o0	#+
o5	#^
v520	#u[21]
n2
o5	#^
v519	#u[20]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v20	#t[21]
o46	#cos
v19	#t[20]
o2	#*
n0.001
o0	#+
o5	#^
v521	#u[22]
n2
o5	#^
v520	#u[21]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v21	#t[22]
o46	#cos
v20	#t[21]
o2	#*
n0.001
o0	#+
o5	#^
v522	#u[23]
n2
o5	#^
v521	#u[22]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v22	#t[23]
o46	#cos
v21	#t[22]
o2	#*
n0.001
o0	#+
o5	#^
v523	#u[24]
n2
o5	#^
v522	#u[23]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v23	#t[24]
o46	#cos
v22	#t[23]
o2	#*
n0.001
o0	#+
o5	#^
v524	#u[25]
n2
o5	#^
v523	#u[24]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v24	#t[25]
o46	#cos
v23	#t[24]
o2	#*
n0.001
o0	#+
o5	#^
v525	#u[26]
n2
o5	#^
v524	#u[25]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v25	#t[26]
o46	#cos
v24	#t[25]
o2	#*
n0.001
o0	#+
o5	#^
v526	#u[27]
n2
o5	#^
v525	#u[26]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v26	#t[27]
o46	#cos
v25	#t[26]
o2	#*
n0.001
o0	#+
o5	#^
v527	#u[28]
n2
o5	#^
v526	#u[27]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v27	#t[28]
o46	#cos
v26	#t[27]
o2	#*
n0.001
o0	#+
o5	#^
v528	#u[29]
n2
o5	#^
v527	#u[28]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v28	#t[29]
o46	#cos
v27	#t[28]
o2	#*
n0.001
o0	#+
o5	#^
v529	#u[30]
n2
o5	#^
v528	#u[29]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v29	#t[30]
o46	#cos
v28	#t[29]
o2	#*
n0.001
o0	#+
o5	#^
v530	#u[31]
n2
o5	#^
v529	#u[30]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v30	#t[31]
o46	#cos
v29	#t[30]
o2	#*
n0.001
o0	#+
o5	#^
v531	#u[32]
n2
o5	#^
v530	#u[31]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v31	#t[32]
o46	#cos
v30	#t[31]
o2	#*
n0.001
o0	#+
o5	#^
v532	#u[33]
n2
o5	#^
v531	#u[32]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v32	#t[33]
o46	#cos
v31	#t[32]
o2	#*
n0.001
o0	#+
o5	#^
v533	#u[34]
n2
o5	#^
v532	#u[33]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v33	#t[34]
o46	#cos
v32	#t[33]
o2	#*
n0.001
o0	#+
o5	#^
v534	#u[35]
n2
o5	#^
v533	#u[34]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v34	#t[35]
o46	#cos
v33	#t[34]
o2	#*
n0.001
o0	#+
o5	#^
v535	#u[36]
n2
o5	#^
v534	#u[35]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v35	#t[36]
o46	#cos
v34	#t[35]
o2	#*
n0.001
o0	#+
o5	#^
v536	#u[37]
n2
o5	#^
v535	#u[36]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v36	#t[37]
o46	#cos
v35	#t[36]
o2	#*
n0.001
o0	#+
o5	#^
v537	#u[38]
n2
o5	#^
v536	#u[37]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v37	#t[38]
o46	#cos
v36	#t[37]
o2	#*
n0.001
o0	#+
o5	#^
v538	#u[39]
n2
o5	#^
v537	#u[38]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v38	#t[39]
o46	#cos
v37	#t[38]
o2	#*
n0.001
o0	#+
o5	#^
v539	#u[40]
n2
o5	#^
v538	#u[39]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v39	#t[40]
o46	#cos
v38	#t[39]
o2	#*
n0.001
o0	#+
o5	#^
v540	#u[41]
n2
o5	#^
v539	#u[40]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v40	#t[41]
o46	#cos
v39	#t[40]
o2	#*
n0.001
o0	#+
o5	#^
v541	#u[42]
n2
o5	#^
v540	#u[41]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v41	#t[42]
o46	#cos
v40	#t[41]
o2	#*
n0.001
o0	#+
o5	#^
v542	#u[43]
n2
o5	#^
v541	#u[42]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v42	#t[43]
o46	#cos
v41	#t[42]
o2	#*
n0.001
o0	#+
o5	#^
v543	#u[44]
n2
o5	#^
v542	#u[43]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v43	#t[44]
o46	#cos
v42	#t[43]
o2	#*
n0.001
o0	#+
o5	#^
v544	#u[45]
n2
o5	#^
v543	#u[44]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v44	#t[45]
o46	#cos
v43	#t[44]
o2	#*
n0.001
o0	#+
o5	#^
v545	#u[46]
n2
o5	#^
v544	#u[45]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v45	#t[46]
o46	#cos
v44	#t[45]
o2	#*
n0.001
o0	#+
o5	#^
v546	#u[47]
n2
o5	#^
v545	#u[46]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v46	#t[47]
o46	#cos
v45	#t[46]
o2	#*
n0.001
o0	#+
o5	#^
v547	#u[48]
n2
o5	#^
v546	#u[47]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v47	#t[48]
o46	#cos
v46	#t[47]
o2	#*
n0.001
o0	#+
o5	#^
v548	#u[49]
n2
o5	#^
v547	#u[48]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v48	#t[49]
o46	#cos
v47	#t[48]
o2	#*
n0.001
o0	#+
o5	#^
v549	#u[50]
n2
o5	#^
v548	#u[49]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v49	#t[50]
o46	#cos
v48	#t[49]
o2	#*
n0.001
o0	#+
o5	#^
v550	#u[51]
n2
o5	#^
v549	#u[50]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v50	#t[51]
o46	#cos
v49	#t[50]
o2	#*
n0.001
o0	#+
o5	#^
v551	#u[52]
n2
o5	#^
v550	#u[51]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v51	#t[52]
o46	#cos
v50	#t[51]
o2	#*
n0.001
o0	#+
o5	#^
v552	#u[53]
n2
o5	#^
v551	#u[52]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v52	#t[53]
o46	#cos
v51	#t[52]
o2	#*
n0.001
o0	#+
o5	#^
v553	#u[54]
n2
o5	#^
v552	#u[53]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v53	#t[54]
o46	#cos
v52	#t[53]
o2	#*
n0.001
o0	#+
o5	#^
v554	#u[55]
n2
o5	#^
v553	#u[54]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v54	#t[55]
o46	#cos
v53	#t[54]
o2	#*
n0.001
o0	#+
o5	#^
v555	#u[56]
n2
o5	#^
v554	#u[55]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v55	#t[56]
o46	#cos
v54	#t[55]
o2	#*
n0.001
o0	#+
o5	#^
v556	#u[57]
n2
o5	#^
v555	#u[56]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v56	#t[57]
o46	#cos
v55	#t[56]
o2	#*
n0.001
o0	#+
o5	#^
v557	#u[58]
n2
o5	#^
v556	#u[57]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v57	#t[58]
o46	#cos
v56	#t[57]
o2	#*
n0.001
o0	#+
o5	#^
v558	#u[59]
n2
o5	#^
v557	#u[58]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v58	#t[59]
o46	#cos
v57	#t[58]
o2	#*
n0.001
o0	#+
o5	#^
v559	#u[60]
n2
o5	#^
v558	#u[59]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v59	#t[60]
o46	#cos
v58	#t[59]
o2	#*
n0.001
o0	#+
o5	#^
v560	#u[61]
n2
o5	#^
v559	#u[60]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v60	#t[61]
o46	#cos
v59	#t[60]
o2	#*
n0.001
o0	#+
o5	#^
v561	#u[62]
n2
o5	#^
v560	#u[61]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v61	#t[62]
o46	#cos
v60	#t[61]
o2	#*
n0.001
o0	#+
o5	#^
v562	#u[63]
n2
o5	#^
v561	#u[62]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v62	#t[63]
o46	#cos
v61	#t[62]
o2	#*
n0.001
o0	#+
o5	#^
v563	#u[64]
n2
o5	#^
v562	#u[63]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v63	#t[64]
o46	#cos
v62	#t[63]
o2	#*
n0.001
o0	#+
o5	#^
v564	#u[65]
n2
o5	#^
v563	#u[64]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v64	#t[65]
o46	#cos
v63	#t[64]
o2	#*
n0.001
o0	#+
o5	#^
v565	#u[66]
n2
o5	#^
v564	#u[65]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v65	#t[66]
o46	#cos
v64	#t[65]
o2	#*
n0.001
o0	#+
o5	#^
v566	#u[67]
n2
o5	#^
v565	#u[66]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v66	#t[67]
o46	#cos
v65	#t[66]
o2	#*
n0.001
o0	#+
o5	#^
v567	#u[68]
n2
o5	#^
v566	#u[67]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v67	#t[68]
o46	#cos
v66	#t[67]
o2	#*
n0.001
o0	#+
o5	#^
v568	#u[69]
n2
o5	#^
v567	#u[68]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v68	#t[69]
o46	#cos
v67	#t[68]
o2	#*
n0.001
o0	#+
o5	#^
v569	#u[70]
n2
o5	#^
v568	#u[69]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v69	#t[70]
o46	#cos
v68	#t[69]
o2	#*
n0.001
o0	#+
o5	#^
v570	#u[71]
n2
o5	#^
v569	#u[70]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v70	#t[71]
o46	#cos
v69	#t[70]
o2	#*
n0.001
o0	#+
o5	#^
v571	#u[72]
n2
o5	#^
v570	#u[71]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v71	#t[72]
o46	#cos
v70	#t[71]
o2	#*
n0.001
o0	#+
o5	#^
v572	#u[73]
n2
o5	#^
v571	#u[72]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v72	#t[73]
o46	#cos
v71	#t[72]
o2	#*
n0.001
o0	#+
o5	#^
v573	#u[74]
n2
o5	#^
v572	#u[73]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v73	#t[74]
o46	#cos
v72	#t[73]
o2	#*
n0.001
o0	#+
o5	#^
v574	#u[75]
n2
o5	#^
v573	#u[74]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v74	#t[75]
o46	#cos
v73	#t[74]
o2	#*
n0.001
o0	#+
o5	#^
v575	#u[76]
n2
o5	#^
v574	#u[75]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v75	#t[76]
o46	#cos
v74	#t[75]
o2	#*
n0.001
o0	#+
o5	#^
v576	#u[77]
n2
o5	#^
v575	#u[76]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v76	#t[77]
o46	#cos
v75	#t[76]
o2	#*
n0.001
o0	#+
o5	#^
v577	#u[78]
n2
o5	#^
v576	#u[77]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v77	#t[78]
o46	#cos
v76	#t[77]
o2	#*
n0.001
o0	#+
o5	#^
v578	#u[79]
n2
o5	#^
v577	#u[78]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v78	#t[79]
o46	#cos
v77	#t[78]
o2	#*
n0.001
o0	#+
o5	#^
v579	#u[80]
n2
o5	#^
v578	#u[79]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v79	#t[80]
o46	#cos
v78	#t[79]
o2	#*
n0.001
o0	#+
o5	#^
v580	#u[81]
n2
o5	#^
v579	#u[80]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v80	#t[81]
o46	#cos
v79	#t[80]
o2	#*
n0.001
o0	#+
o5	#^
v581	#u[82]
n2
o5	#^
v580	#u[81]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v81	#t[82]
o46	#cos
v80	#t[81]
o2	#*
n0.001
o0	#+
o5	#^
v582	#u[83]
n2
o5	#^
v581	#u[82]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v82	#t[83]
o46	#cos
v81	#t[82]
o2	#*
n0.001
o0	#+
o5	#^
v583	#u[84]
n2
o5	#^
v582	#u[83]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v83	#t[84]
o46	#cos
v82	#t[83]
o2	#*
n0.001
o0	#+
o5	#^
v584	#u[85]
n2
o5	#^
v583	#u[84]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v84	#t[85]
o46	#cos
v83	#t[84]
o2	#*
n0.001
o0	#+
o5	#^
v585	#u[86]
n2
o5	#^
v584	#u[85]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v85	#t[86]
o46	#cos
v84	#t[85]
o2	#*
n0.001
o0	#+
o5	#^
v586	#u[87]
n2
o5	#^
v585	#u[86]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v86	#t[87]
o46	#cos
v85	#t[86]
o2	#*
n0.001
o0	#+
o5	#^
v587	#u[88]
n2
o5	#^
v586	#u[87]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v87	#t[88]
o46	#cos
v86	#t[87]
o2	#*
n0.001
o0	#+
o5	#^
v588	#u[89]
n2
o5	#^
v587	#u[88]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v88	#t[89]
o46	#cos
v87	#t[88]
o2	#*
n0.001
o0	#+
o5	#^
v589	#u[90]
n2
o5	#^
v588	#u[89]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v89	#t[90]
o46	#cos
v88	#t[89]
o2	#*
n0.001
o0	#+
o5	#^
v590	#u[91]
n2
o5	#^
v589	#u[90]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v90	#t[91]
o46	#cos
v89	#t[90]
o2	#*
n0.001
o0	#+
o5	#^
v591	#u[92]
n2
o5	#^
v590	#u[91]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v91	#t[92]
o46	#cos
v90	#t[91]
o2	#*
n0.001
o0	#+
o5	#^
v592	#u[93]
n2
o5	#^
v591	#u[92]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v92	#t[93]
o46	#cos
v91	#t[92]
o2	#*
n0.001
o0	#+
o5	#^
v593	#u[94]
n2
o5	#^
v592	#u[93]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v93	#t[94]
o46	#cos
v92	#t[93]
o2	#*
n0.001
o0	#+
o5	#^
v594	#u[95]
n2
o5	#^
v593	#u[94]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v94	#t[95]
o46	#cos
v93	#t[94]
o2	#*
n0.001
o0	#+
o5	#^
v595	#u[96]
n2
o5	#^
v594	#u[95]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v95	#t[96]
o46	#cos
v94	#t[95]
o2	#*
n0.001
o0	#+
o5	#^
v596	#u[97]
n2
o5	#^
v595	#u[96]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v96	#t[97]
o46	#cos
v95	#t[96]
o2	#*
n0.001
o0	#+
o5	#^
v597	#u[98]
n2
o5	#^
v596	#u[97]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v97	#t[98]
o46	#cos
v96	#t[97]
o2	#*
n0.001
o0	#+
o5	#^
v598	#u[99]
n2
o5	#^
v597	#u[98]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v98	#t[99]
o46	#cos
v97	#t[98]
o2	#*
n0.001
o0	#+
o5	#^
v599	#u[100]
n2
o5	#^
v598	#u[99]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v99	#t[100]
o46	#cos
v98	#t[99]
o2	#*
n0.001
o0	#+
o5	#^
v600	#u[101]
n2
o5	#^
v599	#u[100]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v100	#t[101]
o46	#cos
v99	#t[100]
o2	#*
n0.001
o0	#+
o5	#^
v601	#u[102]
n2
o5	#^
v600	#u[101]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v101	#t[102]
o46	#cos
v100	#t[101]
o2	#*
n0.001
o0	#+
o5	#^
v602	#u[103]
n2
o5	#^
v601	#u[102]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v102	#t[103]
o46	#cos
v101	#t[102]
o2	#*
n0.001
o0	#+
o5	#^
v603	#u[104]
n2
o5	#^
v602	#u[103]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v103	#t[104]
o46	#cos
v102	#t[103]
o2	#*
n0.001
o0	#+
o5	#^
v604	#u[105]
n2
o5	#^
v603	#u[104]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v104	#t[105]
o46	#cos
v103	#t[104]
o2	#*
n0.001
o0	#+
o5	#^
v605	#u[106]
n2
o5	#^
v604	#u[105]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v105	#t[106]
o46	#cos
v104	#t[105]
o2	#*
n0.001
o0	#+
o5	#^
v606	#u[107]
n2
o5	#^
v605	#u[106]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v106	#t[107]
o46	#cos
v105	#t[106]
o2	#*
n0.001
o0	#+
o5	#^
v607	#u[108]
n2
o5	#^
v606	#u[107]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v107	#t[108]
o46	#cos
v106	#t[107]
o2	#*
n0.001
o0	#+
o5	#^
v608	#u[109]
n2
o5	#^
v607	#u[108]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v108	#t[109]
o46	#cos
v107	#t[108]
o2	#*
n0.001
o0	#+
o5	#^
v609	#u[110]
n2
o5	#^
v608	#u[109]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v109	#t[110]
o46	#cos
v108	#t[109]
o2	#*
n0.001
o0	#+
o5	#^
v610	#u[111]
n2
o5	#^
v609	#u[110]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v110	#t[111]
o46	#cos
v109	#t[110]
o2	#*
n0.001
o0	#+
o5	#^
v611	#u[112]
n2
o5	#^
v610	#u[111]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v111	#t[112]
o46	#cos
v110	#t[111]
o2	#*
n0.001
o0	#+
o5	#^
v612	#u[113]
n2
o5	#^
v611	#u[112]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v112	#t[113]
o46	#cos
v111	#t[112]
o2	#*
n0.001
o0	#+
o5	#^
v613	#u[114]
n2
o5	#^
v612	#u[113]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v113	#t[114]
o46	#cos
v112	#t[113]
o2	#*
n0.001
o0	#+
o5	#^
v614	#u[115]
n2
o5	#^
v613	#u[114]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v114	#t[115]
o46	#cos
v113	#t[114]
o2	#*
n0.001
o0	#+
o5	#^
v615	#u[116]
n2
o5	#^
v614	#u[115]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v115	#t[116]
o46	#cos
v114	#t[115]
o2	#*
n0.001
o0	#+
o5	#^
v616	#u[117]
n2
o5	#^
v615	#u[116]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v116	#t[117]
o46	#cos
v115	#t[116]
o2	#*
n0.001
o0	#+
o5	#^
v617	#u[118]
n2
o5	#^
v616	#u[117]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v117	#t[118]
o46	#cos
v116	#t[117]
o2	#*
n0.001
o0	#+
o5	#^
v618	#u[119]
n2
o5	#^
v617	#u[118]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v118	#t[119]
o46	#cos
v117	#t[118]
o2	#*
n0.001
o0	#+
o5	#^
v619	#u[120]
n2
o5	#^
v618	#u[119]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v119	#t[120]
o46	#cos
v118	#t[119]
o2	#*
n0.001
o0	#+
o5	#^
v620	#u[121]
n2
o5	#^
v619	#u[120]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v120	#t[121]
o46	#cos
v119	#t[120]
o2	#*
n0.001
o0	#+
o5	#^
v621	#u[122]
n2
o5	#^
v620	#u[121]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v121	#t[122]
o46	#cos
v120	#t[121]
o2	#*
n0.001
o0	#+
o5	#^
v622	#u[123]
n2
o5	#^
v621	#u[122]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v122	#t[123]
o46	#cos
v121	#t[122]
o2	#*
n0.001
o0	#+
o5	#^
v623	#u[124]
n2
o5	#^
v622	#u[123]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v123	#t[124]
o46	#cos
v122	#t[123]
o2	#*
n0.001
o0	#+
o5	#^
v624	#u[125]
n2
o5	#^
v623	#u[124]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v124	#t[125]
o46	#cos
v123	#t[124]
o2	#*
n0.001
o0	#+
o5	#^
v625	#u[126]
n2
o5	#^
v624	#u[125]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v125	#t[126]
o46	#cos
v124	#t[125]
o2	#*
n0.001
o0	#+
o5	#^
v626	#u[127]
n2
o5	#^
v625	#u[126]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v126	#t[127]
o46	#cos
v125	#t[126]
o2	#*
n0.001
o0	#+
o5	#^
v627	#u[128]
n2
o5	#^
v626	#u[127]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v127	#t[128]
o46	#cos
v126	#t[127]
o2	#*
n0.001
o0	#+
o5	#^
v628	#u[129]
n2
o5	#^
v627	#u[128]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v128	#t[129]
o46	#cos
v127	#t[128]
o2	#*
n0.001
o0	#+
o5	#^
v629	#u[130]
n2
o5	#^
v628	#u[129]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v129	#t[130]
o46	#cos
v128	#t[129]
o2	#*
n0.001
o0	#+
o5	#^
v630	#u[131]
n2
o5	#^
v629	#u[130]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v130	#t[131]
o46	#cos
v129	#t[130]
o2	#*
n0.001
o0	#+
o5	#^
v631	#u[132]
n2
o5	#^
v630	#u[131]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v131	#t[132]
o46	#cos
v130	#t[131]
o2	#*
n0.001
o0	#+
o5	#^
v632	#u[133]
n2
o5	#^
v631	#u[132]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v132	#t[133]
o46	#cos
v131	#t[132]
o2	#*
n0.001
o0	#+
o5	#^
v633	#u[134]
n2
o5	#^
v632	#u[133]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v133	#t[134]
o46	#cos
v132	#t[133]
o2	#*
n0.001
o0	#+
o5	#^
v634	#u[135]
n2
o5	#^
v633	#u[134]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v134	#t[135]
o46	#cos
v133	#t[134]
o2	#*
n0.001
o0	#+
o5	#^
v635	#u[136]
n2
o5	#^
v634	#u[135]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v135	#t[136]
o46	#cos
v134	#t[135]
o2	#*
n0.001
o0	#+
o5	#^
v636	#u[137]
n2
o5	#^
v635	#u[136]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v136	#t[137]
o46	#cos
v135	#t[136]
o2	#*
n0.001
o0	#+
o5	#^
v637	#u[138]
n2
o5	#^
v636	#u[137]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v137	#t[138]
o46	#cos
v136	#t[137]
o2	#*
n0.001
o0	#+
o5	#^
v638	#u[139]
n2
o5	#^
v637	#u[138]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v138	#t[139]
o46	#cos
v137	#t[138]
o2	#*
n0.001
o0	#+
o5	#^
v639	#u[140]
n2
o5	#^
v638	#u[139]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v139	#t[140]
o46	#cos
v138	#t[139]
o2	#*
n0.001
o0	#+
o5	#^
v640	#u[141]
n2
o5	#^
v639	#u[140]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v140	#t[141]
o46	#cos
v139	#t[140]
o2	#*
n0.001
o0	#+
o5	#^
v641	#u[142]
n2
o5	#^
v640	#u[141]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v141	#t[142]
o46	#cos
v140	#t[141]
o2	#*
n0.001
o0	#+
o5	#^
v642	#u[143]
n2
o5	#^
v641	#u[142]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v142	#t[143]
o46	#cos
v141	#t[142]
o2	#*
n0.001
o0	#+
o5	#^
v643	#u[144]
n2
o5	#^
v642	#u[143]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v143	#t[144]
o46	#cos
v142	#t[143]
o2	#*
n0.001
o0	#+
o5	#^
v644	#u[145]
n2
o5	#^
v643	#u[144]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v144	#t[145]
o46	#cos
v143	#t[144]
o2	#*
n0.001
o0	#+
o5	#^
v645	#u[146]
n2
o5	#^
v644	#u[145]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v145	#t[146]
o46	#cos
v144	#t[145]
o2	#*
n0.001
o0	#+
o5	#^
v646	#u[147]
n2
o5	#^
v645	#u[146]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v146	#t[147]
o46	#cos
v145	#t[146]
o2	#*
n0.001
o0	#+
o5	#^
v647	#u[148]
n2
o5	#^
v646	#u[147]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v147	#t[148]
o46	#cos
v146	#t[147]
o2	#*
n0.001
o0	#+
o5	#^
v648	#u[149]
n2
o5	#^
v647	#u[148]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v148	#t[149]
o46	#cos
v147	#t[148]
o2	#*
n0.001
o0	#+
o5	#^
v649	#u[150]
n2
o5	#^
v648	#u[149]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v149	#t[150]
o46	#cos
v148	#t[149]
o2	#*
n0.001
o0	#+
o5	#^
v650	#u[151]
n2
o5	#^
v649	#u[150]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v150	#t[151]
o46	#cos
v149	#t[150]
o2	#*
n0.001
o0	#+
o5	#^
v651	#u[152]
n2
o5	#^
v650	#u[151]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v151	#t[152]
o46	#cos
v150	#t[151]
o2	#*
n0.001
o0	#+
o5	#^
v652	#u[153]
n2
o5	#^
v651	#u[152]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v152	#t[153]
o46	#cos
v151	#t[152]
o2	#*
n0.001
o0	#+
o5	#^
v653	#u[154]
n2
o5	#^
v652	#u[153]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v153	#t[154]
o46	#cos
v152	#t[153]
o2	#*
n0.001
o0	#+
o5	#^
v654	#u[155]
n2
o5	#^
v653	#u[154]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v154	#t[155]
o46	#cos
v153	#t[154]
o2	#*
n0.001
o0	#+
o5	#^
v655	#u[156]
n2
o5	#^
v654	#u[155]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v155	#t[156]
o46	#cos
v154	#t[155]
o2	#*
n0.001
o0	#+
o5	#^
v656	#u[157]
n2
o5	#^
v655	#u[156]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v156	#t[157]
o46	#cos
v155	#t[156]
o2	#*
n0.001
o0	#+
o5	#^
v657	#u[158]
n2
o5	#^
v656	#u[157]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v157	#t[158]
o46	#cos
v156	#t[157]
o2	#*
n0.001
o0	#+
o5	#^
v658	#u[159]
n2
o5	#^
v657	#u[158]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v158	#t[159]
o46	#cos
v157	#t[158]
o2	#*
n0.001
o0	#+
o5	#^
v659	#u[160]
n2
o5	#^
v658	#u[159]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v159	#t[160]
o46	#cos
v158	#t[159]
o2	#*
n0.001
o0	#+
o5	#^
v660	#u[161]
n2
o5	#^
v659	#u[160]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v160	#t[161]
o46	#cos
v159	#t[160]
o2	#*
n0.001
o0	#+
o5	#^
v661	#u[162]
n2
o5	#^
v660	#u[161]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v161	#t[162]
o46	#cos
v160	#t[161]
o2	#*
n0.001
o0	#+
o5	#^
v662	#u[163]
n2
o5	#^
v661	#u[162]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v162	#t[163]
o46	#cos
v161	#t[162]
o2	#*
n0.001
o0	#+
o5	#^
v663	#u[164]
n2
o5	#^
v662	#u[163]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v163	#t[164]
o46	#cos
v162	#t[163]
o2	#*
n0.001
o0	#+
o5	#^
v664	#u[165]
n2
o5	#^
v663	#u[164]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v164	#t[165]
o46	#cos
v163	#t[164]
o2	#*
n0.001
o0	#+
o5	#^
v665	#u[166]
n2
o5	#^
v664	#u[165]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v165	#t[166]
o46	#cos
v164	#t[165]
o2	#*
n0.001
o0	#+
o5	#^
v666	#u[167]
n2
o5	#^
v665	#u[166]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v166	#t[167]
o46	#cos
v165	#t[166]
o2	#*
n0.001
o0	#+
o5	#^
v667	#u[168]
n2
o5	#^
v666	#u[167]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v167	#t[168]
o46	#cos
v166	#t[167]
o2	#*
n0.001
o0	#+
o5	#^
v668	#u[169]
n2
o5	#^
v667	#u[168]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v168	#t[169]
o46	#cos
v167	#t[168]
o2	#*
n0.001
o0	#+
o5	#^
v669	#u[170]
n2
o5	#^
v668	#u[169]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v169	#t[170]
o46	#cos
v168	#t[169]
o2	#*
n0.001
o0	#+
o5	#^
v670	#u[171]
n2
o5	#^
v669	#u[170]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v170	#t[171]
o46	#cos
v169	#t[170]
o2	#*
n0.001
o0	#+
o5	#^
v671	#u[172]
n2
o5	#^
v670	#u[171]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v171	#t[172]
o46	#cos
v170	#t[171]
o2	#*
n0.001
o0	#+
o5	#^
v672	#u[173]
n2
o5	#^
v671	#u[172]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v172	#t[173]
o46	#cos
v171	#t[172]
o2	#*
n0.001
o0	#+
o5	#^
v673	#u[174]
n2
o5	#^
v672	#u[173]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v173	#t[174]
o46	#cos
v172	#t[173]
o2	#*
n0.001
o0	#+
o5	#^
v674	#u[175]
n2
o5	#^
v673	#u[174]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v174	#t[175]
o46	#cos
v173	#t[174]
o2	#*
n0.001
o0	#+
o5	#^
v675	#u[176]
n2
o5	#^
v674	#u[175]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v175	#t[176]
o46	#cos
v174	#t[175]
o2	#*
n0.001
o0	#+
o5	#^
v676	#u[177]
n2
o5	#^
v675	#u[176]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v176	#t[177]
o46	#cos
v175	#t[176]
o2	#*
n0.001
o0	#+
o5	#^
v677	#u[178]
n2
o5	#^
v676	#u[177]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v177	#t[178]
o46	#cos
v176	#t[177]
o2	#*
n0.001
o0	#+
o5	#^
v678	#u[179]
n2
o5	#^
v677	#u[178]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v178	#t[179]
o46	#cos
v177	#t[178]
o2	#*
n0.001
o0	#+
o5	#^
v679	#u[180]
n2
o5	#^
v678	#u[179]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v179	#t[180]
o46	#cos
v178	#t[179]
o2	#*
n0.001
o0	#+
o5	#^
v680	#u[181]
n2
o5	#^
v679	#u[180]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v180	#t[181]
o46	#cos
v179	#t[180]
o2	#*
n0.001
o0	#+
o5	#^
v681	#u[182]
n2
o5	#^
v680	#u[181]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v181	#t[182]
o46	#cos
v180	#t[181]
o2	#*
n0.001
o0	#+
o5	#^
v682	#u[183]
n2
o5	#^
v681	#u[182]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v182	#t[183]
o46	#cos
v181	#t[182]
o2	#*
n0.001
o0	#+
o5	#^
v683	#u[184]
n2
o5	#^
v682	#u[183]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v183	#t[184]
o46	#cos
v182	#t[183]
o2	#*
n0.001
o0	#+
o5	#^
v684	#u[185]
n2
o5	#^
v683	#u[184]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v184	#t[185]
o46	#cos
v183	#t[184]
o2	#*
n0.001
o0	#+
o5	#^
v685	#u[186]
n2
o5	#^
v684	#u[185]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v185	#t[186]
o46	#cos
v184	#t[185]
o2	#*
n0.001
o0	#+
o5	#^
v686	#u[187]
n2
o5	#^
v685	#u[186]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v186	#t[187]
o46	#cos
v185	#t[186]
o2	#*
n0.001
o0	#+
o5	#^
v687	#u[188]
n2
o5	#^
v686	#u[187]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v187	#t[188]
o46	#cos
v186	#t[187]
o2	#*
n0.001
o0	#+
o5	#^
v688	#u[189]
n2
o5	#^
v687	#u[188]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v188	#t[189]
o46	#cos
v187	#t[188]
o2	#*
n0.001
o0	#+
o5	#^
v689	#u[190]
n2
o5	#^
v688	#u[189]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v189	#t[190]
o46	#cos
v188	#t[189]
o2	#*
n0.001
o0	#+
o5	#^
v690	#u[191]
n2
o5	#^
v689	#u[190]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v190	#t[191]
o46	#cos
v189	#t[190]
o2	#*
n0.001
o0	#+
o5	#^
v691	#u[192]
n2
o5	#^
v690	#u[191]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v191	#t[192]
o46	#cos
v190	#t[191]
o2	#*
n0.001
o0	#+
o5	#^
v692	#u[193]
n2
o5	#^
v691	#u[192]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v192	#t[193]
o46	#cos
v191	#t[192]
o2	#*
n0.001
o0	#+
o5	#^
v693	#u[194]
n2
o5	#^
v692	#u[193]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v193	#t[194]
o46	#cos
v192	#t[193]
o2	#*
n0.001
o0	#+
o5	#^
v694	#u[195]
n2
o5	#^
v693	#u[194]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v194	#t[195]
o46	#cos
v193	#t[194]
o2	#*
n0.001
o0	#+
o5	#^
v695	#u[196]
n2
o5	#^
v694	#u[195]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v195	#t[196]
o46	#cos
v194	#t[195]
o2	#*
n0.001
o0	#+
o5	#^
v696	#u[197]
n2
o5	#^
v695	#u[196]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v196	#t[197]
o46	#cos
v195	#t[196]
o2	#*
n0.001
o0	#+
o5	#^
v697	#u[198]
n2
o5	#^
v696	#u[197]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v197	#t[198]
o46	#cos
v196	#t[197]
o2	#*
n0.001
o0	#+
o5	#^
v698	#u[199]
n2
o5	#^
v697	#u[198]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v198	#t[199]
o46	#cos
v197	#t[198]
o2	#*
n0.001
o0	#+
o5	#^
v699	#u[200]
n2
o5	#^
v698	#u[199]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v199	#t[200]
o46	#cos
v198	#t[199]
o2	#*
n0.001
o0	#+
o5	#^
v700	#u[201]
n2
o5	#^
v699	#u[200]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v200	#t[201]
o46	#cos
v199	#t[200]
o2	#*
n0.001
o0	#+
o5	#^
v701	#u[202]
n2
o5	#^
v700	#u[201]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v201	#t[202]
o46	#cos
v200	#t[201]
o2	#*
n0.001
o0	#+
o5	#^
v702	#u[203]
n2
o5	#^
v701	#u[202]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v202	#t[203]
o46	#cos
v201	#t[202]
o2	#*
n0.001
o0	#+
o5	#^
v703	#u[204]
n2
o5	#^
v702	#u[203]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v203	#t[204]
o46	#cos
v202	#t[203]
o2	#*
n0.001
o0	#+
o5	#^
v704	#u[205]
n2
o5	#^
v703	#u[204]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v204	#t[205]
o46	#cos
v203	#t[204]
o2	#*
n0.001
o0	#+
o5	#^
v705	#u[206]
n2
o5	#^
v704	#u[205]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v205	#t[206]
o46	#cos
v204	#t[205]
o2	#*
n0.001
o0	#+
o5	#^
v706	#u[207]
n2
o5	#^
v705	#u[206]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v206	#t[207]
o46	#cos
v205	#t[206]
o2	#*
n0.001
o0	#+
o5	#^
v707	#u[208]
n2
o5	#^
v706	#u[207]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v207	#t[208]
o46	#cos
v206	#t[207]
o2	#*
n0.001
o0	#+
o5	#^
v708	#u[209]
n2
o5	#^
v707	#u[208]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v208	#t[209]
o46	#cos
v207	#t[208]
o2	#*
n0.001
o0	#+
o5	#^
v709	#u[210]
n2
o5	#^
v708	#u[209]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v209	#t[210]
o46	#cos
v208	#t[209]
o2	#*
n0.001
o0	#+
o5	#^
v710	#u[211]
n2
o5	#^
v709	#u[210]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v210	#t[211]
o46	#cos
v209	#t[210]
o2	#*
n0.001
o0	#+
o5	#^
v711	#u[212]
n2
o5	#^
v710	#u[211]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v211	#t[212]
o46	#cos
v210	#t[211]
o2	#*
n0.001
o0	#+
o5	#^
v712	#u[213]
n2
o5	#^
v711	#u[212]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v212	#t[213]
o46	#cos
v211	#t[212]
o2	#*
n0.001
o0	#+
o5	#^
v713	#u[214]
n2
o5	#^
v712	#u[213]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v213	#t[214]
o46	#cos
v212	#t[213]
o2	#*
n0.001
o0	#+
o5	#^
v714	#u[215]
n2
o5	#^
v713	#u[214]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v214	#t[215]
o46	#cos
v213	#t[214]
o2	#*
n0.001
o0	#+
o5	#^
v715	#u[216]
n2
o5	#^
v714	#u[215]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v215	#t[216]
o46	#cos
v214	#t[215]
o2	#*
n0.001
o0	#+
o5	#^
v716	#u[217]
n2
o5	#^
v715	#u[216]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v216	#t[217]
o46	#cos
v215	#t[216]
o2	#*
n0.001
o0	#+
o5	#^
v717	#u[218]
n2
o5	#^
v716	#u[217]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v217	#t[218]
o46	#cos
v216	#t[217]
o2	#*
n0.001
o0	#+
o5	#^
v718	#u[219]
n2
o5	#^
v717	#u[218]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v218	#t[219]
o46	#cos
v217	#t[218]
o2	#*
n0.001
o0	#+
o5	#^
v719	#u[220]
n2
o5	#^
v718	#u[219]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v219	#t[220]
o46	#cos
v218	#t[219]
o2	#*
n0.001
o0	#+
o5	#^
v720	#u[221]
n2
o5	#^
v719	#u[220]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v220	#t[221]
o46	#cos
v219	#t[220]
o2	#*
n0.001
o0	#+
o5	#^
v721	#u[222]
n2
o5	#^
v720	#u[221]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v221	#t[222]
o46	#cos
v220	#t[221]
o2	#*
n0.001
o0	#+
o5	#^
v722	#u[223]
n2
o5	#^
v721	#u[222]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v222	#t[223]
o46	#cos
v221	#t[222]
o2	#*
n0.001
o0	#+
o5	#^
v723	#u[224]
n2
o5	#^
v722	#u[223]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v223	#t[224]
o46	#cos
v222	#t[223]
o2	#*
n0.001
o0	#+
o5	#^
v724	#u[225]
n2
o5	#^
v723	#u[224]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v224	#t[225]
o46	#cos
v223	#t[224]
o2	#*
n0.001
o0	#+
o5	#^
v725	#u[226]
n2
o5	#^
v724	#u[225]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v225	#t[226]
o46	#cos
v224	#t[225]
o2	#*
n0.001
o0	#+
o5	#^
v726	#u[227]
n2
o5	#^
v725	#u[226]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v226	#t[227]
o46	#cos
v225	#t[226]
o2	#*
n0.001
o0	#+
o5	#^
v727	#u[228]
n2
o5	#^
v726	#u[227]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v227	#t[228]
o46	#cos
v226	#t[227]
o2	#*
n0.001
o0	#+
o5	#^
v728	#u[229]
n2
o5	#^
v727	#u[228]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v228	#t[229]
o46	#cos
v227	#t[228]
o2	#*
n0.001
o0	#+
o5	#^
v729	#u[230]
n2
o5	#^
v728	#u[229]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v229	#t[230]
o46	#cos
v228	#t[229]
o2	#*
n0.001
o0	#+
o5	#^
v730	#u[231]
n2
o5	#^
v729	#u[230]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v230	#t[231]
o46	#cos
v229	#t[230]
o2	#*
n0.001
o0	#+
o5	#^
v731	#u[232]
n2
o5	#^
v730	#u[231]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v231	#t[232]
o46	#cos
v230	#t[231]
o2	#*
n0.001
o0	#+
o5	#^
v732	#u[233]
n2
o5	#^
v731	#u[232]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v232	#t[233]
o46	#cos
v231	#t[232]
o2	#*
n0.001
o0	#+
o5	#^
v733	#u[234]
n2
o5	#^
v732	#u[233]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v233	#t[234]
o46	#cos
v232	#t[233]
o2	#*
n0.001
o0	#+
o5	#^
v734	#u[235]
n2
o5	#^
v733	#u[234]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v234	#t[235]
o46	#cos
v233	#t[234]
o2	#*
n0.001
o0	#+
o5	#^
v735	#u[236]
n2
o5	#^
v734	#u[235]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v235	#t[236]
o46	#cos
v234	#t[235]
o2	#*
n0.001
o0	#+
o5	#^
v736	#u[237]
n2
o5	#^
v735	#u[236]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v236	#t[237]
o46	#cos
v235	#t[236]
o2	#*
n0.001
o0	#+
o5	#^
v737	#u[238]
n2
o5	#^
v736	#u[237]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v237	#t[238]
o46	#cos
v236	#t[237]
o2	#*
n0.001
o0	#+
o5	#^
v738	#u[239]
n2
o5	#^
v737	#u[238]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v238	#t[239]
o46	#cos
v237	#t[238]
o2	#*
n0.001
o0	#+
o5	#^
v739	#u[240]
n2
o5	#^
v738	#u[239]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v239	#t[240]
o46	#cos
v238	#t[239]
o2	#*
n0.001
o0	#+
o5	#^
v740	#u[241]
n2
o5	#^
v739	#u[240]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v240	#t[241]
o46	#cos
v239	#t[240]
o2	#*
n0.001
o0	#+
o5	#^
v741	#u[242]
n2
o5	#^
v740	#u[241]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v241	#t[242]
o46	#cos
v240	#t[241]
o2	#*
n0.001
o0	#+
o5	#^
v742	#u[243]
n2
o5	#^
v741	#u[242]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v242	#t[243]
o46	#cos
v241	#t[242]
o2	#*
n0.001
o0	#+
o5	#^
v743	#u[244]
n2
o5	#^
v742	#u[243]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v243	#t[244]
o46	#cos
v242	#t[243]
o2	#*
n0.001
o0	#+
o5	#^
v744	#u[245]
n2
o5	#^
v743	#u[244]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v244	#t[245]
o46	#cos
v243	#t[244]
o2	#*
n0.001
o0	#+
o5	#^
v745	#u[246]
n2
o5	#^
v744	#u[245]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v245	#t[246]
o46	#cos
v244	#t[245]
o2	#*
n0.001
o0	#+
o5	#^
v746	#u[247]
n2
o5	#^
v745	#u[246]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v246	#t[247]
o46	#cos
v245	#t[246]
o2	#*
n0.001
o0	#+
o5	#^
v747	#u[248]
n2
o5	#^
v746	#u[247]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v247	#t[248]
o46	#cos
v246	#t[247]
o2	#*
n0.001
o0	#+
o5	#^
v748	#u[249]
n2
o5	#^
v747	#u[248]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v248	#t[249]
o46	#cos
v247	#t[248]
o2	#*
n0.001
o0	#+
o5	#^
v749	#u[250]
n2
o5	#^
v748	#u[249]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v249	#t[250]
o46	#cos
v248	#t[249]
o2	#*
n0.001
o0	#+
o5	#^
v750	#u[251]
n2
o5	#^
v749	#u[250]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v250	#t[251]
o46	#cos
v249	#t[250]
o2	#*
n0.001
o0	#+
o5	#^
v751	#u[252]
n2
o5	#^
v750	#u[251]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v251	#t[252]
o46	#cos
v250	#t[251]
o2	#*
n0.001
o0	#+
o5	#^
v752	#u[253]
n2
o5	#^
v751	#u[252]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v252	#t[253]
o46	#cos
v251	#t[252]
o2	#*
n0.001
o0	#+
o5	#^
v753	#u[254]
n2
o5	#^
v752	#u[253]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v253	#t[254]
o46	#cos
v252	#t[253]
o2	#*
n0.001
o0	#+
o5	#^
v754	#u[255]
n2
o5	#^
v753	#u[254]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v254	#t[255]
o46	#cos
v253	#t[254]
o2	#*
n0.001
o0	#+
o5	#^
v755	#u[256]
n2
o5	#^
v754	#u[255]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v255	#t[256]
o46	#cos
v254	#t[255]
o2	#*
n0.001
o0	#+
o5	#^
v756	#u[257]
n2
o5	#^
v755	#u[256]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v256	#t[257]
o46	#cos
v255	#t[256]
o2	#*
n0.001
o0	#+
o5	#^
v757	#u[258]
n2
o5	#^
v756	#u[257]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v257	#t[258]
o46	#cos
v256	#t[257]
o2	#*
n0.001
o0	#+
o5	#^
v758	#u[259]
n2
o5	#^
v757	#u[258]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v258	#t[259]
o46	#cos
v257	#t[258]
o2	#*
n0.001
o0	#+
o5	#^
v759	#u[260]
n2
o5	#^
v758	#u[259]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v259	#t[260]
o46	#cos
v258	#t[259]
o2	#*
n0.001
o0	#+
o5	#^
v760	#u[261]
n2
o5	#^
v759	#u[260]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v260	#t[261]
o46	#cos
v259	#t[260]
o2	#*
n0.001
o0	#+
o5	#^
v761	#u[262]
n2
o5	#^
v760	#u[261]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v261	#t[262]
o46	#cos
v260	#t[261]
o2	#*
n0.001
o0	#+
o5	#^
v762	#u[263]
n2
o5	#^
v761	#u[262]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v262	#t[263]
o46	#cos
v261	#t[262]
o2	#*
n0.001
o0	#+
o5	#^
v763	#u[264]
n2
o5	#^
v762	#u[263]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v263	#t[264]
o46	#cos
v262	#t[263]
o2	#*
n0.001
o0	#+
o5	#^
v764	#u[265]
n2
o5	#^
v763	#u[264]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v264	#t[265]
o46	#cos
v263	#t[264]
o2	#*
n0.001
o0	#+
o5	#^
v765	#u[266]
n2
o5	#^
v764	#u[265]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v265	#t[266]
o46	#cos
v264	#t[265]
o2	#*
n0.001
o0	#+
o5	#^
v766	#u[267]
n2
o5	#^
v765	#u[266]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v266	#t[267]
o46	#cos
v265	#t[266]
o2	#*
n0.001
o0	#+
o5	#^
v767	#u[268]
n2
o5	#^
v766	#u[267]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v267	#t[268]
o46	#cos
v266	#t[267]
o2	#*
n0.001
o0	#+
o5	#^
v768	#u[269]
n2
o5	#^
v767	#u[268]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v268	#t[269]
o46	#cos
v267	#t[268]
o2	#*
n0.001
o0	#+
o5	#^
v769	#u[270]
n2
o5	#^
v768	#u[269]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v269	#t[270]
o46	#cos
v268	#t[269]
o2	#*
n0.001
o0	#+
o5	#^
v770	#u[271]
n2
o5	#^
v769	#u[270]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v270	#t[271]
o46	#cos
v269	#t[270]
o2	#*
n0.001
o0	#+
o5	#^
v771	#u[272]
n2
o5	#^
v770	#u[271]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v271	#t[272]
o46	#cos
v270	#t[271]
o2	#*
n0.001
o0	#+
o5	#^
v772	#u[273]
n2
o5	#^
v771	#u[272]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v272	#t[273]
o46	#cos
v271	#t[272]
o2	#*
n0.001
o0	#+
o5	#^
v773	#u[274]
n2
o5	#^
v772	#u[273]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v273	#t[274]
o46	#cos
v272	#t[273]
o2	#*
n0.001
o0	#+
o5	#^
v774	#u[275]
n2
o5	#^
v773	#u[274]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v274	#t[275]
o46	#cos
v273	#t[274]
o2	#*
n0.001
o0	#+
o5	#^
v775	#u[276]
n2
o5	#^
v774	#u[275]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v275	#t[276]
o46	#cos
v274	#t[275]
o2	#*
n0.001
o0	#+
o5	#^
v776	#u[277]
n2
o5	#^
v775	#u[276]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v276	#t[277]
o46	#cos
v275	#t[276]
o2	#*
n0.001
o0	#+
o5	#^
v777	#u[278]
n2
o5	#^
v776	#u[277]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v277	#t[278]
o46	#cos
v276	#t[277]
o2	#*
n0.001
o0	#+
o5	#^
v778	#u[279]
n2
o5	#^
v777	#u[278]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v278	#t[279]
o46	#cos
v277	#t[278]
o2	#*
n0.001
o0	#+
o5	#^
v779	#u[280]
n2
o5	#^
v778	#u[279]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v279	#t[280]
o46	#cos
v278	#t[279]
o2	#*
n0.001
o0	#+
o5	#^
v780	#u[281]
n2
o5	#^
v779	#u[280]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v280	#t[281]
o46	#cos
v279	#t[280]
o2	#*
n0.001
o0	#+
o5	#^
v781	#u[282]
n2
o5	#^
v780	#u[281]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v281	#t[282]
o46	#cos
v280	#t[281]
o2	#*
n0.001
o0	#+
o5	#^
v782	#u[283]
n2
o5	#^
v781	#u[282]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v282	#t[283]
o46	#cos
v281	#t[282]
o2	#*
n0.001
o0	#+
o5	#^
v783	#u[284]
n2
o5	#^
v782	#u[283]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v283	#t[284]
o46	#cos
v282	#t[283]
o2	#*
n0.001
o0	#+
o5	#^
v784	#u[285]
n2
o5	#^
v783	#u[284]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v284	#t[285]
o46	#cos
v283	#t[284]
o2	#*
n0.001
o0	#+
o5	#^
v785	#u[286]
n2
o5	#^
v784	#u[285]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v285	#t[286]
o46	#cos
v284	#t[285]
o2	#*
n0.001
o0	#+
o5	#^
v786	#u[287]
n2
o5	#^
v785	#u[286]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v286	#t[287]
o46	#cos
v285	#t[286]
o2	#*
n0.001
o0	#+
o5	#^
v787	#u[288]
n2
o5	#^
v786	#u[287]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v287	#t[288]
o46	#cos
v286	#t[287]
o2	#*
n0.001
o0	#+
o5	#^
v788	#u[289]
n2
o5	#^
v787	#u[288]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v288	#t[289]
o46	#cos
v287	#t[288]
o2	#*
n0.001
o0	#+
o5	#^
v789	#u[290]
n2
o5	#^
v788	#u[289]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v289	#t[290]
o46	#cos
v288	#t[289]
o2	#*
n0.001
o0	#+
o5	#^
v790	#u[291]
n2
o5	#^
v789	#u[290]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v290	#t[291]
o46	#cos
v289	#t[290]
o2	#*
n0.001
o0	#+
o5	#^
v791	#u[292]
n2
o5	#^
v790	#u[291]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v291	#t[292]
o46	#cos
v290	#t[291]
o2	#*
n0.001
o0	#+
o5	#^
v792	#u[293]
n2
o5	#^
v791	#u[292]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v292	#t[293]
o46	#cos
v291	#t[292]
o2	#*
n0.001
o0	#+
o5	#^
v793	#u[294]
n2
o5	#^
v792	#u[293]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v293	#t[294]
o46	#cos
v292	#t[293]
o2	#*
n0.001
o0	#+
o5	#^
v794	#u[295]
n2
o5	#^
v793	#u[294]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v294	#t[295]
o46	#cos
v293	#t[294]
o2	#*
n0.001
o0	#+
o5	#^
v795	#u[296]
n2
o5	#^
v794	#u[295]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v295	#t[296]
o46	#cos
v294	#t[295]
o2	#*
n0.001
o0	#+
o5	#^
v796	#u[297]
n2
o5	#^
v795	#u[296]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v296	#t[297]
o46	#cos
v295	#t[296]
o2	#*
n0.001
o0	#+
o5	#^
v797	#u[298]
n2
o5	#^
v796	#u[297]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v297	#t[298]
o46	#cos
v296	#t[297]
o2	#*
n0.001
o0	#+
o5	#^
v798	#u[299]
n2
o5	#^
v797	#u[298]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v298	#t[299]
o46	#cos
v297	#t[298]
o2	#*
n0.001
o0	#+
o5	#^
v799	#u[300]
n2
o5	#^
v798	#u[299]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v299	#t[300]
o46	#cos
v298	#t[299]
o2	#*
n0.001
o0	#+
o5	#^
v800	#u[301]
n2
o5	#^
v799	#u[300]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v300	#t[301]
o46	#cos
v299	#t[300]
o2	#*
n0.001
o0	#+
o5	#^
v801	#u[302]
n2
o5	#^
v800	#u[301]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v301	#t[302]
o46	#cos
v300	#t[301]
o2	#*
n0.001
o0	#+
o5	#^
v802	#u[303]
n2
o5	#^
v801	#u[302]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v302	#t[303]
o46	#cos
v301	#t[302]
o2	#*
n0.001
o0	#+
o5	#^
v803	#u[304]
n2
o5	#^
v802	#u[303]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v303	#t[304]
o46	#cos
v302	#t[303]
o2	#*
n0.001
o0	#+
o5	#^
v804	#u[305]
n2
o5	#^
v803	#u[304]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v304	#t[305]
o46	#cos
v303	#t[304]
o2	#*
n0.001
o0	#+
o5	#^
v805	#u[306]
n2
o5	#^
v804	#u[305]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v305	#t[306]
o46	#cos
v304	#t[305]
o2	#*
n0.001
o0	#+
o5	#^
v806	#u[307]
n2
o5	#^
v805	#u[306]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v306	#t[307]
o46	#cos
v305	#t[306]
o2	#*
n0.001
o0	#+
o5	#^
v807	#u[308]
n2
o5	#^
v806	#u[307]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v307	#t[308]
o46	#cos
v306	#t[307]
o2	#*
n0.001
o0	#+
o5	#^
v808	#u[309]
n2
o5	#^
v807	#u[308]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v308	#t[309]
o46	#cos
v307	#t[308]
o2	#*
n0.001
o0	#+
o5	#^
v809	#u[310]
n2
o5	#^
v808	#u[309]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v309	#t[310]
o46	#cos
v308	#t[309]
o2	#*
n0.001
o0	#+
o5	#^
v810	#u[311]
n2
o5	#^
v809	#u[310]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v310	#t[311]
o46	#cos
v309	#t[310]
o2	#*
n0.001
o0	#+
o5	#^
v811	#u[312]
n2
o5	#^
v810	#u[311]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v311	#t[312]
o46	#cos
v310	#t[311]
o2	#*
n0.001
o0	#+
o5	#^
v812	#u[313]
n2
o5	#^
v811	#u[312]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v312	#t[313]
o46	#cos
v311	#t[312]
o2	#*
n0.001
o0	#+
o5	#^
v813	#u[314]
n2
o5	#^
v812	#u[313]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v313	#t[314]
o46	#cos
v312	#t[313]
o2	#*
n0.001
o0	#+
o5	#^
v814	#u[315]
n2
o5	#^
v813	#u[314]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v314	#t[315]
o46	#cos
v313	#t[314]
o2	#*
n0.001
o0	#+
o5	#^
v815	#u[316]
n2
o5	#^
v814	#u[315]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v315	#t[316]
o46	#cos
v314	#t[315]
o2	#*
n0.001
o0	#+
o5	#^
v816	#u[317]
n2
o5	#^
v815	#u[316]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v316	#t[317]
o46	#cos
v315	#t[316]
o2	#*
n0.001
o0	#+
o5	#^
v817	#u[318]
n2
o5	#^
v816	#u[317]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v317	#t[318]
o46	#cos
v316	#t[317]
o2	#*
n0.001
o0	#+
o5	#^
v818	#u[319]
n2
o5	#^
v817	#u[318]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v318	#t[319]
o46	#cos
v317	#t[318]
o2	#*
n0.001
o0	#+
o5	#^
v819	#u[320]
n2
o5	#^
v818	#u[319]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v319	#t[320]
o46	#cos
v318	#t[319]
o2	#*
n0.001
o0	#+
o5	#^
v820	#u[321]
n2
o5	#^
v819	#u[320]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v320	#t[321]
o46	#cos
v319	#t[320]
o2	#*
n0.001
o0	#+
o5	#^
v821	#u[322]
n2
o5	#^
v820	#u[321]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v321	#t[322]
o46	#cos
v320	#t[321]
o2	#*
n0.001
o0	#+
o5	#^
v822	#u[323]
n2
o5	#^
v821	#u[322]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v322	#t[323]
o46	#cos
v321	#t[322]
o2	#*
n0.001
o0	#+
o5	#^
v823	#u[324]
n2
o5	#^
v822	#u[323]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v323	#t[324]
o46	#cos
v322	#t[323]
o2	#*
n0.001
o0	#+
o5	#^
v824	#u[325]
n2
o5	#^
v823	#u[324]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v324	#t[325]
o46	#cos
v323	#t[324]
o2	#*
n0.001
o0	#+
o5	#^
v825	#u[326]
n2
o5	#^
v824	#u[325]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v325	#t[326]
o46	#cos
v324	#t[325]
o2	#*
n0.001
o0	#+
o5	#^
v826	#u[327]
n2
o5	#^
v825	#u[326]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v326	#t[327]
o46	#cos
v325	#t[326]
o2	#*
n0.001
o0	#+
o5	#^
v827	#u[328]
n2
o5	#^
v826	#u[327]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v327	#t[328]
o46	#cos
v326	#t[327]
o2	#*
n0.001
o0	#+
o5	#^
v828	#u[329]
n2
o5	#^
v827	#u[328]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v328	#t[329]
o46	#cos
v327	#t[328]
o2	#*
n0.001
o0	#+
o5	#^
v829	#u[330]
n2
o5	#^
v828	#u[329]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v329	#t[330]
o46	#cos
v328	#t[329]
o2	#*
n0.001
o0	#+
o5	#^
v830	#u[331]
n2
o5	#^
v829	#u[330]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v330	#t[331]
o46	#cos
v329	#t[330]
o2	#*
n0.001
o0	#+
o5	#^
v831	#u[332]
n2
o5	#^
v830	#u[331]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v331	#t[332]
o46	#cos
v330	#t[331]
o2	#*
n0.001
o0	#+
o5	#^
v832	#u[333]
n2
o5	#^
v831	#u[332]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v332	#t[333]
o46	#cos
v331	#t[332]
o2	#*
n0.001
o0	#+
o5	#^
v833	#u[334]
n2
o5	#^
v832	#u[333]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v333	#t[334]
o46	#cos
v332	#t[333]
o2	#*
n0.001
o0	#+
o5	#^
v834	#u[335]
n2
o5	#^
v833	#u[334]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v334	#t[335]
o46	#cos
v333	#t[334]
o2	#*
n0.001
o0	#+
o5	#^
v835	#u[336]
n2
o5	#^
v834	#u[335]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v335	#t[336]
o46	#cos
v334	#t[335]
o2	#*
n0.001
o0	#+
o5	#^
v836	#u[337]
n2
o5	#^
v835	#u[336]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v336	#t[337]
o46	#cos
v335	#t[336]
o2	#*
n0.001
o0	#+
o5	#^
v837	#u[338]
n2
o5	#^
v836	#u[337]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v337	#t[338]
o46	#cos
v336	#t[337]
o2	#*
n0.001
o0	#+
o5	#^
v838	#u[339]
n2
o5	#^
v837	#u[338]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v338	#t[339]
o46	#cos
v337	#t[338]
o2	#*
n0.001
o0	#+
o5	#^
v839	#u[340]
n2
o5	#^
v838	#u[339]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v339	#t[340]
o46	#cos
v338	#t[339]
o2	#*
n0.001
o0	#+
o5	#^
v840	#u[341]
n2
o5	#^
v839	#u[340]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v340	#t[341]
o46	#cos
v339	#t[340]
o2	#*
n0.001
o0	#+
o5	#^
v841	#u[342]
n2
o5	#^
v840	#u[341]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v341	#t[342]
o46	#cos
v340	#t[341]
o2	#*
n0.001
o0	#+
o5	#^
v842	#u[343]
n2
o5	#^
v841	#u[342]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v342	#t[343]
o46	#cos
v341	#t[342]
o2	#*
n0.001
o0	#+
o5	#^
v843	#u[344]
n2
o5	#^
v842	#u[343]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v343	#t[344]
o46	#cos
v342	#t[343]
o2	#*
n0.001
o0	#+
o5	#^
v844	#u[345]
n2
o5	#^
v843	#u[344]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v344	#t[345]
o46	#cos
v343	#t[344]
o2	#*
n0.001
o0	#+
o5	#^
v845	#u[346]
n2
o5	#^
v844	#u[345]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v345	#t[346]
o46	#cos
v344	#t[345]
o2	#*
n0.001
o0	#+
o5	#^
v846	#u[347]
n2
o5	#^
v845	#u[346]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v346	#t[347]
o46	#cos
v345	#t[346]
o2	#*
n0.001
o0	#+
o5	#^
v847	#u[348]
n2
o5	#^
v846	#u[347]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v347	#t[348]
o46	#cos
v346	#t[347]
o2	#*
n0.001
o0	#+
o5	#^
v848	#u[349]
n2
o5	#^
v847	#u[348]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v348	#t[349]
o46	#cos
v347	#t[348]
o2	#*
n0.001
o0	#+
o5	#^
v849	#u[350]
n2
o5	#^
v848	#u[349]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v349	#t[350]
o46	#cos
v348	#t[349]
o2	#*
n0.001
o0	#+
o5	#^
v850	#u[351]
n2
o5	#^
v849	#u[350]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v350	#t[351]
o46	#cos
v349	#t[350]
o2	#*
n0.001
o0	#+
o5	#^
v851	#u[352]
n2
o5	#^
v850	#u[351]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v351	#t[352]
o46	#cos
v350	#t[351]
o2	#*
n0.001
o0	#+
o5	#^
v852	#u[353]
n2
o5	#^
v851	#u[352]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v352	#t[353]
o46	#cos
v351	#t[352]
o2	#*
n0.001
o0	#+
o5	#^
v853	#u[354]
n2
o5	#^
v852	#u[353]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v353	#t[354]
o46	#cos
v352	#t[353]
o2	#*
n0.001
o0	#+
o5	#^
v854	#u[355]
n2
o5	#^
v853	#u[354]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v354	#t[355]
o46	#cos
v353	#t[354]
o2	#*
n0.001
o0	#+
o5	#^
v855	#u[356]
n2
o5	#^
v854	#u[355]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v355	#t[356]
o46	#cos
v354	#t[355]
o2	#*
n0.001
o0	#+
o5	#^
v856	#u[357]
n2
o5	#^
v855	#u[356]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v356	#t[357]
o46	#cos
v355	#t[356]
o2	#*
n0.001
o0	#+
o5	#^
v857	#u[358]
n2
o5	#^
v856	#u[357]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v357	#t[358]
o46	#cos
v356	#t[357]
o2	#*
n0.001
o0	#+
o5	#^
v858	#u[359]
n2
o5	#^
v857	#u[358]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v358	#t[359]
o46	#cos
v357	#t[358]
o2	#*
n0.001
o0	#+
o5	#^
v859	#u[360]
n2
o5	#^
v858	#u[359]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v359	#t[360]
o46	#cos
v358	#t[359]
o2	#*
n0.001
o0	#+
o5	#^
v860	#u[361]
n2
o5	#^
v859	#u[360]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v360	#t[361]
o46	#cos
v359	#t[360]
o2	#*
n0.001
o0	#+
o5	#^
v861	#u[362]
n2
o5	#^
v860	#u[361]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v361	#t[362]
o46	#cos
v360	#t[361]
o2	#*
n0.001
o0	#+
o5	#^
v862	#u[363]
n2
o5	#^
v861	#u[362]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v362	#t[363]
o46	#cos
v361	#t[362]
o2	#*
n0.001
o0	#+
o5	#^
v863	#u[364]
n2
o5	#^
v862	#u[363]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v363	#t[364]
o46	#cos
v362	#t[363]
o2	#*
n0.001
o0	#+
o5	#^
v864	#u[365]
n2
o5	#^
v863	#u[364]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v364	#t[365]
o46	#cos
v363	#t[364]
o2	#*
n0.001
o0	#+
o5	#^
v865	#u[366]
n2
o5	#^
v864	#u[365]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v365	#t[366]
o46	#cos
v364	#t[365]
o2	#*
n0.001
o0	#+
o5	#^
v866	#u[367]
n2
o5	#^
v865	#u[366]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v366	#t[367]
o46	#cos
v365	#t[366]
o2	#*
n0.001
o0	#+
o5	#^
v867	#u[368]
n2
o5	#^
v866	#u[367]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v367	#t[368]
o46	#cos
v366	#t[367]
o2	#*
n0.001
o0	#+
o5	#^
v868	#u[369]
n2
o5	#^
v867	#u[368]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v368	#t[369]
o46	#cos
v367	#t[368]
o2	#*
n0.001
o0	#+
o5	#^
v869	#u[370]
n2
o5	#^
v868	#u[369]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v369	#t[370]
o46	#cos
v368	#t[369]
o2	#*
n0.001
o0	#+
o5	#^
v870	#u[371]
n2
o5	#^
v869	#u[370]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v370	#t[371]
o46	#cos
v369	#t[370]
o2	#*
n0.001
o0	#+
o5	#^
v871	#u[372]
n2
o5	#^
v870	#u[371]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v371	#t[372]
o46	#cos
v370	#t[371]
o2	#*
n0.001
o0	#+
o5	#^
v872	#u[373]
n2
o5	#^
v871	#u[372]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v372	#t[373]
o46	#cos
v371	#t[372]
o2	#*
n0.001
o0	#+
o5	#^
v873	#u[374]
n2
o5	#^
v872	#u[373]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v373	#t[374]
o46	#cos
v372	#t[373]
o2	#*
n0.001
o0	#+
o5	#^
v874	#u[375]
n2
o5	#^
v873	#u[374]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v374	#t[375]
o46	#cos
v373	#t[374]
o2	#*
n0.001
o0	#+
o5	#^
v875	#u[376]
n2
o5	#^
v874	#u[375]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v375	#t[376]
o46	#cos
v374	#t[375]
o2	#*
n0.001
o0	#+
o5	#^
v876	#u[377]
n2
o5	#^
v875	#u[376]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v376	#t[377]
o46	#cos
v375	#t[376]
o2	#*
n0.001
o0	#+
o5	#^
v877	#u[378]
n2
o5	#^
v876	#u[377]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v377	#t[378]
o46	#cos
v376	#t[377]
o2	#*
n0.001
o0	#+
o5	#^
v878	#u[379]
n2
o5	#^
v877	#u[378]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v378	#t[379]
o46	#cos
v377	#t[378]
o2	#*
n0.001
o0	#+
o5	#^
v879	#u[380]
n2
o5	#^
v878	#u[379]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v379	#t[380]
o46	#cos
v378	#t[379]
o2	#*
n0.001
o0	#+
o5	#^
v880	#u[381]
n2
o5	#^
v879	#u[380]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v380	#t[381]
o46	#cos
v379	#t[380]
o2	#*
n0.001
o0	#+
o5	#^
v881	#u[382]
n2
o5	#^
v880	#u[381]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v381	#t[382]
o46	#cos
v380	#t[381]
o2	#*
n0.001
o0	#+
o5	#^
v882	#u[383]
n2
o5	#^
v881	#u[382]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v382	#t[383]
o46	#cos
v381	#t[382]
o2	#*
n0.001
o0	#+
o5	#^
v883	#u[384]
n2
o5	#^
v882	#u[383]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v383	#t[384]
o46	#cos
v382	#t[383]
o2	#*
n0.001
o0	#+
o5	#^
v884	#u[385]
n2
o5	#^
v883	#u[384]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v384	#t[385]
o46	#cos
v383	#t[384]
o2	#*
n0.001
o0	#+
o5	#^
v885	#u[386]
n2
o5	#^
v884	#u[385]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v385	#t[386]
o46	#cos
v384	#t[385]
o2	#*
n0.001
o0	#+
o5	#^
v886	#u[387]
n2
o5	#^
v885	#u[386]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v386	#t[387]
o46	#cos
v385	#t[386]
o2	#*
n0.001
o0	#+
o5	#^
v887	#u[388]
n2
o5	#^
v886	#u[387]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v387	#t[388]
o46	#cos
v386	#t[387]
o2	#*
n0.001
o0	#+
o5	#^
v888	#u[389]
n2
o5	#^
v887	#u[388]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v388	#t[389]
o46	#cos
v387	#t[388]
o2	#*
n0.001
o0	#+
o5	#^
v889	#u[390]
n2
o5	#^
v888	#u[389]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v389	#t[390]
o46	#cos
v388	#t[389]
o2	#*
n0.001
o0	#+
o5	#^
v890	#u[391]
n2
o5	#^
v889	#u[390]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v390	#t[391]
o46	#cos
v389	#t[390]
o2	#*
n0.001
o0	#+
o5	#^
v891	#u[392]
n2
o5	#^
v890	#u[391]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v391	#t[392]
o46	#cos
v390	#t[391]
o2	#*
n0.001
o0	#+
o5	#^
v892	#u[393]
n2
o5	#^
v891	#u[392]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v392	#t[393]
o46	#cos
v391	#t[392]
o2	#*
n0.001
o0	#+
o5	#^
v893	#u[394]
n2
o5	#^
v892	#u[393]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v393	#t[394]
o46	#cos
v392	#t[393]
o2	#*
n0.001
o0	#+
o5	#^
v894	#u[395]
n2
o5	#^
v893	#u[394]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v394	#t[395]
o46	#cos
v393	#t[394]
o2	#*
n0.001
o0	#+
o5	#^
v895	#u[396]
n2
o5	#^
v894	#u[395]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v395	#t[396]
o46	#cos
v394	#t[395]
o2	#*
n0.001
o0	#+
o5	#^
v896	#u[397]
n2
o5	#^
v895	#u[396]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v396	#t[397]
o46	#cos
v395	#t[396]
o2	#*
n0.001
o0	#+
o5	#^
v897	#u[398]
n2
o5	#^
v896	#u[397]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v397	#t[398]
o46	#cos
v396	#t[397]
o2	#*
n0.001
o0	#+
o5	#^
v898	#u[399]
n2
o5	#^
v897	#u[398]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v398	#t[399]
o46	#cos
v397	#t[398]
o2	#*
n0.001
o0	#+
o5	#^
v899	#u[400]
n2
o5	#^
v898	#u[399]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v399	#t[400]
o46	#cos
v398	#t[399]
o2	#*
n0.001
o0	#+
o5	#^
v900	#u[401]
n2
o5	#^
v899	#u[400]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v400	#t[401]
o46	#cos
v399	#t[400]
o2	#*
n0.001
o0	#+
o5	#^
v901	#u[402]
n2
o5	#^
v900	#u[401]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v401	#t[402]
o46	#cos
v400	#t[401]
o2	#*
n0.001
o0	#+
o5	#^
v902	#u[403]
n2
o5	#^
v901	#u[402]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v402	#t[403]
o46	#cos
v401	#t[402]
o2	#*
n0.001
o0	#+
o5	#^
v903	#u[404]
n2
o5	#^
v902	#u[403]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v403	#t[404]
o46	#cos
v402	#t[403]
o2	#*
n0.001
o0	#+
o5	#^
v904	#u[405]
n2
o5	#^
v903	#u[404]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v404	#t[405]
o46	#cos
v403	#t[404]
o2	#*
n0.001
o0	#+
o5	#^
v905	#u[406]
n2
o5	#^
v904	#u[405]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v405	#t[406]
o46	#cos
v404	#t[405]
o2	#*
n0.001
o0	#+
o5	#^
v906	#u[407]
n2
o5	#^
v905	#u[406]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v406	#t[407]
o46	#cos
v405	#t[406]
o2	#*
n0.001
o0	#+
o5	#^
v907	#u[408]
n2
o5	#^
v906	#u[407]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v407	#t[408]
o46	#cos
v406	#t[407]
o2	#*
n0.001
o0	#+
o5	#^
v908	#u[409]
n2
o5	#^
v907	#u[408]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v408	#t[409]
o46	#cos
v407	#t[408]
o2	#*
n0.001
o0	#+
o5	#^
v909	#u[410]
n2
o5	#^
v908	#u[409]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v409	#t[410]
o46	#cos
v408	#t[409]
o2	#*
n0.001
o0	#+
o5	#^
v910	#u[411]
n2
o5	#^
v909	#u[410]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v410	#t[411]
o46	#cos
v409	#t[410]
o2	#*
n0.001
o0	#+
o5	#^
v911	#u[412]
n2
o5	#^
v910	#u[411]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v411	#t[412]
o46	#cos
v410	#t[411]
o2	#*
n0.001
o0	#+
o5	#^
v912	#u[413]
n2
o5	#^
v911	#u[412]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v412	#t[413]
o46	#cos
v411	#t[412]
o2	#*
n0.001
o0	#+
o5	#^
v913	#u[414]
n2
o5	#^
v912	#u[413]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v413	#t[414]
o46	#cos
v412	#t[413]
o2	#*
n0.001
o0	#+
o5	#^
v914	#u[415]
n2
o5	#^
v913	#u[414]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v414	#t[415]
o46	#cos
v413	#t[414]
o2	#*
n0.001
o0	#+
o5	#^
v915	#u[416]
n2
o5	#^
v914	#u[415]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v415	#t[416]
o46	#cos
v414	#t[415]
o2	#*
n0.001
o0	#+
o5	#^
v916	#u[417]
n2
o5	#^
v915	#u[416]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v416	#t[417]
o46	#cos
v415	#t[416]
o2	#*
n0.001
o0	#+
o5	#^
v917	#u[418]
n2
o5	#^
v916	#u[417]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v417	#t[418]
o46	#cos
v416	#t[417]
o2	#*
n0.001
o0	#+
o5	#^
v918	#u[419]
n2
o5	#^
v917	#u[418]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v418	#t[419]
o46	#cos
v417	#t[418]
o2	#*
n0.001
o0	#+
o5	#^
v919	#u[420]
n2
o5	#^
v918	#u[419]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v419	#t[420]
o46	#cos
v418	#t[419]
o2	#*
n0.001
o0	#+
o5	#^
v920	#u[421]
n2
o5	#^
v919	#u[420]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v420	#t[421]
o46	#cos
v419	#t[420]
o2	#*
n0.001
o0	#+
o5	#^
v921	#u[422]
n2
o5	#^
v920	#u[421]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v421	#t[422]
o46	#cos
v420	#t[421]
o2	#*
n0.001
o0	#+
o5	#^
v922	#u[423]
n2
o5	#^
v921	#u[422]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v422	#t[423]
o46	#cos
v421	#t[422]
o2	#*
n0.001
o0	#+
o5	#^
v923	#u[424]
n2
o5	#^
v922	#u[423]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v423	#t[424]
o46	#cos
v422	#t[423]
o2	#*
n0.001
o0	#+
o5	#^
v924	#u[425]
n2
o5	#^
v923	#u[424]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v424	#t[425]
o46	#cos
v423	#t[424]
o2	#*
n0.001
o0	#+
o5	#^
v925	#u[426]
n2
o5	#^
v924	#u[425]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v425	#t[426]
o46	#cos
v424	#t[425]
o2	#*
n0.001
o0	#+
o5	#^
v926	#u[427]
n2
o5	#^
v925	#u[426]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v426	#t[427]
o46	#cos
v425	#t[426]
o2	#*
n0.001
o0	#+
o5	#^
v927	#u[428]
n2
o5	#^
v926	#u[427]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v427	#t[428]
o46	#cos
v426	#t[427]
o2	#*
n0.001
o0	#+
o5	#^
v928	#u[429]
n2
o5	#^
v927	#u[428]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v428	#t[429]
o46	#cos
v427	#t[428]
o2	#*
n0.001
o0	#+
o5	#^
v929	#u[430]
n2
o5	#^
v928	#u[429]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v429	#t[430]
o46	#cos
v428	#t[429]
o2	#*
n0.001
o0	#+
o5	#^
v930	#u[431]
n2
o5	#^
v929	#u[430]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v430	#t[431]
o46	#cos
v429	#t[430]
o2	#*
n0.001
o0	#+
o5	#^
v931	#u[432]
n2
o5	#^
v930	#u[431]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v431	#t[432]
o46	#cos
v430	#t[431]
o2	#*
n0.001
o0	#+
o5	#^
v932	#u[433]
n2
o5	#^
v931	#u[432]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v432	#t[433]
o46	#cos
v431	#t[432]
o2	#*
n0.001
o0	#+
o5	#^
v933	#u[434]
n2
o5	#^
v932	#u[433]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v433	#t[434]
o46	#cos
v432	#t[433]
o2	#*
n0.001
o0	#+
o5	#^
v934	#u[435]
n2
o5	#^
v933	#u[434]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v434	#t[435]
o46	#cos
v433	#t[434]
o2	#*
n0.001
o0	#+
o5	#^
v935	#u[436]
n2
o5	#^
v934	#u[435]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v435	#t[436]
o46	#cos
v434	#t[435]
o2	#*
n0.001
o0	#+
o5	#^
v936	#u[437]
n2
o5	#^
v935	#u[436]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v436	#t[437]
o46	#cos
v435	#t[436]
o2	#*
n0.001
o0	#+
o5	#^
v937	#u[438]
n2
o5	#^
v936	#u[437]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v437	#t[438]
o46	#cos
v436	#t[437]
o2	#*
n0.001
o0	#+
o5	#^
v938	#u[439]
n2
o5	#^
v937	#u[438]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v438	#t[439]
o46	#cos
v437	#t[438]
o2	#*
n0.001
o0	#+
o5	#^
v939	#u[440]
n2
o5	#^
v938	#u[439]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v439	#t[440]
o46	#cos
v438	#t[439]
o2	#*
n0.001
o0	#+
o5	#^
v940	#u[441]
n2
o5	#^
v939	#u[440]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v440	#t[441]
o46	#cos
v439	#t[440]
o2	#*
n0.001
o0	#+
o5	#^
v941	#u[442]
n2
o5	#^
v940	#u[441]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v441	#t[442]
o46	#cos
v440	#t[441]
o2	#*
n0.001
o0	#+
o5	#^
v942	#u[443]
n2
o5	#^
v941	#u[442]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v442	#t[443]
o46	#cos
v441	#t[442]
o2	#*
n0.001
o0	#+
o5	#^
v943	#u[444]
n2
o5	#^
v942	#u[443]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v443	#t[444]
o46	#cos
v442	#t[443]
o2	#*
n0.001
o0	#+
o5	#^
v944	#u[445]
n2
o5	#^
v943	#u[444]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v444	#t[445]
o46	#cos
v443	#t[444]
o2	#*
n0.001
o0	#+
o5	#^
v945	#u[446]
n2
o5	#^
v944	#u[445]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v445	#t[446]
o46	#cos
v444	#t[445]
o2	#*
n0.001
o0	#+
o5	#^
v946	#u[447]
n2
o5	#^
v945	#u[446]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v446	#t[447]
o46	#cos
v445	#t[446]
o2	#*
n0.001
o0	#+
o5	#^
v947	#u[448]
n2
o5	#^
v946	#u[447]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v447	#t[448]
o46	#cos
v446	#t[447]
o2	#*
n0.001
o0	#+
o5	#^
v948	#u[449]
n2
o5	#^
v947	#u[448]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v448	#t[449]
o46	#cos
v447	#t[448]
o2	#*
n0.001
o0	#+
o5	#^
v949	#u[450]
n2
o5	#^
v948	#u[449]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v449	#t[450]
o46	#cos
v448	#t[449]
o2	#*
n0.001
o0	#+
o5	#^
v950	#u[451]
n2
o5	#^
v949	#u[450]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v450	#t[451]
o46	#cos
v449	#t[450]
o2	#*
n0.001
o0	#+
o5	#^
v951	#u[452]
n2
o5	#^
v950	#u[451]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v451	#t[452]
o46	#cos
v450	#t[451]
o2	#*
n0.001
o0	#+
o5	#^
v952	#u[453]
n2
o5	#^
v951	#u[452]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v452	#t[453]
o46	#cos
v451	#t[452]
o2	#*
n0.001
o0	#+
o5	#^
v953	#u[454]
n2
o5	#^
v952	#u[453]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v453	#t[454]
o46	#cos
v452	#t[453]
o2	#*
n0.001
o0	#+
o5	#^
v954	#u[455]
n2
o5	#^
v953	#u[454]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v454	#t[455]
o46	#cos
v453	#t[454]
o2	#*
n0.001
o0	#+
o5	#^
v955	#u[456]
n2
o5	#^
v954	#u[455]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v455	#t[456]
o46	#cos
v454	#t[455]
o2	#*
n0.001
o0	#+
o5	#^
v956	#u[457]
n2
o5	#^
v955	#u[456]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v456	#t[457]
o46	#cos
v455	#t[456]
o2	#*
n0.001
o0	#+
o5	#^
v957	#u[458]
n2
o5	#^
v956	#u[457]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v457	#t[458]
o46	#cos
v456	#t[457]
o2	#*
n0.001
o0	#+
o5	#^
v958	#u[459]
n2
o5	#^
v957	#u[458]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v458	#t[459]
o46	#cos
v457	#t[458]
o2	#*
n0.001
o0	#+
o5	#^
v959	#u[460]
n2
o5	#^
v958	#u[459]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v459	#t[460]
o46	#cos
v458	#t[459]
o2	#*
n0.001
o0	#+
o5	#^
v960	#u[461]
n2
o5	#^
v959	#u[460]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v460	#t[461]
o46	#cos
v459	#t[460]
o2	#*
n0.001
o0	#+
o5	#^
v961	#u[462]
n2
o5	#^
v960	#u[461]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v461	#t[462]
o46	#cos
v460	#t[461]
o2	#*
n0.001
o0	#+
o5	#^
v962	#u[463]
n2
o5	#^
v961	#u[462]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v462	#t[463]
o46	#cos
v461	#t[462]
o2	#*
n0.001
o0	#+
o5	#^
v963	#u[464]
n2
o5	#^
v962	#u[463]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v463	#t[464]
o46	#cos
v462	#t[463]
o2	#*
n0.001
o0	#+
o5	#^
v964	#u[465]
n2
o5	#^
v963	#u[464]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v464	#t[465]
o46	#cos
v463	#t[464]
o2	#*
n0.001
o0	#+
o5	#^
v965	#u[466]
n2
o5	#^
v964	#u[465]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v465	#t[466]
o46	#cos
v464	#t[465]
o2	#*
n0.001
o0	#+
o5	#^
v966	#u[467]
n2
o5	#^
v965	#u[466]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v466	#t[467]
o46	#cos
v465	#t[466]
o2	#*
n0.001
o0	#+
o5	#^
v967	#u[468]
n2
o5	#^
v966	#u[467]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v467	#t[468]
o46	#cos
v466	#t[467]
o2	#*
n0.001
o0	#+
o5	#^
v968	#u[469]
n2
o5	#^
v967	#u[468]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v468	#t[469]
o46	#cos
v467	#t[468]
o2	#*
n0.001
o0	#+
o5	#^
v969	#u[470]
n2
o5	#^
v968	#u[469]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v469	#t[470]
o46	#cos
v468	#t[469]
o2	#*
n0.001
o0	#+
o5	#^
v970	#u[471]
n2
o5	#^
v969	#u[470]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v470	#t[471]
o46	#cos
v469	#t[470]
o2	#*
n0.001
o0	#+
o5	#^
v971	#u[472]
n2
o5	#^
v970	#u[471]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v471	#t[472]
o46	#cos
v470	#t[471]
o2	#*
n0.001
o0	#+
o5	#^
v972	#u[473]
n2
o5	#^
v971	#u[472]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v472	#t[473]
o46	#cos
v471	#t[472]
o2	#*
n0.001
o0	#+
o5	#^
v973	#u[474]
n2
o5	#^
v972	#u[473]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v473	#t[474]
o46	#cos
v472	#t[473]
o2	#*
n0.001
o0	#+
o5	#^
v974	#u[475]
n2
o5	#^
v973	#u[474]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v474	#t[475]
o46	#cos
v473	#t[474]
o2	#*
n0.001
o0	#+
o5	#^
v975	#u[476]
n2
o5	#^
v974	#u[475]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v475	#t[476]
o46	#cos
v474	#t[475]
o2	#*
n0.001
o0	#+
o5	#^
v976	#u[477]
n2
o5	#^
v975	#u[476]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v476	#t[477]
o46	#cos
v475	#t[476]
o2	#*
n0.001
o0	#+
o5	#^
v977	#u[478]
n2
o5	#^
v976	#u[477]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v477	#t[478]
o46	#cos
v476	#t[477]
o2	#*
n0.001
o0	#+
o5	#^
v978	#u[479]
n2
o5	#^
v977	#u[478]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v478	#t[479]
o46	#cos
v477	#t[478]
o2	#*
n0.001
o0	#+
o5	#^
v979	#u[480]
n2
o5	#^
v978	#u[479]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v479	#t[480]
o46	#cos
v478	#t[479]
o2	#*
n0.001
o0	#+
o5	#^
v980	#u[481]
n2
o5	#^
v979	#u[480]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v480	#t[481]
o46	#cos
v479	#t[480]
o2	#*
n0.001
o0	#+
o5	#^
v981	#u[482]
n2
o5	#^
v980	#u[481]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v481	#t[482]
o46	#cos
v480	#t[481]
o2	#*
n0.001
o0	#+
o5	#^
v982	#u[483]
n2
o5	#^
v981	#u[482]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v482	#t[483]
o46	#cos
v481	#t[482]
o2	#*
n0.001
o0	#+
o5	#^
v983	#u[484]
n2
o5	#^
v982	#u[483]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v483	#t[484]
o46	#cos
v482	#t[483]
o2	#*
n0.001
o0	#+
o5	#^
v984	#u[485]
n2
o5	#^
v983	#u[484]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v484	#t[485]
o46	#cos
v483	#t[484]
o2	#*
n0.001
o0	#+
o5	#^
v985	#u[486]
n2
o5	#^
v984	#u[485]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v485	#t[486]
o46	#cos
v484	#t[485]
o2	#*
n0.001
o0	#+
o5	#^
v986	#u[487]
n2
o5	#^
v985	#u[486]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v486	#t[487]
o46	#cos
v485	#t[486]
o2	#*
n0.001
o0	#+
o5	#^
v987	#u[488]
n2
o5	#^
v986	#u[487]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v487	#t[488]
o46	#cos
v486	#t[487]
o2	#*
n0.001
o0	#+
o5	#^
v988	#u[489]
n2
o5	#^
v987	#u[488]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v488	#t[489]
o46	#cos
v487	#t[488]
o2	#*
n0.001
o0	#+
o5	#^
v989	#u[490]
n2
o5	#^
v988	#u[489]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v489	#t[490]
o46	#cos
v488	#t[489]
o2	#*
n0.001
o0	#+
o5	#^
v990	#u[491]
n2
o5	#^
v989	#u[490]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v490	#t[491]
o46	#cos
v489	#t[490]
o2	#*
n0.001
o0	#+
o5	#^
v991	#u[492]
n2
o5	#^
v990	#u[491]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v491	#t[492]
o46	#cos
v490	#t[491]
o2	#*
n0.001
o0	#+
o5	#^
v992	#u[493]
n2
o5	#^
v991	#u[492]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v492	#t[493]
o46	#cos
v491	#t[492]
o2	#*
n0.001
o0	#+
o5	#^
v993	#u[494]
n2
o5	#^
v992	#u[493]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v493	#t[494]
o46	#cos
v492	#t[493]
o2	#*
n0.001
o0	#+
o5	#^
v994	#u[495]
n2
o5	#^
v993	#u[494]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v494	#t[495]
o46	#cos
v493	#t[494]
o2	#*
n0.001
o0	#+
o5	#^
v995	#u[496]
n2
o5	#^
v994	#u[495]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v495	#t[496]
o46	#cos
v494	#t[495]
o2	#*
n0.001
o0	#+
o5	#^
v996	#u[497]
n2
o5	#^
v995	#u[496]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v496	#t[497]
o46	#cos
v495	#t[496]
o2	#*
n0.001
o0	#+
o5	#^
v997	#u[498]
n2
o5	#^
v996	#u[497]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v497	#t[498]
o46	#cos
v496	#t[497]
o2	#*
n0.001
o0	#+
o5	#^
v998	#u[499]
n2
o5	#^
v997	#u[498]
n2
o2	#*
n0.35000000000000003
o0	#+
o46	#cos
v498	#t[499]
o46	#cos
v497	#t[498]
o2	#*
n0.001
o0	#+
o5	#^
v999	#u[500]
n2
o5	#^
v998	#u[499]
n2
o2	#*
n0.35000000000000003
o46	#cos
v498	#t[499]
n0.7000000000000001
x998	# initial guess
0 0.049999900000033334	#t[1]
1 0.049999600000533335	#t[2]
2 0.0499991000027	#t[3]
3 0.04999840000853332	#t[4]
4 0.049997500020833266	#t[5]
5 0.049996400043199794	#t[6]
6 0.049995100080032814	#t[7]
7 0.049993600136532174	#t[8]
8 0.04999190021869764	#t[9]
9 0.04999000033332889	#t[10]
10 0.04998790048802546	#t[11]
11 0.04998560069118673	#t[12]
12 0.04998310095201189	#t[13]
13 0.049980401280499874	#t[14]
14 0.04997750168744938	#t[15]
15 0.049974402184458776	#t[16]
16 0.04997110278392606	#t[17]
17 0.04996760349904884	#t[18]
18 0.04996390434382425	#t[19]
19 0.049960005333048896	#t[20]
20 0.04995590648231883	#t[21]
21 0.049951607808029444	#t[22]
22 0.04994710932737542	#t[23]
23 0.04994241105835069	#t[24]
24 0.04993751301974832	#t[25]
25 0.049932415231160446	#t[26]
26 0.049927117712978225	#t[27]
27 0.049921620486391725	#t[28]
28 0.04991592357338984	#t[29]
29 0.04991002699676021	#t[30]
30 0.049903930780089145	#t[31]
31 0.049897634947761504	#t[32]
32 0.04989113952496059	#t[33]
33 0.049884444537668104	#t[34]
34 0.04987755001266398	#t[35]
35 0.04987045597752631	#t[36]
36 0.04986316246063122	#t[37]
37 0.049855669491152776	#t[38]
38 0.04984797709906284	#t[39]
39 0.049840085315130976	#t[40]
40 0.04983199417092429	#t[41]
41 0.04982370369880738	#t[42]
42 0.049815213931942104	#t[43]
43 0.04980652490428751	#t[44]
44 0.04979763665059972	#t[45]
45 0.04978854920643171	#t[46]
46 0.04977926260813327	#t[47]
47 0.04976977689285077	#t[48]
48 0.04976009209852705	#t[49]
49 0.049750208263901294	#t[50]
50 0.04974012542850881	#t[51]
51 0.04972984363268093	#t[52]
52 0.04971936291754483	#t[53]
53 0.049708683325023345	#t[54]
54 0.049697804897834846	#t[55]
55 0.04968672767949302	#t[56]
56 0.04967545171430671	#t[57]
57 0.04966397704737979	#t[58]
58 0.04965230372461091	#t[59]
59 0.04964043179269331	#t[60]
60 0.04962836129911474	#t[61]
61 0.049616092292157146	#t[62]
62 0.04960362482089654	#t[63]
63 0.04959095893520278	#t[64]
64 0.049578094685739406	#t[65]
65 0.04956503212396339	#t[66]
66 0.049551771302124965	#t[67]
67 0.0495383122732674	#t[68]
68 0.0495246550912268	#t[69]
69 0.04951079981063186	#t[70]
70 0.04949674648690369	#t[71]
71 0.04948249517625558	#t[72]
72 0.049468045935692734	#t[73]
73 0.049453398823012105	#t[74]
74 0.049438553896802115	#t[75]
75 0.049423511216442464	#t[76]
76 0.049408270842103835	#t[77]
77 0.04939283283474773	#t[78]
78 0.04937719725612613	#t[79]
79 0.04936136416878135	#t[80]
80 0.04934533363604571	#t[81]
81 0.049329105722041314	#t[82]
82 0.049312680491679806	#t[83]
83 0.04929605801066208	#t[84]
84 0.04927923834547804	#t[85]
85 0.049262221563406317	#t[86]
86 0.04924500773251403	#t[87]
87 0.04922759692165648	#t[88]
88 0.04920998920047687	#t[89]
89 0.04919218463940608	#t[90]
90 0.049174183309662306	#t[91]
91 0.04915598528325087	#t[92]
92 0.04913759063296384	#t[93]
93 0.049118999432379795	#t[94]
94 0.049100211755863515	#t[95]
95 0.04908122767856568	#t[96]
96 0.04906204727642257	#t[97]
97 0.04904267062615577	#t[98]
98 0.04902309780527186	#t[99]
99 0.04900332889206208	#t[100]
100 0.04898336396560208	#t[101]
101 0.04896320310575153	#t[102]
102 0.048942846393153834	#t[103]
103 0.04892229390923583	#t[104]
104 0.04890154573620742	#t[105]
105 0.04888060195706126	#t[106]
106 0.04885946265557245	#t[107]
107 0.04883812791629816	#t[108]
108 0.04881659782457732	#t[109]
109 0.048794872466530276	#t[110]
110 0.04877295192905842	#t[111]
111 0.04875083629984389	#t[112]
112 0.04872852566734915	#t[113]
113 0.04870602012081672	#t[114]
114 0.048683319750268746	#t[115]
115 0.04866042464650668	#t[116]
116 0.04863733490111091	#t[117]
117 0.04861405060644038	#t[118]
118 0.04859057185563225	#t[119]
119 0.048566898742601484	#t[120]
120 0.0485430313620405	#t[121]
121 0.0485189698094188	#t[122]
122 0.04849471418098254	#t[123]
123 0.048470264573754224	#t[124]
124 0.04844562108553224	#t[125]
125 0.04842078381489051	#t[126]
126 0.04839575286117808	#t[127]
127 0.048370528324518734	#t[128]
128 0.048345110305810575	#t[129]
129 0.04831949890672566	#t[130]
130 0.04829369422970955	#t[131]
131 0.0482676963779809	#t[132]
132 0.0482415054555311	#t[133]
133 0.048215121567123806	#t[134]
134 0.04818854481829453	#t[135]
135 0.04816177531535023	#t[136]
136 0.048134813165368884	#t[137]
137 0.04810765847619905	#t[138]
138 0.04808031135645946	#t[139]
139 0.04805277191553855	#t[140]
140 0.04802504026359405	#t[141]
141 0.04799711651155253	#t[142]
142 0.04796900077110895	#t[143]
143 0.04794069315472626	#t[144]
144 0.04791219377563486	#t[145]
145 0.04788350274783224	#t[146]
146 0.04785462018608248	#t[147]
147 0.04782554620591578	#t[148]
148 0.04779628092362803	#t[149]
149 0.047766824456280305	#t[150]
150 0.047737176921698446	#t[151]
151 0.04770733843847255	#t[152]
152 0.04767730912595651	#t[153]
153 0.047647089104267536	#t[154]
154 0.04761667849428567	#t[155]
155 0.047586077417653326	#t[156]
156 0.04755528599677475	#t[157]
157 0.0475243043548156	#t[158]
158 0.04749313261570239	#t[159]
159 0.04746177090412204	#t[160]
160 0.047430219345521364	#t[161]
161 0.047398478066106545	#t[162]
162 0.04736654719284266	#t[163]
163 0.047334426853453154	#t[164]
164 0.047302117176419356	#t[165]
165 0.04726961829097991	#t[166]
166 0.04723693032713033	#t[167]
167 0.04720405341562243	#t[168]
168 0.047170987687963795	#t[169]
169 0.047137733276417314	#t[170]
170 0.04710429031400057	#t[171]
171 0.04707065893448538	#t[172]
172 0.04703683927239721	#t[173]
173 0.04700283146301468	#t[174]
174 0.046968635642368944	#t[175]
175 0.04693425194724328	#t[176]
176 0.046899680515172404	#t[177]
177 0.046864921484442	#t[178]
178 0.04682997499408814	#t[179]
179 0.04679484118389674	#t[180]
180 0.04675952019440301	#t[181]
181 0.046724012166890844	#t[182]
182 0.046688317243392306	#t[183]
183 0.04665243556668705	#t[184]
184 0.046616367280301725	#t[185]
185 0.04658011252850944	#t[186]
186 0.04654367145632914	#t[187]
187 0.046507044209525075	#t[188]
188 0.046470230934606185	#t[189]
189 0.046433231778825516	#t[190]
190 0.04639604689017964	#t[191]
191 0.04635867641740807	#t[192]
192 0.04632112050999264	#t[193]
193 0.04628337931815693	#t[194]
194 0.04624545299286566	#t[195]
195 0.04620734168582408	#t[196]
196 0.04616904554947736	#t[197]
197 0.04613056473701	#t[198]
198 0.046091899402345204	#t[199]
199 0.04605304970014426	#t[200]
200 0.04601401578580591	#t[201]
201 0.045974797815465776	#t[202]
202 0.045935395945995675	#t[203]
203 0.045895810335003034	#t[204]
204 0.04585604114083026	#t[205]
205 0.04581608852255405	#t[206]
206 0.04577595263998485	#t[207]
207 0.04573563365366612	#t[208]
208 0.04569513172487375	#t[209]
209 0.04565444701561541	#t[210]
210 0.04561357968862989	#t[211]
211 0.04557252990738642	#t[212]
212 0.045531297836084096	#t[213]
213 0.04548988363965113	#t[214]
214 0.04544828748374426	#t[215]
215 0.04540650953474805	#t[216]
216 0.04536454995977424	#t[217]
217 0.04532240892666109	#t[218]
218 0.04528008660397265	#t[219]
219 0.04523758316099817	#t[220]
220 0.045194898767751374	#t[221]
221 0.04515203359496975	#t[222]
222 0.04510898781411396	#t[223]
223 0.045065761597367054	#t[224]
224 0.04502235511763385	#t[225]
225 0.0449787685485402	#t[226]
226 0.04493500206443233	#t[227]
227 0.044891055840376115	#t[228]
228 0.0448469300521564	#t[229]
229 0.04480262487627626	#t[230]
230 0.04475814048995636	#t[231]
231 0.04471347707113418	#t[232]
232 0.04466863479846333	#t[233]
233 0.04462361385131284	#t[234]
234 0.044578414409766454	#t[235]
235 0.044533036654621855	#t[236]
236 0.044487480767390016	#t[237]
237 0.04444174693029443	#t[238]
238 0.04439583532627037	#t[239]
239 0.04434974613896421	#t[240]
240 0.04430347955273262	#t[241]
241 0.04425703575264189	#t[242]
242 0.04421041492446717	#t[243]
243 0.044163617254691694	#t[244]
244 0.04411664293050607	#t[245]
245 0.04406949213980757	#t[246]
246 0.04402216507119925	#t[247]
247 0.043974661913989355	#t[248]
248 0.043926982858190425	#t[249]
249 0.04387912809451864	#t[250]
250 0.04383109781439298	#t[251]
251 0.043782892209934504	#t[252]
252 0.043734511473965565	#t[253]
253 0.04368595580000904	#t[254]
254 0.043637225382287564	#t[255]
255 0.04358832041572275	#t[256]
256 0.04353924109593438	#t[257]
257 0.04348998761923968	#t[258]
258 0.04344056018265249	#t[259]
259 0.0433909589838825	#t[260]
260 0.04334118422133442	#t[261]
261 0.04329123609410724	#t[262]
262 0.04324111480199341	#t[263]
263 0.04319082054547803	#t[264]
264 0.04314035352573806	#t[265]
265 0.04308971394464149	#t[266]
266 0.04303890200474661	#t[267]
267 0.04298791790930109	#t[268]
268 0.04293676186224125	#t[269]
269 0.04288543406819121	#t[270]
270 0.04283393473246208	#t[271]
271 0.04278226406105112	#t[272]
272 0.04273042226064098	#t[273]
273 0.042678409538598756	#t[274]
274 0.042626226102975284	#t[275]
275 0.042573872162504245	#t[276]
276 0.04252134792660131	#t[277]
277 0.042468653605363366	#t[278]
278 0.04241578940956763	#t[279]
279 0.04236275555067081	#t[280]
280 0.04230955224080826	#t[281]
281 0.042256179692793175	#t[282]
282 0.042202638120115654	#t[283]
283 0.04214892773694192	#t[284]
284 0.042095048758113436	#t[285]
285 0.04204100139914605	#t[286]
286 0.04198678587622912	#t[287]
287 0.04193240240622467	#t[288]
288 0.04187785120666651	#t[289]
289 0.04182313249575935	#t[290]
290 0.04176824649237798	#t[291]
291 0.04171319341606632	#t[292]
292 0.04165797348703662	#t[293]
293 0.04160258692616852	#t[294]
294 0.04154703395500818	#t[295]
295 0.04149131479576742	#t[296]
296 0.04143542967132279	#t[297]
297 0.04137937880521473	#t[298]
298 0.04132316242164662	#t[299]
299 0.04126678074548392	#t[300]
300 0.04121023400225326	#t[301]
301 0.04115352241814154	#t[302]
302 0.041096646219995016	#t[303]
303 0.04103960563531841	#t[304]
304 0.04098240089227398	#t[305]
305 0.04092503221968063	#t[306]
306 0.04086749984701296	#t[307]
307 0.040809804004400395	#t[308]
308 0.040751944922626224	#t[309]
309 0.0406939228331267	#t[310]
310 0.0406357379679901	#t[311]
311 0.040577390559955816	#t[312]
312 0.04051888084241339	#t[313]
313 0.04046020904940162	#t[314]
314 0.04040137541560759	#t[315]
315 0.04034238017636578	#t[316]
316 0.04028322356765705	#t[317]
317 0.04022390582610776	#t[318]
318 0.0401644271889888	#t[319]
319 0.040104787894214636	#t[320]
320 0.04004498818034236	#t[321]
321 0.039985028286570766	#t[322]
322 0.039924908452739334	#t[323]
323 0.03986462891932732	#t[324]
324 0.0398041899274528	#t[325]
325 0.039743591718871624	#t[326]
326 0.03968283453597657	#t[327]
327 0.03962191862179628	#t[328]
328 0.03956084421999434	#t[329]
329 0.039499611574868254	#t[330]
330 0.03943822093134855	#t[331]
331 0.03937667253499769	#t[332]
332 0.0393149666320092	#t[333]
333 0.0392531034692066	#t[334]
334 0.039191083294042466	#t[335]
335 0.039128906354597405	#t[336]
336 0.0390665728995791	#t[337]
337 0.03900408317832128	#t[338]
338 0.03894143744078277	#t[339]
339 0.038878635937546396	#t[340]
340 0.038815678919818124	#t[341]
341 0.03875256663942592	#t[342]
342 0.03868929934881883	#t[343]
343 0.03862587730106593	#t[344]
344 0.03856230074985533	#t[345]
345 0.03849856994949315	#t[346]
346 0.0384346851549025	#t[347]
347 0.03837064662162247	#t[348]
348 0.038306454605807116	#t[349]
349 0.038242109364224425	#t[350]
350 0.038177611154255255	#t[351]
351 0.03811296023389238	#t[352]
352 0.03804815686173938	#t[353]
353 0.03798320129700967	#t[354]
354 0.03791809379952541	#t[355]
355 0.03785283462971652	#t[356]
356 0.03778742404861957	#t[357]
357 0.03772186231787681	#t[358]
358 0.037656149699735075	#t[359]
359 0.03759028645704476	#t[360]
360 0.03752427285325872	#t[361]
361 0.03745810915243131	#t[362]
362 0.03739179561921723	#t[363]
363 0.03732533251887053	#t[364]
364 0.03725872011724352	#t[365]
365 0.037191958680785724	#t[366]
366 0.03712504847654279	#t[367]
367 0.03705798977215546	#t[368]
368 0.03699078283585843	#t[369]
369 0.036923427936479396	#t[370]
370 0.03685592534343784	#t[371]
371 0.03678827532674406	#t[372]
372 0.03672047815699802	#t[373]
373 0.03665253410538831	#t[374]
374 0.03658444344369104	#t[375]
375 0.03651620644426879	#t[376]
376 0.036447823380069445	#t[377]
377 0.036379294524625176	#t[378]
378 0.03631062015205132	#t[379]
379 0.03624180053704526	#t[380]
380 0.03617283595488538	#t[381]
381 0.03610372668142991	#t[382]
382 0.03603447299311585	#t[383]
383 0.03596507516695787	#t[384]
384 0.035895533480547165	#t[385]
385 0.03582584821205041	#t[386]
386 0.035756019640208574	#t[387]
387 0.03568604804433584	#t[388]
388 0.03561593370431852	#t[389]
389 0.035545676900613866	#t[390]
390 0.03547527791424901	#t[391]
391 0.03540473702681979	#t[392]
392 0.035334054520489676	#t[393]
393 0.03526323067798858	#t[394]
394 0.0351922657826118	#t[395]
395 0.035121160118218815	#t[396]
396 0.03504991396923218	#t[397]
397 0.034978527620636406	#t[398]
398 0.03490700135797678	#t[399]
399 0.03483533546735827	#t[400]
400 0.03476353023544434	#t[401]
401 0.03469158594945581	#t[402]
402 0.034619502897169745	#t[403]
403 0.03454728136691825	#t[404]
404 0.03447492164758735	#t[405]
405 0.034402424028615826	#t[406]
406 0.03432978879999406	#t[407]
407 0.034257016252262865	#t[408]
408 0.03418410667651233	#t[409]
409 0.03411106036438068	#t[410]
410 0.03403787760805304	#t[411]
411 0.03396455870026036	#t[412]
412 0.03389110393427817	#t[413]
413 0.033817513603925424	#t[414]
414 0.033743788003563355	#t[415]
415 0.033669927428094264	#t[416]
416 0.033595932172960356	#t[417]
417 0.033521802534142546	#t[418]
418 0.033447538808159295	#t[419]
419 0.03337314129206541	#t[420]
420 0.03329861028345085	#t[421]
421 0.03322394608043956	#t[422]
422 0.03314914898168824	#t[423]
423 0.0330742192863852	#t[424]
424 0.03299915729424911	#t[425]
425 0.03292396330552785	#t[426]
426 0.032848637620997254	#t[427]
427 0.032773180541959976	#t[428]
428 0.03269759237024423	#t[429]
429 0.0326218734082026	#t[430]
430 0.032546023958710826	#t[431]
431 0.03247004432516661	#t[432]
432 0.032393934811488403	#t[433]
433 0.032317695722114126	#t[434]
434 0.03224132736200006	#t[435]
435 0.03216483003661953	#t[436]
436 0.03208820405196174	#t[437]
437 0.032011449714530536	#t[438]
438 0.031934567331343144	#t[439]
439 0.03185755720992901	#t[440]
440 0.031780419658328514	#t[441]
441 0.03170315498509176	#t[442]
442 0.031625763499277336	#t[443]
443 0.03154824551045108	#t[444]
444 0.031470601328684844	#t[445]
445 0.031392831264555256	#t[446]
446 0.03131493562914247	#t[447]
447 0.031236914734028922	#t[448]
448 0.03115876889129808	#t[449]
449 0.03108049841353322	#t[450]
450 0.031002103613816154	#t[451]
451 0.030923584805725962	#t[452]
452 0.030844942303337782	#t[453]
453 0.03076617642122151	#t[454]
454 0.030687287474440578	#t[455]
455 0.030608275778550666	#t[456]
456 0.030529141649598447	#t[457]
457 0.030449885404120337	#t[458]
458 0.030370507359141208	#t[459]
459 0.03029100783217314	#t[460]
460 0.03021138714121413	#t[461]
461 0.030131645604746838	#t[462]
462 0.030051783541737306	#t[463]
463 0.02997180127163367	#t[464]
464 0.029891699114364914	#t[465]
465 0.029811477390339555	#t[466]
466 0.02973113642044438	#t[467]
467 0.029650676526043165	#t[468]
468 0.029570098028975384	#t[469]
469 0.02948940125155491	#t[470]
470 0.029408586516568753	#t[471]
471 0.029327654147275735	#t[472]
472 0.029246604467405235	#t[473]
473 0.029165437801155866	#t[474]
474 0.029084154473194176	#t[475]
475 0.029002754808653372	#t[476]
476 0.028921239133132	#t[477]
477 0.028839607772692663	#t[478]
478 0.02875786105386068	#t[479]
479 0.028675999303622836	#t[480]
480 0.028594022849426005	#t[481]
481 0.0285119320191759	#t[482]
482 0.02842972714123574	#t[483]
483 0.02834740854442492	#t[484]
484 0.02826497655801772	#t[485]
485 0.02818243151174197	#t[486]
486 0.028099773735777753	#t[487]
487 0.028017003560756055	#t[488]
488 0.027934121317757472	#t[489]
489 0.02785112733831087	#t[490]
490 0.02776802195439204	#t[491]
491 0.02768480549842242	#t[492]
492 0.02760147830326772	#t[493]
493 0.02751804070223661	#t[494]
494 0.02743449302907938	#t[495]
495 0.027350835617986614	#t[496]
496 0.02726706880358784	#t[497]
497 0.027183192920950214	#t[498]
498 0.027099208305577147	#t[499]
1000 0.049999900000033334	#x[1]
1001 0.049999600000533335	#x[2]
1002 0.0499991000027	#x[3]
1003 0.04999840000853332	#x[4]
1004 0.049997500020833266	#x[5]
1005 0.049996400043199794	#x[6]
1006 0.049995100080032814	#x[7]
1007 0.049993600136532174	#x[8]
1008 0.04999190021869764	#x[9]
1009 0.04999000033332889	#x[10]
1010 0.04998790048802546	#x[11]
1011 0.04998560069118673	#x[12]
1012 0.04998310095201189	#x[13]
1013 0.049980401280499874	#x[14]
1014 0.04997750168744938	#x[15]
1015 0.049974402184458776	#x[16]
1016 0.04997110278392606	#x[17]
1017 0.04996760349904884	#x[18]
1018 0.04996390434382425	#x[19]
1019 0.049960005333048896	#x[20]
1020 0.04995590648231883	#x[21]
1021 0.049951607808029444	#x[22]
1022 0.04994710932737542	#x[23]
1023 0.04994241105835069	#x[24]
1024 0.04993751301974832	#x[25]
1025 0.049932415231160446	#x[26]
1026 0.049927117712978225	#x[27]
1027 0.049921620486391725	#x[28]
1028 0.04991592357338984	#x[29]
1029 0.04991002699676021	#x[30]
1030 0.049903930780089145	#x[31]
1031 0.049897634947761504	#x[32]
1032 0.04989113952496059	#x[33]
1033 0.049884444537668104	#x[34]
1034 0.04987755001266398	#x[35]
1035 0.04987045597752631	#x[36]
1036 0.04986316246063122	#x[37]
1037 0.049855669491152776	#x[38]
1038 0.04984797709906284	#x[39]
1039 0.049840085315130976	#x[40]
1040 0.04983199417092429	#x[41]
1041 0.04982370369880738	#x[42]
1042 0.049815213931942104	#x[43]
1043 0.04980652490428751	#x[44]
1044 0.04979763665059972	#x[45]
1045 0.04978854920643171	#x[46]
1046 0.04977926260813327	#x[47]
1047 0.04976977689285077	#x[48]
1048 0.04976009209852705	#x[49]
1049 0.049750208263901294	#x[50]
1050 0.04974012542850881	#x[51]
1051 0.04972984363268093	#x[52]
1052 0.04971936291754483	#x[53]
1053 0.049708683325023345	#x[54]
1054 0.049697804897834846	#x[55]
1055 0.04968672767949302	#x[56]
1056 0.04967545171430671	#x[57]
1057 0.04966397704737979	#x[58]
1058 0.04965230372461091	#x[59]
1059 0.04964043179269331	#x[60]
1060 0.04962836129911474	#x[61]
1061 0.049616092292157146	#x[62]
1062 0.04960362482089654	#x[63]
1063 0.04959095893520278	#x[64]
1064 0.049578094685739406	#x[65]
1065 0.04956503212396339	#x[66]
1066 0.049551771302124965	#x[67]
1067 0.0495383122732674	#x[68]
1068 0.0495246550912268	#x[69]
1069 0.04951079981063186	#x[70]
1070 0.04949674648690369	#x[71]
1071 0.04948249517625558	#x[72]
1072 0.049468045935692734	#x[73]
1073 0.049453398823012105	#x[74]
1074 0.049438553896802115	#x[75]
1075 0.049423511216442464	#x[76]
1076 0.049408270842103835	#x[77]
1077 0.04939283283474773	#x[78]
1078 0.04937719725612613	#x[79]
1079 0.04936136416878135	#x[80]
1080 0.04934533363604571	#x[81]
1081 0.049329105722041314	#x[82]
1082 0.049312680491679806	#x[83]
1083 0.04929605801066208	#x[84]
1084 0.04927923834547804	#x[85]
1085 0.049262221563406317	#x[86]
1086 0.04924500773251403	#x[87]
1087 0.04922759692165648	#x[88]
1088 0.04920998920047687	#x[89]
1089 0.04919218463940608	#x[90]
1090 0.049174183309662306	#x[91]
1091 0.04915598528325087	#x[92]
1092 0.04913759063296384	#x[93]
1093 0.049118999432379795	#x[94]
1094 0.049100211755863515	#x[95]
1095 0.04908122767856568	#x[96]
1096 0.04906204727642257	#x[97]
1097 0.04904267062615577	#x[98]
1098 0.04902309780527186	#x[99]
1099 0.04900332889206208	#x[100]
1100 0.04898336396560208	#x[101]
1101 0.04896320310575153	#x[102]
1102 0.048942846393153834	#x[103]
1103 0.04892229390923583	#x[104]
1104 0.04890154573620742	#x[105]
1105 0.04888060195706126	#x[106]
1106 0.04885946265557245	#x[107]
1107 0.04883812791629816	#x[108]
1108 0.04881659782457732	#x[109]
1109 0.048794872466530276	#x[110]
1110 0.04877295192905842	#x[111]
1111 0.04875083629984389	#x[112]
1112 0.04872852566734915	#x[113]
1113 0.04870602012081672	#x[114]
1114 0.048683319750268746	#x[115]
1115 0.04866042464650668	#x[116]
1116 0.04863733490111091	#x[117]
1117 0.04861405060644038	#x[118]
1118 0.04859057185563225	#x[119]
1119 0.048566898742601484	#x[120]
1120 0.0485430313620405	#x[121]
1121 0.0485189698094188	#x[122]
1122 0.04849471418098254	#x[123]
1123 0.048470264573754224	#x[124]
1124 0.04844562108553224	#x[125]
1125 0.04842078381489051	#x[126]
1126 0.04839575286117808	#x[127]
1127 0.048370528324518734	#x[128]
1128 0.048345110305810575	#x[129]
1129 0.04831949890672566	#x[130]
1130 0.04829369422970955	#x[131]
1131 0.0482676963779809	#x[132]
1132 0.0482415054555311	#x[133]
1133 0.048215121567123806	#x[134]
1134 0.04818854481829453	#x[135]
1135 0.04816177531535023	#x[136]
1136 0.048134813165368884	#x[137]
1137 0.04810765847619905	#x[138]
1138 0.04808031135645946	#x[139]
1139 0.04805277191553855	#x[140]
1140 0.04802504026359405	#x[141]
1141 0.04799711651155253	#x[142]
1142 0.04796900077110895	#x[143]
1143 0.04794069315472626	#x[144]
1144 0.04791219377563486	#x[145]
1145 0.04788350274783224	#x[146]
1146 0.04785462018608248	#x[147]
1147 0.04782554620591578	#x[148]
1148 0.04779628092362803	#x[149]
1149 0.047766824456280305	#x[150]
1150 0.047737176921698446	#x[151]
1151 0.04770733843847255	#x[152]
1152 0.04767730912595651	#x[153]
1153 0.047647089104267536	#x[154]
1154 0.04761667849428567	#x[155]
1155 0.047586077417653326	#x[156]
1156 0.04755528599677475	#x[157]
1157 0.0475243043548156	#x[158]
1158 0.04749313261570239	#x[159]
1159 0.04746177090412204	#x[160]
1160 0.047430219345521364	#x[161]
1161 0.047398478066106545	#x[162]
1162 0.04736654719284266	#x[163]
1163 0.047334426853453154	#x[164]
1164 0.047302117176419356	#x[165]
1165 0.04726961829097991	#x[166]
1166 0.04723693032713033	#x[167]
1167 0.04720405341562243	#x[168]
1168 0.047170987687963795	#x[169]
1169 0.047137733276417314	#x[170]
1170 0.04710429031400057	#x[171]
1171 0.04707065893448538	#x[172]
1172 0.04703683927239721	#x[173]
1173 0.04700283146301468	#x[174]
1174 0.046968635642368944	#x[175]
1175 0.04693425194724328	#x[176]
1176 0.046899680515172404	#x[177]
1177 0.046864921484442	#x[178]
1178 0.04682997499408814	#x[179]
1179 0.04679484118389674	#x[180]
1180 0.04675952019440301	#x[181]
1181 0.046724012166890844	#x[182]
1182 0.046688317243392306	#x[183]
1183 0.04665243556668705	#x[184]
1184 0.046616367280301725	#x[185]
1185 0.04658011252850944	#x[186]
1186 0.04654367145632914	#x[187]
1187 0.046507044209525075	#x[188]
1188 0.046470230934606185	#x[189]
1189 0.046433231778825516	#x[190]
1190 0.04639604689017964	#x[191]
1191 0.04635867641740807	#x[192]
1192 0.04632112050999264	#x[193]
1193 0.04628337931815693	#x[194]
1194 0.04624545299286566	#x[195]
1195 0.04620734168582408	#x[196]
1196 0.04616904554947736	#x[197]
1197 0.04613056473701	#x[198]
1198 0.046091899402345204	#x[199]
1199 0.04605304970014426	#x[200]
1200 0.04601401578580591	#x[201]
1201 0.045974797815465776	#x[202]
1202 0.045935395945995675	#x[203]
1203 0.045895810335003034	#x[204]
1204 0.04585604114083026	#x[205]
1205 0.04581608852255405	#x[206]
1206 0.04577595263998485	#x[207]
1207 0.04573563365366612	#x[208]
1208 0.04569513172487375	#x[209]
1209 0.04565444701561541	#x[210]
1210 0.04561357968862989	#x[211]
1211 0.04557252990738642	#x[212]
1212 0.045531297836084096	#x[213]
1213 0.04548988363965113	#x[214]
1214 0.04544828748374426	#x[215]
1215 0.04540650953474805	#x[216]
1216 0.04536454995977424	#x[217]
1217 0.04532240892666109	#x[218]
1218 0.04528008660397265	#x[219]
1219 0.04523758316099817	#x[220]
1220 0.045194898767751374	#x[221]
1221 0.04515203359496975	#x[222]
1222 0.04510898781411396	#x[223]
1223 0.045065761597367054	#x[224]
1224 0.04502235511763385	#x[225]
1225 0.0449787685485402	#x[226]
1226 0.04493500206443233	#x[227]
1227 0.044891055840376115	#x[228]
1228 0.0448469300521564	#x[229]
1229 0.04480262487627626	#x[230]
1230 0.04475814048995636	#x[231]
1231 0.04471347707113418	#x[232]
1232 0.04466863479846333	#x[233]
1233 0.04462361385131284	#x[234]
1234 0.044578414409766454	#x[235]
1235 0.044533036654621855	#x[236]
1236 0.044487480767390016	#x[237]
1237 0.04444174693029443	#x[238]
1238 0.04439583532627037	#x[239]
1239 0.04434974613896421	#x[240]
1240 0.04430347955273262	#x[241]
1241 0.04425703575264189	#x[242]
1242 0.04421041492446717	#x[243]
1243 0.044163617254691694	#x[244]
1244 0.04411664293050607	#x[245]
1245 0.04406949213980757	#x[246]
1246 0.04402216507119925	#x[247]
1247 0.043974661913989355	#x[248]
1248 0.043926982858190425	#x[249]
1249 0.04387912809451864	#x[250]
1250 0.04383109781439298	#x[251]
1251 0.043782892209934504	#x[252]
1252 0.043734511473965565	#x[253]
1253 0.04368595580000904	#x[254]
1254 0.043637225382287564	#x[255]
1255 0.04358832041572275	#x[256]
1256 0.04353924109593438	#x[257]
1257 0.04348998761923968	#x[258]
1258 0.04344056018265249	#x[259]
1259 0.0433909589838825	#x[260]
1260 0.04334118422133442	#x[261]
1261 0.04329123609410724	#x[262]
1262 0.04324111480199341	#x[263]
1263 0.04319082054547803	#x[264]
1264 0.04314035352573806	#x[265]
1265 0.04308971394464149	#x[266]
1266 0.04303890200474661	#x[267]
1267 0.04298791790930109	#x[268]
1268 0.04293676186224125	#x[269]
1269 0.04288543406819121	#x[270]
1270 0.04283393473246208	#x[271]
1271 0.04278226406105112	#x[272]
1272 0.04273042226064098	#x[273]
1273 0.042678409538598756	#x[274]
1274 0.042626226102975284	#x[275]
1275 0.042573872162504245	#x[276]
1276 0.04252134792660131	#x[277]
1277 0.042468653605363366	#x[278]
1278 0.04241578940956763	#x[279]
1279 0.04236275555067081	#x[280]
1280 0.04230955224080826	#x[281]
1281 0.042256179692793175	#x[282]
1282 0.042202638120115654	#x[283]
1283 0.04214892773694192	#x[284]
1284 0.042095048758113436	#x[285]
1285 0.04204100139914605	#x[286]
1286 0.04198678587622912	#x[287]
1287 0.04193240240622467	#x[288]
1288 0.04187785120666651	#x[289]
1289 0.04182313249575935	#x[290]
1290 0.04176824649237798	#x[291]
1291 0.04171319341606632	#x[292]
1292 0.04165797348703662	#x[293]
1293 0.04160258692616852	#x[294]
1294 0.04154703395500818	#x[295]
1295 0.04149131479576742	#x[296]
1296 0.04143542967132279	#x[297]
1297 0.04137937880521473	#x[298]
1298 0.04132316242164662	#x[299]
1299 0.04126678074548392	#x[300]
1300 0.04121023400225326	#x[301]
1301 0.04115352241814154	#x[302]
1302 0.041096646219995016	#x[303]
1303 0.04103960563531841	#x[304]
1304 0.04098240089227398	#x[305]
1305 0.04092503221968063	#x[306]
1306 0.04086749984701296	#x[307]
1307 0.040809804004400395	#x[308]
1308 0.040751944922626224	#x[309]
1309 0.0406939228331267	#x[310]
1310 0.0406357379679901	#x[311]
1311 0.040577390559955816	#x[312]
1312 0.04051888084241339	#x[313]
1313 0.04046020904940162	#x[314]
1314 0.04040137541560759	#x[315]
1315 0.04034238017636578	#x[316]
1316 0.04028322356765705	#x[317]
1317 0.04022390582610776	#x[318]
1318 0.0401644271889888	#x[319]
1319 0.040104787894214636	#x[320]
1320 0.04004498818034236	#x[321]
1321 0.039985028286570766	#x[322]
1322 0.039924908452739334	#x[323]
1323 0.03986462891932732	#x[324]
1324 0.0398041899274528	#x[325]
1325 0.039743591718871624	#x[326]
1326 0.03968283453597657	#x[327]
1327 0.03962191862179628	#x[328]
1328 0.03956084421999434	#x[329]
1329 0.039499611574868254	#x[330]
1330 0.03943822093134855	#x[331]
1331 0.03937667253499769	#x[332]
1332 0.0393149666320092	#x[333]
1333 0.0392531034692066	#x[334]
1334 0.039191083294042466	#x[335]
1335 0.039128906354597405	#x[336]
1336 0.0390665728995791	#x[337]
1337 0.03900408317832128	#x[338]
1338 0.03894143744078277	#x[339]
1339 0.038878635937546396	#x[340]
1340 0.038815678919818124	#x[341]
1341 0.03875256663942592	#x[342]
1342 0.03868929934881883	#x[343]
1343 0.03862587730106593	#x[344]
1344 0.03856230074985533	#x[345]
1345 0.03849856994949315	#x[346]
1346 0.0384346851549025	#x[347]
1347 0.03837064662162247	#x[348]
1348 0.038306454605807116	#x[349]
1349 0.038242109364224425	#x[350]
1350 0.038177611154255255	#x[351]
1351 0.03811296023389238	#x[352]
1352 0.03804815686173938	#x[353]
1353 0.03798320129700967	#x[354]
1354 0.03791809379952541	#x[355]
1355 0.03785283462971652	#x[356]
1356 0.03778742404861957	#x[357]
1357 0.03772186231787681	#x[358]
1358 0.037656149699735075	#x[359]
1359 0.03759028645704476	#x[360]
1360 0.03752427285325872	#x[361]
1361 0.03745810915243131	#x[362]
1362 0.03739179561921723	#x[363]
1363 0.03732533251887053	#x[364]
1364 0.03725872011724352	#x[365]
1365 0.037191958680785724	#x[366]
1366 0.03712504847654279	#x[367]
1367 0.03705798977215546	#x[368]
1368 0.03699078283585843	#x[369]
1369 0.036923427936479396	#x[370]
1370 0.03685592534343784	#x[371]
1371 0.03678827532674406	#x[372]
1372 0.03672047815699802	#x[373]
1373 0.03665253410538831	#x[374]
1374 0.03658444344369104	#x[375]
1375 0.03651620644426879	#x[376]
1376 0.036447823380069445	#x[377]
1377 0.036379294524625176	#x[378]
1378 0.03631062015205132	#x[379]
1379 0.03624180053704526	#x[380]
1380 0.03617283595488538	#x[381]
1381 0.03610372668142991	#x[382]
1382 0.03603447299311585	#x[383]
1383 0.03596507516695787	#x[384]
1384 0.035895533480547165	#x[385]
1385 0.03582584821205041	#x[386]
1386 0.035756019640208574	#x[387]
1387 0.03568604804433584	#x[388]
1388 0.03561593370431852	#x[389]
1389 0.035545676900613866	#x[390]
1390 0.03547527791424901	#x[391]
1391 0.03540473702681979	#x[392]
1392 0.035334054520489676	#x[393]
1393 0.03526323067798858	#x[394]
1394 0.0351922657826118	#x[395]
1395 0.035121160118218815	#x[396]
1396 0.03504991396923218	#x[397]
1397 0.034978527620636406	#x[398]
1398 0.03490700135797678	#x[399]
1399 0.03483533546735827	#x[400]
1400 0.03476353023544434	#x[401]
1401 0.03469158594945581	#x[402]
1402 0.034619502897169745	#x[403]
1403 0.03454728136691825	#x[404]
1404 0.03447492164758735	#x[405]
1405 0.034402424028615826	#x[406]
1406 0.03432978879999406	#x[407]
1407 0.034257016252262865	#x[408]
1408 0.03418410667651233	#x[409]
1409 0.03411106036438068	#x[410]
1410 0.03403787760805304	#x[411]
1411 0.03396455870026036	#x[412]
1412 0.03389110393427817	#x[413]
1413 0.033817513603925424	#x[414]
1414 0.033743788003563355	#x[415]
1415 0.033669927428094264	#x[416]
1416 0.033595932172960356	#x[417]
1417 0.033521802534142546	#x[418]
1418 0.033447538808159295	#x[419]
1419 0.03337314129206541	#x[420]
1420 0.03329861028345085	#x[421]
1421 0.03322394608043956	#x[422]
1422 0.03314914898168824	#x[423]
1423 0.0330742192863852	#x[424]
1424 0.03299915729424911	#x[425]
1425 0.03292396330552785	#x[426]
1426 0.032848637620997254	#x[427]
1427 0.032773180541959976	#x[428]
1428 0.03269759237024423	#x[429]
1429 0.0326218734082026	#x[430]
1430 0.032546023958710826	#x[431]
1431 0.03247004432516661	#x[432]
1432 0.032393934811488403	#x[433]
1433 0.032317695722114126	#x[434]
1434 0.03224132736200006	#x[435]
1435 0.03216483003661953	#x[436]
1436 0.03208820405196174	#x[437]
1437 0.032011449714530536	#x[438]
1438 0.031934567331343144	#x[439]
1439 0.03185755720992901	#x[440]
1440 0.031780419658328514	#x[441]
1441 0.03170315498509176	#x[442]
1442 0.031625763499277336	#x[443]
1443 0.03154824551045108	#x[444]
1444 0.031470601328684844	#x[445]
1445 0.031392831264555256	#x[446]
1446 0.03131493562914247	#x[447]
1447 0.031236914734028922	#x[448]
1448 0.03115876889129808	#x[449]
1449 0.03108049841353322	#x[450]
1450 0.031002103613816154	#x[451]
1451 0.030923584805725962	#x[452]
1452 0.030844942303337782	#x[453]
1453 0.03076617642122151	#x[454]
1454 0.030687287474440578	#x[455]
1455 0.030608275778550666	#x[456]
1456 0.030529141649598447	#x[457]
1457 0.030449885404120337	#x[458]
1458 0.030370507359141208	#x[459]
1459 0.03029100783217314	#x[460]
1460 0.03021138714121413	#x[461]
1461 0.030131645604746838	#x[462]
1462 0.030051783541737306	#x[463]
1463 0.02997180127163367	#x[464]
1464 0.029891699114364914	#x[465]
1465 0.029811477390339555	#x[466]
1466 0.02973113642044438	#x[467]
1467 0.029650676526043165	#x[468]
1468 0.029570098028975384	#x[469]
1469 0.02948940125155491	#x[470]
1470 0.029408586516568753	#x[471]
1471 0.029327654147275735	#x[472]
1472 0.029246604467405235	#x[473]
1473 0.029165437801155866	#x[474]
1474 0.029084154473194176	#x[475]
1475 0.029002754808653372	#x[476]
1476 0.028921239133132	#x[477]
1477 0.028839607772692663	#x[478]
1478 0.02875786105386068	#x[479]
1479 0.028675999303622836	#x[480]
1480 0.028594022849426005	#x[481]
1481 0.0285119320191759	#x[482]
1482 0.02842972714123574	#x[483]
1483 0.02834740854442492	#x[484]
1484 0.02826497655801772	#x[485]
1485 0.02818243151174197	#x[486]
1486 0.028099773735777753	#x[487]
1487 0.028017003560756055	#x[488]
1488 0.027934121317757472	#x[489]
1489 0.02785112733831087	#x[490]
1490 0.02776802195439204	#x[491]
1491 0.02768480549842242	#x[492]
1492 0.02760147830326772	#x[493]
1493 0.02751804070223661	#x[494]
1494 0.02743449302907938	#x[495]
1495 0.027350835617986614	#x[496]
1496 0.02726706880358784	#x[497]
1497 0.027183192920950214	#x[498]
1498 0.027099208305577147	#x[499]
r	#1000 ranges (rhs's)
4 0.0	#cons1[0]
4 0.0	#cons1[1]
4 0.0	#cons1[2]
4 0.0	#cons1[3]
4 0.0	#cons1[4]
4 0.0	#cons1[5]
4 0.0	#cons1[6]
4 0.0	#cons1[7]
4 0.0	#cons1[8]
4 0.0	#cons1[9]
4 0.0	#cons1[10]
4 0.0	#cons1[11]
4 0.0	#cons1[12]
4 0.0	#cons1[13]
4 0.0	#cons1[14]
4 0.0	#cons1[15]
4 0.0	#cons1[16]
4 0.0	#cons1[17]
4 0.0	#cons1[18]
4 0.0	#cons1[19]
4 0.0	#cons1[20]
4 0.0	#cons1[21]
4 0.0	#cons1[22]
4 0.0	#cons1[23]
4 0.0	#cons1[24]
4 0.0	#cons1[25]
4 0.0	#cons1[26]
4 0.0	#cons1[27]
4 0.0	#cons1[28]
4 0.0	#cons1[29]
4 0.0	#cons1[30]
4 0.0	#cons1[31]
4 0.0	#cons1[32]
4 0.0	#cons1[33]
4 0.0	#cons1[34]
4 0.0	#cons1[35]
4 0.0	#cons1[36]
4 0.0	#cons1[37]
4 0.0	#cons1[38]
4 0.0	#cons1[39]
4 0.0	#cons1[40]
4 0.0	#cons1[41]
4 0.0	#cons1[42]
4 0.0	#cons1[43]
4 0.0	#cons1[44]
4 0.0	#cons1[45]
4 0.0	#cons1[46]
4 0.0	#cons1[47]
4 0.0	#cons1[48]
4 0.0	#cons1[49]
4 0.0	#cons1[50]
4 0.0	#cons1[51]
4 0.0	#cons1[52]
4 0.0	#cons1[53]
4 0.0	#cons1[54]
4 0.0	#cons1[55]
4 0.0	#cons1[56]
4 0.0	#cons1[57]
4 0.0	#cons1[58]
4 0.0	#cons1[59]
4 0.0	#cons1[60]
4 0.0	#cons1[61]
4 0.0	#cons1[62]
4 0.0	#cons1[63]
4 0.0	#cons1[64]
4 0.0	#cons1[65]
4 0.0	#cons1[66]
4 0.0	#cons1[67]
4 0.0	#cons1[68]
4 0.0	#cons1[69]
4 0.0	#cons1[70]
4 0.0	#cons1[71]
4 0.0	#cons1[72]
4 0.0	#cons1[73]
4 0.0	#cons1[74]
4 0.0	#cons1[75]
4 0.0	#cons1[76]
4 0.0	#cons1[77]
4 0.0	#cons1[78]
4 0.0	#cons1[79]
4 0.0	#cons1[80]
4 0.0	#cons1[81]
4 0.0	#cons1[82]
4 0.0	#cons1[83]
4 0.0	#cons1[84]
4 0.0	#cons1[85]
4 0.0	#cons1[86]
4 0.0	#cons1[87]
4 0.0	#cons1[88]
4 0.0	#cons1[89]
4 0.0	#cons1[90]
4 0.0	#cons1[91]
4 0.0	#cons1[92]
4 0.0	#cons1[93]
4 0.0	#cons1[94]
4 0.0	#cons1[95]
4 0.0	#cons1[96]
4 0.0	#cons1[97]
4 0.0	#cons1[98]
4 0.0	#cons1[99]
4 0.0	#cons1[100]
4 0.0	#cons1[101]
4 0.0	#cons1[102]
4 0.0	#cons1[103]
4 0.0	#cons1[104]
4 0.0	#cons1[105]
4 0.0	#cons1[106]
4 0.0	#cons1[107]
4 0.0	#cons1[108]
4 0.0	#cons1[109]
4 0.0	#cons1[110]
4 0.0	#cons1[111]
4 0.0	#cons1[112]
4 0.0	#cons1[113]
4 0.0	#cons1[114]
4 0.0	#cons1[115]
4 0.0	#cons1[116]
4 0.0	#cons1[117]
4 0.0	#cons1[118]
4 0.0	#cons1[119]
4 0.0	#cons1[120]
4 0.0	#cons1[121]
4 0.0	#cons1[122]
4 0.0	#cons1[123]
4 0.0	#cons1[124]
4 0.0	#cons1[125]
4 0.0	#cons1[126]
4 0.0	#cons1[127]
4 0.0	#cons1[128]
4 0.0	#cons1[129]
4 0.0	#cons1[130]
4 0.0	#cons1[131]
4 0.0	#cons1[132]
4 0.0	#cons1[133]
4 0.0	#cons1[134]
4 0.0	#cons1[135]
4 0.0	#cons1[136]
4 0.0	#cons1[137]
4 0.0	#cons1[138]
4 0.0	#cons1[139]
4 0.0	#cons1[140]
4 0.0	#cons1[141]
4 0.0	#cons1[142]
4 0.0	#cons1[143]
4 0.0	#cons1[144]
4 0.0	#cons1[145]
4 0.0	#cons1[146]
4 0.0	#cons1[147]
4 0.0	#cons1[148]
4 0.0	#cons1[149]
4 0.0	#cons1[150]
4 0.0	#cons1[151]
4 0.0	#cons1[152]
4 0.0	#cons1[153]
4 0.0	#cons1[154]
4 0.0	#cons1[155]
4 0.0	#cons1[156]
4 0.0	#cons1[157]
4 0.0	#cons1[158]
4 0.0	#cons1[159]
4 0.0	#cons1[160]
4 0.0	#cons1[161]
4 0.0	#cons1[162]
4 0.0	#cons1[163]
4 0.0	#cons1[164]
4 0.0	#cons1[165]
4 0.0	#cons1[166]
4 0.0	#cons1[167]
4 0.0	#cons1[168]
4 0.0	#cons1[169]
4 0.0	#cons1[170]
4 0.0	#cons1[171]
4 0.0	#cons1[172]
4 0.0	#cons1[173]
4 0.0	#cons1[174]
4 0.0	#cons1[175]
4 0.0	#cons1[176]
4 0.0	#cons1[177]
4 0.0	#cons1[178]
4 0.0	#cons1[179]
4 0.0	#cons1[180]
4 0.0	#cons1[181]
4 0.0	#cons1[182]
4 0.0	#cons1[183]
4 0.0	#cons1[184]
4 0.0	#cons1[185]
4 0.0	#cons1[186]
4 0.0	#cons1[187]
4 0.0	#cons1[188]
4 0.0	#cons1[189]
4 0.0	#cons1[190]
4 0.0	#cons1[191]
4 0.0	#cons1[192]
4 0.0	#cons1[193]
4 0.0	#cons1[194]
4 0.0	#cons1[195]
4 0.0	#cons1[196]
4 0.0	#cons1[197]
4 0.0	#cons1[198]
4 0.0	#cons1[199]
4 0.0	#cons1[200]
4 0.0	#cons1[201]
4 0.0	#cons1[202]
4 0.0	#cons1[203]
4 0.0	#cons1[204]
4 0.0	#cons1[205]
4 0.0	#cons1[206]
4 0.0	#cons1[207]
4 0.0	#cons1[208]
4 0.0	#cons1[209]
4 0.0	#cons1[210]
4 0.0	#cons1[211]
4 0.0	#cons1[212]
4 0.0	#cons1[213]
4 0.0	#cons1[214]
4 0.0	#cons1[215]
4 0.0	#cons1[216]
4 0.0	#cons1[217]
4 0.0	#cons1[218]
4 0.0	#cons1[219]
4 0.0	#cons1[220]
4 0.0	#cons1[221]
4 0.0	#cons1[222]
4 0.0	#cons1[223]
4 0.0	#cons1[224]
4 0.0	#cons1[225]
4 0.0	#cons1[226]
4 0.0	#cons1[227]
4 0.0	#cons1[228]
4 0.0	#cons1[229]
4 0.0	#cons1[230]
4 0.0	#cons1[231]
4 0.0	#cons1[232]
4 0.0	#cons1[233]
4 0.0	#cons1[234]
4 0.0	#cons1[235]
4 0.0	#cons1[236]
4 0.0	#cons1[237]
4 0.0	#cons1[238]
4 0.0	#cons1[239]
4 0.0	#cons1[240]
4 0.0	#cons1[241]
4 0.0	#cons1[242]
4 0.0	#cons1[243]
4 0.0	#cons1[244]
4 0.0	#cons1[245]
4 0.0	#cons1[246]
4 0.0	#cons1[247]
4 0.0	#cons1[248]
4 0.0	#cons1[249]
4 0.0	#cons1[250]
4 0.0	#cons1[251]
4 0.0	#cons1[252]
4 0.0	#cons1[253]
4 0.0	#cons1[254]
4 0.0	#cons1[255]
4 0.0	#cons1[256]
4 0.0	#cons1[257]
4 0.0	#cons1[258]
4 0.0	#cons1[259]
4 0.0	#cons1[260]
4 0.0	#cons1[261]
4 0.0	#cons1[262]
4 0.0	#cons1[263]
4 0.0	#cons1[264]
4 0.0	#cons1[265]
4 0.0	#cons1[266]
4 0.0	#cons1[267]
4 0.0	#cons1[268]
4 0.0	#cons1[269]
4 0.0	#cons1[270]
4 0.0	#cons1[271]
4 0.0	#cons1[272]
4 0.0	#cons1[273]
4 0.0	#cons1[274]
4 0.0	#cons1[275]
4 0.0	#cons1[276]
4 0.0	#cons1[277]
4 0.0	#cons1[278]
4 0.0	#cons1[279]
4 0.0	#cons1[280]
4 0.0	#cons1[281]
4 0.0	#cons1[282]
4 0.0	#cons1[283]
4 0.0	#cons1[284]
4 0.0	#cons1[285]
4 0.0	#cons1[286]
4 0.0	#cons1[287]
4 0.0	#cons1[288]
4 0.0	#cons1[289]
4 0.0	#cons1[290]
4 0.0	#cons1[291]
4 0.0	#cons1[292]
4 0.0	#cons1[293]
4 0.0	#cons1[294]
4 0.0	#cons1[295]
4 0.0	#cons1[296]
4 0.0	#cons1[297]
4 0.0	#cons1[298]
4 0.0	#cons1[299]
4 0.0	#cons1[300]
4 0.0	#cons1[301]
4 0.0	#cons1[302]
4 0.0	#cons1[303]
4 0.0	#cons1[304]
4 0.0	#cons1[305]
4 0.0	#cons1[306]
4 0.0	#cons1[307]
4 0.0	#cons1[308]
4 0.0	#cons1[309]
4 0.0	#cons1[310]
4 0.0	#cons1[311]
4 0.0	#cons1[312]
4 0.0	#cons1[313]
4 0.0	#cons1[314]
4 0.0	#cons1[315]
4 0.0	#cons1[316]
4 0.0	#cons1[317]
4 0.0	#cons1[318]
4 0.0	#cons1[319]
4 0.0	#cons1[320]
4 0.0	#cons1[321]
4 0.0	#cons1[322]
4 0.0	#cons1[323]
4 0.0	#cons1[324]
4 0.0	#cons1[325]
4 0.0	#cons1[326]
4 0.0	#cons1[327]
4 0.0	#cons1[328]
4 0.0	#cons1[329]
4 0.0	#cons1[330]
4 0.0	#cons1[331]
4 0.0	#cons1[332]
4 0.0	#cons1[333]
4 0.0	#cons1[334]
4 0.0	#cons1[335]
4 0.0	#cons1[336]
4 0.0	#cons1[337]
4 0.0	#cons1[338]
4 0.0	#cons1[339]
4 0.0	#cons1[340]
4 0.0	#cons1[341]
4 0.0	#cons1[342]
4 0.0	#cons1[343]
4 0.0	#cons1[344]
4 0.0	#cons1[345]
4 0.0	#cons1[346]
4 0.0	#cons1[347]
4 0.0	#cons1[348]
4 0.0	#cons1[349]
4 0.0	#cons1[350]
4 0.0	#cons1[351]
4 0.0	#cons1[352]
4 0.0	#cons1[353]
4 0.0	#cons1[354]
4 0.0	#cons1[355]
4 0.0	#cons1[356]
4 0.0	#cons1[357]
4 0.0	#cons1[358]
4 0.0	#cons1[359]
4 0.0	#cons1[360]
4 0.0	#cons1[361]
4 0.0	#cons1[362]
4 0.0	#cons1[363]
4 0.0	#cons1[364]
4 0.0	#cons1[365]
4 0.0	#cons1[366]
4 0.0	#cons1[367]
4 0.0	#cons1[368]
4 0.0	#cons1[369]
4 0.0	#cons1[370]
4 0.0	#cons1[371]
4 0.0	#cons1[372]
4 0.0	#cons1[373]
4 0.0	#cons1[374]
4 0.0	#cons1[375]
4 0.0	#cons1[376]
4 0.0	#cons1[377]
4 0.0	#cons1[378]
4 0.0	#cons1[379]
4 0.0	#cons1[380]
4 0.0	#cons1[381]
4 0.0	#cons1[382]
4 0.0	#cons1[383]
4 0.0	#cons1[384]
4 0.0	#cons1[385]
4 0.0	#cons1[386]
4 0.0	#cons1[387]
4 0.0	#cons1[388]
4 0.0	#cons1[389]
4 0.0	#cons1[390]
4 0.0	#cons1[391]
4 0.0	#cons1[392]
4 0.0	#cons1[393]
4 0.0	#cons1[394]
4 0.0	#cons1[395]
4 0.0	#cons1[396]
4 0.0	#cons1[397]
4 0.0	#cons1[398]
4 0.0	#cons1[399]
4 0.0	#cons1[400]
4 0.0	#cons1[401]
4 0.0	#cons1[402]
4 0.0	#cons1[403]
4 0.0	#cons1[404]
4 0.0	#cons1[405]
4 0.0	#cons1[406]
4 0.0	#cons1[407]
4 0.0	#cons1[408]
4 0.0	#cons1[409]
4 0.0	#cons1[410]
4 0.0	#cons1[411]
4 0.0	#cons1[412]
4 0.0	#cons1[413]
4 0.0	#cons1[414]
4 0.0	#cons1[415]
4 0.0	#cons1[416]
4 0.0	#cons1[417]
4 0.0	#cons1[418]
4 0.0	#cons1[419]
4 0.0	#cons1[420]
4 0.0	#cons1[421]
4 0.0	#cons1[422]
4 0.0	#cons1[423]
4 0.0	#cons1[424]
4 0.0	#cons1[425]
4 0.0	#cons1[426]
4 0.0	#cons1[427]
4 0.0	#cons1[428]
4 0.0	#cons1[429]
4 0.0	#cons1[430]
4 0.0	#cons1[431]
4 0.0	#cons1[432]
4 0.0	#cons1[433]
4 0.0	#cons1[434]
4 0.0	#cons1[435]
4 0.0	#cons1[436]
4 0.0	#cons1[437]
4 0.0	#cons1[438]
4 0.0	#cons1[439]
4 0.0	#cons1[440]
4 0.0	#cons1[441]
4 0.0	#cons1[442]
4 0.0	#cons1[443]
4 0.0	#cons1[444]
4 0.0	#cons1[445]
4 0.0	#cons1[446]
4 0.0	#cons1[447]
4 0.0	#cons1[448]
4 0.0	#cons1[449]
4 0.0	#cons1[450]
4 0.0	#cons1[451]
4 0.0	#cons1[452]
4 0.0	#cons1[453]
4 0.0	#cons1[454]
4 0.0	#cons1[455]
4 0.0	#cons1[456]
4 0.0	#cons1[457]
4 0.0	#cons1[458]
4 0.0	#cons1[459]
4 0.0	#cons1[460]
4 0.0	#cons1[461]
4 0.0	#cons1[462]
4 0.0	#cons1[463]
4 0.0	#cons1[464]
4 0.0	#cons1[465]
4 0.0	#cons1[466]
4 0.0	#cons1[467]
4 0.0	#cons1[468]
4 0.0	#cons1[469]
4 0.0	#cons1[470]
4 0.0	#cons1[471]
4 0.0	#cons1[472]
4 0.0	#cons1[473]
4 0.0	#cons1[474]
4 0.0	#cons1[475]
4 0.0	#cons1[476]
4 0.0	#cons1[477]
4 0.0	#cons1[478]
4 0.0	#cons1[479]
4 0.0	#cons1[480]
4 0.0	#cons1[481]
4 0.0	#cons1[482]
4 0.0	#cons1[483]
4 0.0	#cons1[484]
4 0.0	#cons1[485]
4 0.0	#cons1[486]
4 0.0	#cons1[487]
4 0.0	#cons1[488]
4 0.0	#cons1[489]
4 0.0	#cons1[490]
4 0.0	#cons1[491]
4 0.0	#cons1[492]
4 0.0	#cons1[493]
4 0.0	#cons1[494]
4 0.0	#cons1[495]
4 0.0	#cons1[496]
4 0.0	#cons1[497]
4 0.0	#cons1[498]
4 0.0	#cons1[499]
4 0.0	#cons2[0]
4 0	#cons2[1]
4 0	#cons2[2]
4 0	#cons2[3]
4 0	#cons2[4]
4 0	#cons2[5]
4 0	#cons2[6]
4 0	#cons2[7]
4 0	#cons2[8]
4 0	#cons2[9]
4 0	#cons2[10]
4 0	#cons2[11]
4 0	#cons2[12]
4 0	#cons2[13]
4 0	#cons2[14]
4 0	#cons2[15]
4 0	#cons2[16]
4 0	#cons2[17]
4 0	#cons2[18]
4 0	#cons2[19]
4 0	#cons2[20]
4 0	#cons2[21]
4 0	#cons2[22]
4 0	#cons2[23]
4 0	#cons2[24]
4 0	#cons2[25]
4 0	#cons2[26]
4 0	#cons2[27]
4 0	#cons2[28]
4 0	#cons2[29]
4 0	#cons2[30]
4 0	#cons2[31]
4 0	#cons2[32]
4 0	#cons2[33]
4 0	#cons2[34]
4 0	#cons2[35]
4 0	#cons2[36]
4 0	#cons2[37]
4 0	#cons2[38]
4 0	#cons2[39]
4 0	#cons2[40]
4 0	#cons2[41]
4 0	#cons2[42]
4 0	#cons2[43]
4 0	#cons2[44]
4 0	#cons2[45]
4 0	#cons2[46]
4 0	#cons2[47]
4 0	#cons2[48]
4 0	#cons2[49]
4 0	#cons2[50]
4 0	#cons2[51]
4 0	#cons2[52]
4 0	#cons2[53]
4 0	#cons2[54]
4 0	#cons2[55]
4 0	#cons2[56]
4 0	#cons2[57]
4 0	#cons2[58]
4 0	#cons2[59]
4 0	#cons2[60]
4 0	#cons2[61]
4 0	#cons2[62]
4 0	#cons2[63]
4 0	#cons2[64]
4 0	#cons2[65]
4 0	#cons2[66]
4 0	#cons2[67]
4 0	#cons2[68]
4 0	#cons2[69]
4 0	#cons2[70]
4 0	#cons2[71]
4 0	#cons2[72]
4 0	#cons2[73]
4 0	#cons2[74]
4 0	#cons2[75]
4 0	#cons2[76]
4 0	#cons2[77]
4 0	#cons2[78]
4 0	#cons2[79]
4 0	#cons2[80]
4 0	#cons2[81]
4 0	#cons2[82]
4 0	#cons2[83]
4 0	#cons2[84]
4 0	#cons2[85]
4 0	#cons2[86]
4 0	#cons2[87]
4 0	#cons2[88]
4 0	#cons2[89]
4 0	#cons2[90]
4 0	#cons2[91]
4 0	#cons2[92]
4 0	#cons2[93]
4 0	#cons2[94]
4 0	#cons2[95]
4 0	#cons2[96]
4 0	#cons2[97]
4 0	#cons2[98]
4 0	#cons2[99]
4 0	#cons2[100]
4 0	#cons2[101]
4 0	#cons2[102]
4 0	#cons2[103]
4 0	#cons2[104]
4 0	#cons2[105]
4 0	#cons2[106]
4 0	#cons2[107]
4 0	#cons2[108]
4 0	#cons2[109]
4 0	#cons2[110]
4 0	#cons2[111]
4 0	#cons2[112]
4 0	#cons2[113]
4 0	#cons2[114]
4 0	#cons2[115]
4 0	#cons2[116]
4 0	#cons2[117]
4 0	#cons2[118]
4 0	#cons2[119]
4 0	#cons2[120]
4 0	#cons2[121]
4 0	#cons2[122]
4 0	#cons2[123]
4 0	#cons2[124]
4 0	#cons2[125]
4 0	#cons2[126]
4 0	#cons2[127]
4 0	#cons2[128]
4 0	#cons2[129]
4 0	#cons2[130]
4 0	#cons2[131]
4 0	#cons2[132]
4 0	#cons2[133]
4 0	#cons2[134]
4 0	#cons2[135]
4 0	#cons2[136]
4 0	#cons2[137]
4 0	#cons2[138]
4 0	#cons2[139]
4 0	#cons2[140]
4 0	#cons2[141]
4 0	#cons2[142]
4 0	#cons2[143]
4 0	#cons2[144]
4 0	#cons2[145]
4 0	#cons2[146]
4 0	#cons2[147]
4 0	#cons2[148]
4 0	#cons2[149]
4 0	#cons2[150]
4 0	#cons2[151]
4 0	#cons2[152]
4 0	#cons2[153]
4 0	#cons2[154]
4 0	#cons2[155]
4 0	#cons2[156]
4 0	#cons2[157]
4 0	#cons2[158]
4 0	#cons2[159]
4 0	#cons2[160]
4 0	#cons2[161]
4 0	#cons2[162]
4 0	#cons2[163]
4 0	#cons2[164]
4 0	#cons2[165]
4 0	#cons2[166]
4 0	#cons2[167]
4 0	#cons2[168]
4 0	#cons2[169]
4 0	#cons2[170]
4 0	#cons2[171]
4 0	#cons2[172]
4 0	#cons2[173]
4 0	#cons2[174]
4 0	#cons2[175]
4 0	#cons2[176]
4 0	#cons2[177]
4 0	#cons2[178]
4 0	#cons2[179]
4 0	#cons2[180]
4 0	#cons2[181]
4 0	#cons2[182]
4 0	#cons2[183]
4 0	#cons2[184]
4 0	#cons2[185]
4 0	#cons2[186]
4 0	#cons2[187]
4 0	#cons2[188]
4 0	#cons2[189]
4 0	#cons2[190]
4 0	#cons2[191]
4 0	#cons2[192]
4 0	#cons2[193]
4 0	#cons2[194]
4 0	#cons2[195]
4 0	#cons2[196]
4 0	#cons2[197]
4 0	#cons2[198]
4 0	#cons2[199]
4 0	#cons2[200]
4 0	#cons2[201]
4 0	#cons2[202]
4 0	#cons2[203]
4 0	#cons2[204]
4 0	#cons2[205]
4 0	#cons2[206]
4 0	#cons2[207]
4 0	#cons2[208]
4 0	#cons2[209]
4 0	#cons2[210]
4 0	#cons2[211]
4 0	#cons2[212]
4 0	#cons2[213]
4 0	#cons2[214]
4 0	#cons2[215]
4 0	#cons2[216]
4 0	#cons2[217]
4 0	#cons2[218]
4 0	#cons2[219]
4 0	#cons2[220]
4 0	#cons2[221]
4 0	#cons2[222]
4 0	#cons2[223]
4 0	#cons2[224]
4 0	#cons2[225]
4 0	#cons2[226]
4 0	#cons2[227]
4 0	#cons2[228]
4 0	#cons2[229]
4 0	#cons2[230]
4 0	#cons2[231]
4 0	#cons2[232]
4 0	#cons2[233]
4 0	#cons2[234]
4 0	#cons2[235]
4 0	#cons2[236]
4 0	#cons2[237]
4 0	#cons2[238]
4 0	#cons2[239]
4 0	#cons2[240]
4 0	#cons2[241]
4 0	#cons2[242]
4 0	#cons2[243]
4 0	#cons2[244]
4 0	#cons2[245]
4 0	#cons2[246]
4 0	#cons2[247]
4 0	#cons2[248]
4 0	#cons2[249]
4 0	#cons2[250]
4 0	#cons2[251]
4 0	#cons2[252]
4 0	#cons2[253]
4 0	#cons2[254]
4 0	#cons2[255]
4 0	#cons2[256]
4 0	#cons2[257]
4 0	#cons2[258]
4 0	#cons2[259]
4 0	#cons2[260]
4 0	#cons2[261]
4 0	#cons2[262]
4 0	#cons2[263]
4 0	#cons2[264]
4 0	#cons2[265]
4 0	#cons2[266]
4 0	#cons2[267]
4 0	#cons2[268]
4 0	#cons2[269]
4 0	#cons2[270]
4 0	#cons2[271]
4 0	#cons2[272]
4 0	#cons2[273]
4 0	#cons2[274]
4 0	#cons2[275]
4 0	#cons2[276]
4 0	#cons2[277]
4 0	#cons2[278]
4 0	#cons2[279]
4 0	#cons2[280]
4 0	#cons2[281]
4 0	#cons2[282]
4 0	#cons2[283]
4 0	#cons2[284]
4 0	#cons2[285]
4 0	#cons2[286]
4 0	#cons2[287]
4 0	#cons2[288]
4 0	#cons2[289]
4 0	#cons2[290]
4 0	#cons2[291]
4 0	#cons2[292]
4 0	#cons2[293]
4 0	#cons2[294]
4 0	#cons2[295]
4 0	#cons2[296]
4 0	#cons2[297]
4 0	#cons2[298]
4 0	#cons2[299]
4 0	#cons2[300]
4 0	#cons2[301]
4 0	#cons2[302]
4 0	#cons2[303]
4 0	#cons2[304]
4 0	#cons2[305]
4 0	#cons2[306]
4 0	#cons2[307]
4 0	#cons2[308]
4 0	#cons2[309]
4 0	#cons2[310]
4 0	#cons2[311]
4 0	#cons2[312]
4 0	#cons2[313]
4 0	#cons2[314]
4 0	#cons2[315]
4 0	#cons2[316]
4 0	#cons2[317]
4 0	#cons2[318]
4 0	#cons2[319]
4 0	#cons2[320]
4 0	#cons2[321]
4 0	#cons2[322]
4 0	#cons2[323]
4 0	#cons2[324]
4 0	#cons2[325]
4 0	#cons2[326]
4 0	#cons2[327]
4 0	#cons2[328]
4 0	#cons2[329]
4 0	#cons2[330]
4 0	#cons2[331]
4 0	#cons2[332]
4 0	#cons2[333]
4 0	#cons2[334]
4 0	#cons2[335]
4 0	#cons2[336]
4 0	#cons2[337]
4 0	#cons2[338]
4 0	#cons2[339]
4 0	#cons2[340]
4 0	#cons2[341]
4 0	#cons2[342]
4 0	#cons2[343]
4 0	#cons2[344]
4 0	#cons2[345]
4 0	#cons2[346]
4 0	#cons2[347]
4 0	#cons2[348]
4 0	#cons2[349]
4 0	#cons2[350]
4 0	#cons2[351]
4 0	#cons2[352]
4 0	#cons2[353]
4 0	#cons2[354]
4 0	#cons2[355]
4 0	#cons2[356]
4 0	#cons2[357]
4 0	#cons2[358]
4 0	#cons2[359]
4 0	#cons2[360]
4 0	#cons2[361]
4 0	#cons2[362]
4 0	#cons2[363]
4 0	#cons2[364]
4 0	#cons2[365]
4 0	#cons2[366]
4 0	#cons2[367]
4 0	#cons2[368]
4 0	#cons2[369]
4 0	#cons2[370]
4 0	#cons2[371]
4 0	#cons2[372]
4 0	#cons2[373]
4 0	#cons2[374]
4 0	#cons2[375]
4 0	#cons2[376]
4 0	#cons2[377]
4 0	#cons2[378]
4 0	#cons2[379]
4 0	#cons2[380]
4 0	#cons2[381]
4 0	#cons2[382]
4 0	#cons2[383]
4 0	#cons2[384]
4 0	#cons2[385]
4 0	#cons2[386]
4 0	#cons2[387]
4 0	#cons2[388]
4 0	#cons2[389]
4 0	#cons2[390]
4 0	#cons2[391]
4 0	#cons2[392]
4 0	#cons2[393]
4 0	#cons2[394]
4 0	#cons2[395]
4 0	#cons2[396]
4 0	#cons2[397]
4 0	#cons2[398]
4 0	#cons2[399]
4 0	#cons2[400]
4 0	#cons2[401]
4 0	#cons2[402]
4 0	#cons2[403]
4 0	#cons2[404]
4 0	#cons2[405]
4 0	#cons2[406]
4 0	#cons2[407]
4 0	#cons2[408]
4 0	#cons2[409]
4 0	#cons2[410]
4 0	#cons2[411]
4 0	#cons2[412]
4 0	#cons2[413]
4 0	#cons2[414]
4 0	#cons2[415]
4 0	#cons2[416]
4 0	#cons2[417]
4 0	#cons2[418]
4 0	#cons2[419]
4 0	#cons2[420]
4 0	#cons2[421]
4 0	#cons2[422]
4 0	#cons2[423]
4 0	#cons2[424]
4 0	#cons2[425]
4 0	#cons2[426]
4 0	#cons2[427]
4 0	#cons2[428]
4 0	#cons2[429]
4 0	#cons2[430]
4 0	#cons2[431]
4 0	#cons2[432]
4 0	#cons2[433]
4 0	#cons2[434]
4 0	#cons2[435]
4 0	#cons2[436]
4 0	#cons2[437]
4 0	#cons2[438]
4 0	#cons2[439]
4 0	#cons2[440]
4 0	#cons2[441]
4 0	#cons2[442]
4 0	#cons2[443]
4 0	#cons2[444]
4 0	#cons2[445]
4 0	#cons2[446]
4 0	#cons2[447]
4 0	#cons2[448]
4 0	#cons2[449]
4 0	#cons2[450]
4 0	#cons2[451]
4 0	#cons2[452]
4 0	#cons2[453]
4 0	#cons2[454]
4 0	#cons2[455]
4 0	#cons2[456]
4 0	#cons2[457]
4 0	#cons2[458]
4 0	#cons2[459]
4 0	#cons2[460]
4 0	#cons2[461]
4 0	#cons2[462]
4 0	#cons2[463]
4 0	#cons2[464]
4 0	#cons2[465]
4 0	#cons2[466]
4 0	#cons2[467]
4 0	#cons2[468]
4 0	#cons2[469]
4 0	#cons2[470]
4 0	#cons2[471]
4 0	#cons2[472]
4 0	#cons2[473]
4 0	#cons2[474]
4 0	#cons2[475]
4 0	#cons2[476]
4 0	#cons2[477]
4 0	#cons2[478]
4 0	#cons2[479]
4 0	#cons2[480]
4 0	#cons2[481]
4 0	#cons2[482]
4 0	#cons2[483]
4 0	#cons2[484]
4 0	#cons2[485]
4 0	#cons2[486]
4 0	#cons2[487]
4 0	#cons2[488]
4 0	#cons2[489]
4 0	#cons2[490]
4 0	#cons2[491]
4 0	#cons2[492]
4 0	#cons2[493]
4 0	#cons2[494]
4 0	#cons2[495]
4 0	#cons2[496]
4 0	#cons2[497]
4 0	#cons2[498]
4 0.0	#cons2[499]
b	#1499 bounds (on variables)
0 -1.0 1.0	#t[1]
0 -1.0 1.0	#t[2]
0 -1.0 1.0	#t[3]
0 -1.0 1.0	#t[4]
0 -1.0 1.0	#t[5]
0 -1.0 1.0	#t[6]
0 -1.0 1.0	#t[7]
0 -1.0 1.0	#t[8]
0 -1.0 1.0	#t[9]
0 -1.0 1.0	#t[10]
0 -1.0 1.0	#t[11]
0 -1.0 1.0	#t[12]
0 -1.0 1.0	#t[13]
0 -1.0 1.0	#t[14]
0 -1.0 1.0	#t[15]
0 -1.0 1.0	#t[16]
0 -1.0 1.0	#t[17]
0 -1.0 1.0	#t[18]
0 -1.0 1.0	#t[19]
0 -1.0 1.0	#t[20]
0 -1.0 1.0	#t[21]
0 -1.0 1.0	#t[22]
0 -1.0 1.0	#t[23]
0 -1.0 1.0	#t[24]
0 -1.0 1.0	#t[25]
0 -1.0 1.0	#t[26]
0 -1.0 1.0	#t[27]
0 -1.0 1.0	#t[28]
0 -1.0 1.0	#t[29]
0 -1.0 1.0	#t[30]
0 -1.0 1.0	#t[31]
0 -1.0 1.0	#t[32]
0 -1.0 1.0	#t[33]
0 -1.0 1.0	#t[34]
0 -1.0 1.0	#t[35]
0 -1.0 1.0	#t[36]
0 -1.0 1.0	#t[37]
0 -1.0 1.0	#t[38]
0 -1.0 1.0	#t[39]
0 -1.0 1.0	#t[40]
0 -1.0 1.0	#t[41]
0 -1.0 1.0	#t[42]
0 -1.0 1.0	#t[43]
0 -1.0 1.0	#t[44]
0 -1.0 1.0	#t[45]
0 -1.0 1.0	#t[46]
0 -1.0 1.0	#t[47]
0 -1.0 1.0	#t[48]
0 -1.0 1.0	#t[49]
0 -1.0 1.0	#t[50]
0 -1.0 1.0	#t[51]
0 -1.0 1.0	#t[52]
0 -1.0 1.0	#t[53]
0 -1.0 1.0	#t[54]
0 -1.0 1.0	#t[55]
0 -1.0 1.0	#t[56]
0 -1.0 1.0	#t[57]
0 -1.0 1.0	#t[58]
0 -1.0 1.0	#t[59]
0 -1.0 1.0	#t[60]
0 -1.0 1.0	#t[61]
0 -1.0 1.0	#t[62]
0 -1.0 1.0	#t[63]
0 -1.0 1.0	#t[64]
0 -1.0 1.0	#t[65]
0 -1.0 1.0	#t[66]
0 -1.0 1.0	#t[67]
0 -1.0 1.0	#t[68]
0 -1.0 1.0	#t[69]
0 -1.0 1.0	#t[70]
0 -1.0 1.0	#t[71]
0 -1.0 1.0	#t[72]
0 -1.0 1.0	#t[73]
0 -1.0 1.0	#t[74]
0 -1.0 1.0	#t[75]
0 -1.0 1.0	#t[76]
0 -1.0 1.0	#t[77]
0 -1.0 1.0	#t[78]
0 -1.0 1.0	#t[79]
0 -1.0 1.0	#t[80]
0 -1.0 1.0	#t[81]
0 -1.0 1.0	#t[82]
0 -1.0 1.0	#t[83]
0 -1.0 1.0	#t[84]
0 -1.0 1.0	#t[85]
0 -1.0 1.0	#t[86]
0 -1.0 1.0	#t[87]
0 -1.0 1.0	#t[88]
0 -1.0 1.0	#t[89]
0 -1.0 1.0	#t[90]
0 -1.0 1.0	#t[91]
0 -1.0 1.0	#t[92]
0 -1.0 1.0	#t[93]
0 -1.0 1.0	#t[94]
0 -1.0 1.0	#t[95]
0 -1.0 1.0	#t[96]
0 -1.0 1.0	#t[97]
0 -1.0 1.0	#t[98]
0 -1.0 1.0	#t[99]
0 -1.0 1.0	#t[100]
0 -1.0 1.0	#t[101]
0 -1.0 1.0	#t[102]
0 -1.0 1.0	#t[103]
0 -1.0 1.0	#t[104]
0 -1.0 1.0	#t[105]
0 -1.0 1.0	#t[106]
0 -1.0 1.0	#t[107]
0 -1.0 1.0	#t[108]
0 -1.0 1.0	#t[109]
0 -1.0 1.0	#t[110]
0 -1.0 1.0	#t[111]
0 -1.0 1.0	#t[112]
0 -1.0 1.0	#t[113]
0 -1.0 1.0	#t[114]
0 -1.0 1.0	#t[115]
0 -1.0 1.0	#t[116]
0 -1.0 1.0	#t[117]
0 -1.0 1.0	#t[118]
0 -1.0 1.0	#t[119]
0 -1.0 1.0	#t[120]
0 -1.0 1.0	#t[121]
0 -1.0 1.0	#t[122]
0 -1.0 1.0	#t[123]
0 -1.0 1.0	#t[124]
0 -1.0 1.0	#t[125]
0 -1.0 1.0	#t[126]
0 -1.0 1.0	#t[127]
0 -1.0 1.0	#t[128]
0 -1.0 1.0	#t[129]
0 -1.0 1.0	#t[130]
0 -1.0 1.0	#t[131]
0 -1.0 1.0	#t[132]
0 -1.0 1.0	#t[133]
0 -1.0 1.0	#t[134]
0 -1.0 1.0	#t[135]
0 -1.0 1.0	#t[136]
0 -1.0 1.0	#t[137]
0 -1.0 1.0	#t[138]
0 -1.0 1.0	#t[139]
0 -1.0 1.0	#t[140]
0 -1.0 1.0	#t[141]
0 -1.0 1.0	#t[142]
0 -1.0 1.0	#t[143]
0 -1.0 1.0	#t[144]
0 -1.0 1.0	#t[145]
0 -1.0 1.0	#t[146]
0 -1.0 1.0	#t[147]
0 -1.0 1.0	#t[148]
0 -1.0 1.0	#t[149]
0 -1.0 1.0	#t[150]
0 -1.0 1.0	#t[151]
0 -1.0 1.0	#t[152]
0 -1.0 1.0	#t[153]
0 -1.0 1.0	#t[154]
0 -1.0 1.0	#t[155]
0 -1.0 1.0	#t[156]
0 -1.0 1.0	#t[157]
0 -1.0 1.0	#t[158]
0 -1.0 1.0	#t[159]
0 -1.0 1.0	#t[160]
0 -1.0 1.0	#t[161]
0 -1.0 1.0	#t[162]
0 -1.0 1.0	#t[163]
0 -1.0 1.0	#t[164]
0 -1.0 1.0	#t[165]
0 -1.0 1.0	#t[166]
0 -1.0 1.0	#t[167]
0 -1.0 1.0	#t[168]
0 -1.0 1.0	#t[169]
0 -1.0 1.0	#t[170]
0 -1.0 1.0	#t[171]
0 -1.0 1.0	#t[172]
0 -1.0 1.0	#t[173]
0 -1.0 1.0	#t[174]
0 -1.0 1.0	#t[175]
0 -1.0 1.0	#t[176]
0 -1.0 1.0	#t[177]
0 -1.0 1.0	#t[178]
0 -1.0 1.0	#t[179]
0 -1.0 1.0	#t[180]
0 -1.0 1.0	#t[181]
0 -1.0 1.0	#t[182]
0 -1.0 1.0	#t[183]
0 -1.0 1.0	#t[184]
0 -1.0 1.0	#t[185]
0 -1.0 1.0	#t[186]
0 -1.0 1.0	#t[187]
0 -1.0 1.0	#t[188]
0 -1.0 1.0	#t[189]
0 -1.0 1.0	#t[190]
0 -1.0 1.0	#t[191]
0 -1.0 1.0	#t[192]
0 -1.0 1.0	#t[193]
0 -1.0 1.0	#t[194]
0 -1.0 1.0	#t[195]
0 -1.0 1.0	#t[196]
0 -1.0 1.0	#t[197]
0 -1.0 1.0	#t[198]
0 -1.0 1.0	#t[199]
0 -1.0 1.0	#t[200]
0 -1.0 1.0	#t[201]
0 -1.0 1.0	#t[202]
0 -1.0 1.0	#t[203]
0 -1.0 1.0	#t[204]
0 -1.0 1.0	#t[205]
0 -1.0 1.0	#t[206]
0 -1.0 1.0	#t[207]
0 -1.0 1.0	#t[208]
0 -1.0 1.0	#t[209]
0 -1.0 1.0	#t[210]
0 -1.0 1.0	#t[211]
0 -1.0 1.0	#t[212]
0 -1.0 1.0	#t[213]
0 -1.0 1.0	#t[214]
0 -1.0 1.0	#t[215]
0 -1.0 1.0	#t[216]
0 -1.0 1.0	#t[217]
0 -1.0 1.0	#t[218]
0 -1.0 1.0	#t[219]
0 -1.0 1.0	#t[220]
0 -1.0 1.0	#t[221]
0 -1.0 1.0	#t[222]
0 -1.0 1.0	#t[223]
0 -1.0 1.0	#t[224]
0 -1.0 1.0	#t[225]
0 -1.0 1.0	#t[226]
0 -1.0 1.0	#t[227]
0 -1.0 1.0	#t[228]
0 -1.0 1.0	#t[229]
0 -1.0 1.0	#t[230]
0 -1.0 1.0	#t[231]
0 -1.0 1.0	#t[232]
0 -1.0 1.0	#t[233]
0 -1.0 1.0	#t[234]
0 -1.0 1.0	#t[235]
0 -1.0 1.0	#t[236]
0 -1.0 1.0	#t[237]
0 -1.0 1.0	#t[238]
0 -1.0 1.0	#t[239]
0 -1.0 1.0	#t[240]
0 -1.0 1.0	#t[241]
0 -1.0 1.0	#t[242]
0 -1.0 1.0	#t[243]
0 -1.0 1.0	#t[244]
0 -1.0 1.0	#t[245]
0 -1.0 1.0	#t[246]
0 -1.0 1.0	#t[247]
0 -1.0 1.0	#t[248]
0 -1.0 1.0	#t[249]
0 -1.0 1.0	#t[250]
0 -1.0 1.0	#t[251]
0 -1.0 1.0	#t[252]
0 -1.0 1.0	#t[253]
0 -1.0 1.0	#t[254]
0 -1.0 1.0	#t[255]
0 -1.0 1.0	#t[256]
0 -1.0 1.0	#t[257]
0 -1.0 1.0	#t[258]
0 -1.0 1.0	#t[259]
0 -1.0 1.0	#t[260]
0 -1.0 1.0	#t[261]
0 -1.0 1.0	#t[262]
0 -1.0 1.0	#t[263]
0 -1.0 1.0	#t[264]
0 -1.0 1.0	#t[265]
0 -1.0 1.0	#t[266]
0 -1.0 1.0	#t[267]
0 -1.0 1.0	#t[268]
0 -1.0 1.0	#t[269]
0 -1.0 1.0	#t[270]
0 -1.0 1.0	#t[271]
0 -1.0 1.0	#t[272]
0 -1.0 1.0	#t[273]
0 -1.0 1.0	#t[274]
0 -1.0 1.0	#t[275]
0 -1.0 1.0	#t[276]
0 -1.0 1.0	#t[277]
0 -1.0 1.0	#t[278]
0 -1.0 1.0	#t[279]
0 -1.0 1.0	#t[280]
0 -1.0 1.0	#t[281]
0 -1.0 1.0	#t[282]
0 -1.0 1.0	#t[283]
0 -1.0 1.0	#t[284]
0 -1.0 1.0	#t[285]
0 -1.0 1.0	#t[286]
0 -1.0 1.0	#t[287]
0 -1.0 1.0	#t[288]
0 -1.0 1.0	#t[289]
0 -1.0 1.0	#t[290]
0 -1.0 1.0	#t[291]
0 -1.0 1.0	#t[292]
0 -1.0 1.0	#t[293]
0 -1.0 1.0	#t[294]
0 -1.0 1.0	#t[295]
0 -1.0 1.0	#t[296]
0 -1.0 1.0	#t[297]
0 -1.0 1.0	#t[298]
0 -1.0 1.0	#t[299]
0 -1.0 1.0	#t[300]
0 -1.0 1.0	#t[301]
0 -1.0 1.0	#t[302]
0 -1.0 1.0	#t[303]
0 -1.0 1.0	#t[304]
0 -1.0 1.0	#t[305]
0 -1.0 1.0	#t[306]
0 -1.0 1.0	#t[307]
0 -1.0 1.0	#t[308]
0 -1.0 1.0	#t[309]
0 -1.0 1.0	#t[310]
0 -1.0 1.0	#t[311]
0 -1.0 1.0	#t[312]
0 -1.0 1.0	#t[313]
0 -1.0 1.0	#t[314]
0 -1.0 1.0	#t[315]
0 -1.0 1.0	#t[316]
0 -1.0 1.0	#t[317]
0 -1.0 1.0	#t[318]
0 -1.0 1.0	#t[319]
0 -1.0 1.0	#t[320]
0 -1.0 1.0	#t[321]
0 -1.0 1.0	#t[322]
0 -1.0 1.0	#t[323]
0 -1.0 1.0	#t[324]
0 -1.0 1.0	#t[325]
0 -1.0 1.0	#t[326]
0 -1.0 1.0	#t[327]
0 -1.0 1.0	#t[328]
0 -1.0 1.0	#t[329]
0 -1.0 1.0	#t[330]
0 -1.0 1.0	#t[331]
0 -1.0 1.0	#t[332]
0 -1.0 1.0	#t[333]
0 -1.0 1.0	#t[334]
0 -1.0 1.0	#t[335]
0 -1.0 1.0	#t[336]
0 -1.0 1.0	#t[337]
0 -1.0 1.0	#t[338]
0 -1.0 1.0	#t[339]
0 -1.0 1.0	#t[340]
0 -1.0 1.0	#t[341]
0 -1.0 1.0	#t[342]
0 -1.0 1.0	#t[343]
0 -1.0 1.0	#t[344]
0 -1.0 1.0	#t[345]
0 -1.0 1.0	#t[346]
0 -1.0 1.0	#t[347]
0 -1.0 1.0	#t[348]
0 -1.0 1.0	#t[349]
0 -1.0 1.0	#t[350]
0 -1.0 1.0	#t[351]
0 -1.0 1.0	#t[352]
0 -1.0 1.0	#t[353]
0 -1.0 1.0	#t[354]
0 -1.0 1.0	#t[355]
0 -1.0 1.0	#t[356]
0 -1.0 1.0	#t[357]
0 -1.0 1.0	#t[358]
0 -1.0 1.0	#t[359]
0 -1.0 1.0	#t[360]
0 -1.0 1.0	#t[361]
0 -1.0 1.0	#t[362]
0 -1.0 1.0	#t[363]
0 -1.0 1.0	#t[364]
0 -1.0 1.0	#t[365]
0 -1.0 1.0	#t[366]
0 -1.0 1.0	#t[367]
0 -1.0 1.0	#t[368]
0 -1.0 1.0	#t[369]
0 -1.0 1.0	#t[370]
0 -1.0 1.0	#t[371]
0 -1.0 1.0	#t[372]
0 -1.0 1.0	#t[373]
0 -1.0 1.0	#t[374]
0 -1.0 1.0	#t[375]
0 -1.0 1.0	#t[376]
0 -1.0 1.0	#t[377]
0 -1.0 1.0	#t[378]
0 -1.0 1.0	#t[379]
0 -1.0 1.0	#t[380]
0 -1.0 1.0	#t[381]
0 -1.0 1.0	#t[382]
0 -1.0 1.0	#t[383]
0 -1.0 1.0	#t[384]
0 -1.0 1.0	#t[385]
0 -1.0 1.0	#t[386]
0 -1.0 1.0	#t[387]
0 -1.0 1.0	#t[388]
0 -1.0 1.0	#t[389]
0 -1.0 1.0	#t[390]
0 -1.0 1.0	#t[391]
0 -1.0 1.0	#t[392]
0 -1.0 1.0	#t[393]
0 -1.0 1.0	#t[394]
0 -1.0 1.0	#t[395]
0 -1.0 1.0	#t[396]
0 -1.0 1.0	#t[397]
0 -1.0 1.0	#t[398]
0 -1.0 1.0	#t[399]
0 -1.0 1.0	#t[400]
0 -1.0 1.0	#t[401]
0 -1.0 1.0	#t[402]
0 -1.0 1.0	#t[403]
0 -1.0 1.0	#t[404]
0 -1.0 1.0	#t[405]
0 -1.0 1.0	#t[406]
0 -1.0 1.0	#t[407]
0 -1.0 1.0	#t[408]
0 -1.0 1.0	#t[409]
0 -1.0 1.0	#t[410]
0 -1.0 1.0	#t[411]
0 -1.0 1.0	#t[412]
0 -1.0 1.0	#t[413]
0 -1.0 1.0	#t[414]
0 -1.0 1.0	#t[415]
0 -1.0 1.0	#t[416]
0 -1.0 1.0	#t[417]
0 -1.0 1.0	#t[418]
0 -1.0 1.0	#t[419]
0 -1.0 1.0	#t[420]
0 -1.0 1.0	#t[421]
0 -1.0 1.0	#t[422]
0 -1.0 1.0	#t[423]
0 -1.0 1.0	#t[424]
0 -1.0 1.0	#t[425]
0 -1.0 1.0	#t[426]
0 -1.0 1.0	#t[427]
0 -1.0 1.0	#t[428]
0 -1.0 1.0	#t[429]
0 -1.0 1.0	#t[430]
0 -1.0 1.0	#t[431]
0 -1.0 1.0	#t[432]
0 -1.0 1.0	#t[433]
0 -1.0 1.0	#t[434]
0 -1.0 1.0	#t[435]
0 -1.0 1.0	#t[436]
0 -1.0 1.0	#t[437]
0 -1.0 1.0	#t[438]
0 -1.0 1.0	#t[439]
0 -1.0 1.0	#t[440]
0 -1.0 1.0	#t[441]
0 -1.0 1.0	#t[442]
0 -1.0 1.0	#t[443]
0 -1.0 1.0	#t[444]
0 -1.0 1.0	#t[445]
0 -1.0 1.0	#t[446]
0 -1.0 1.0	#t[447]
0 -1.0 1.0	#t[448]
0 -1.0 1.0	#t[449]
0 -1.0 1.0	#t[450]
0 -1.0 1.0	#t[451]
0 -1.0 1.0	#t[452]
0 -1.0 1.0	#t[453]
0 -1.0 1.0	#t[454]
0 -1.0 1.0	#t[455]
0 -1.0 1.0	#t[456]
0 -1.0 1.0	#t[457]
0 -1.0 1.0	#t[458]
0 -1.0 1.0	#t[459]
0 -1.0 1.0	#t[460]
0 -1.0 1.0	#t[461]
0 -1.0 1.0	#t[462]
0 -1.0 1.0	#t[463]
0 -1.0 1.0	#t[464]
0 -1.0 1.0	#t[465]
0 -1.0 1.0	#t[466]
0 -1.0 1.0	#t[467]
0 -1.0 1.0	#t[468]
0 -1.0 1.0	#t[469]
0 -1.0 1.0	#t[470]
0 -1.0 1.0	#t[471]
0 -1.0 1.0	#t[472]
0 -1.0 1.0	#t[473]
0 -1.0 1.0	#t[474]
0 -1.0 1.0	#t[475]
0 -1.0 1.0	#t[476]
0 -1.0 1.0	#t[477]
0 -1.0 1.0	#t[478]
0 -1.0 1.0	#t[479]
0 -1.0 1.0	#t[480]
0 -1.0 1.0	#t[481]
0 -1.0 1.0	#t[482]
0 -1.0 1.0	#t[483]
0 -1.0 1.0	#t[484]
0 -1.0 1.0	#t[485]
0 -1.0 1.0	#t[486]
0 -1.0 1.0	#t[487]
0 -1.0 1.0	#t[488]
0 -1.0 1.0	#t[489]
0 -1.0 1.0	#t[490]
0 -1.0 1.0	#t[491]
0 -1.0 1.0	#t[492]
0 -1.0 1.0	#t[493]
0 -1.0 1.0	#t[494]
0 -1.0 1.0	#t[495]
0 -1.0 1.0	#t[496]
0 -1.0 1.0	#t[497]
0 -1.0 1.0	#t[498]
0 -1.0 1.0	#t[499]
3	#u[0]
3	#u[1]
3	#u[2]
3	#u[3]
3	#u[4]
3	#u[5]
3	#u[6]
3	#u[7]
3	#u[8]
3	#u[9]
3	#u[10]
3	#u[11]
3	#u[12]
3	#u[13]
3	#u[14]
3	#u[15]
3	#u[16]
3	#u[17]
3	#u[18]
3	#u[19]
3	#u[20]
3	#u[21]
3	#u[22]
3	#u[23]
3	#u[24]
3	#u[25]
3	#u[26]
3	#u[27]
3	#u[28]
3	#u[29]
3	#u[30]
3	#u[31]
3	#u[32]
3	#u[33]
3	#u[34]
3	#u[35]
3	#u[36]
3	#u[37]
3	#u[38]
3	#u[39]
3	#u[40]
3	#u[41]
3	#u[42]
3	#u[43]
3	#u[44]
3	#u[45]
3	#u[46]
3	#u[47]
3	#u[48]
3	#u[49]
3	#u[50]
3	#u[51]
3	#u[52]
3	#u[53]
3	#u[54]
3	#u[55]
3	#u[56]
3	#u[57]
3	#u[58]
3	#u[59]
3	#u[60]
3	#u[61]
3	#u[62]
3	#u[63]
3	#u[64]
3	#u[65]
3	#u[66]
3	#u[67]
3	#u[68]
3	#u[69]
3	#u[70]
3	#u[71]
3	#u[72]
3	#u[73]
3	#u[74]
3	#u[75]
3	#u[76]
3	#u[77]
3	#u[78]
3	#u[79]
3	#u[80]
3	#u[81]
3	#u[82]
3	#u[83]
3	#u[84]
3	#u[85]
3	#u[86]
3	#u[87]
3	#u[88]
3	#u[89]
3	#u[90]
3	#u[91]
3	#u[92]
3	#u[93]
3	#u[94]
3	#u[95]
3	#u[96]
3	#u[97]
3	#u[98]
3	#u[99]
3	#u[100]
3	#u[101]
3	#u[102]
3	#u[103]
3	#u[104]
3	#u[105]
3	#u[106]
3	#u[107]
3	#u[108]
3	#u[109]
3	#u[110]
3	#u[111]
3	#u[112]
3	#u[113]
3	#u[114]
3	#u[115]
3	#u[116]
3	#u[117]
3	#u[118]
3	#u[119]
3	#u[120]
3	#u[121]
3	#u[122]
3	#u[123]
3	#u[124]
3	#u[125]
3	#u[126]
3	#u[127]
3	#u[128]
3	#u[129]
3	#u[130]
3	#u[131]
3	#u[132]
3	#u[133]
3	#u[134]
3	#u[135]
3	#u[136]
3	#u[137]
3	#u[138]
3	#u[139]
3	#u[140]
3	#u[141]
3	#u[142]
3	#u[143]
3	#u[144]
3	#u[145]
3	#u[146]
3	#u[147]
3	#u[148]
3	#u[149]
3	#u[150]
3	#u[151]
3	#u[152]
3	#u[153]
3	#u[154]
3	#u[155]
3	#u[156]
3	#u[157]
3	#u[158]
3	#u[159]
3	#u[160]
3	#u[161]
3	#u[162]
3	#u[163]
3	#u[164]
3	#u[165]
3	#u[166]
3	#u[167]
3	#u[168]
3	#u[169]
3	#u[170]
3	#u[171]
3	#u[172]
3	#u[173]
3	#u[174]
3	#u[175]
3	#u[176]
3	#u[177]
3	#u[178]
3	#u[179]
3	#u[180]
3	#u[181]
3	#u[182]
3	#u[183]
3	#u[184]
3	#u[185]
3	#u[186]
3	#u[187]
3	#u[188]
3	#u[189]
3	#u[190]
3	#u[191]
3	#u[192]
3	#u[193]
3	#u[194]
3	#u[195]
3	#u[196]
3	#u[197]
3	#u[198]
3	#u[199]
3	#u[200]
3	#u[201]
3	#u[202]
3	#u[203]
3	#u[204]
3	#u[205]
3	#u[206]
3	#u[207]
3	#u[208]
3	#u[209]
3	#u[210]
3	#u[211]
3	#u[212]
3	#u[213]
3	#u[214]
3	#u[215]
3	#u[216]
3	#u[217]
3	#u[218]
3	#u[219]
3	#u[220]
3	#u[221]
3	#u[222]
3	#u[223]
3	#u[224]
3	#u[225]
3	#u[226]
3	#u[227]
3	#u[228]
3	#u[229]
3	#u[230]
3	#u[231]
3	#u[232]
3	#u[233]
3	#u[234]
3	#u[235]
3	#u[236]
3	#u[237]
3	#u[238]
3	#u[239]
3	#u[240]
3	#u[241]
3	#u[242]
3	#u[243]
3	#u[244]
3	#u[245]
3	#u[246]
3	#u[247]
3	#u[248]
3	#u[249]
3	#u[250]
3	#u[251]
3	#u[252]
3	#u[253]
3	#u[254]
3	#u[255]
3	#u[256]
3	#u[257]
3	#u[258]
3	#u[259]
3	#u[260]
3	#u[261]
3	#u[262]
3	#u[263]
3	#u[264]
3	#u[265]
3	#u[266]
3	#u[267]
3	#u[268]
3	#u[269]
3	#u[270]
3	#u[271]
3	#u[272]
3	#u[273]
3	#u[274]
3	#u[275]
3	#u[276]
3	#u[277]
3	#u[278]
3	#u[279]
3	#u[280]
3	#u[281]
3	#u[282]
3	#u[283]
3	#u[284]
3	#u[285]
3	#u[286]
3	#u[287]
3	#u[288]
3	#u[289]
3	#u[290]
3	#u[291]
3	#u[292]
3	#u[293]
3	#u[294]
3	#u[295]
3	#u[296]
3	#u[297]
3	#u[298]
3	#u[299]
3	#u[300]
3	#u[301]
3	#u[302]
3	#u[303]
3	#u[304]
3	#u[305]
3	#u[306]
3	#u[307]
3	#u[308]
3	#u[309]
3	#u[310]
3	#u[311]
3	#u[312]
3	#u[313]
3	#u[314]
3	#u[315]
3	#u[316]
3	#u[317]
3	#u[318]
3	#u[319]
3	#u[320]
3	#u[321]
3	#u[322]
3	#u[323]
3	#u[324]
3	#u[325]
3	#u[326]
3	#u[327]
3	#u[328]
3	#u[329]
3	#u[330]
3	#u[331]
3	#u[332]
3	#u[333]
3	#u[334]
3	#u[335]
3	#u[336]
3	#u[337]
3	#u[338]
3	#u[339]
3	#u[340]
3	#u[341]
3	#u[342]
3	#u[343]
3	#u[344]
3	#u[345]
3	#u[346]
3	#u[347]
3	#u[348]
3	#u[349]
3	#u[350]
3	#u[351]
3	#u[352]
3	#u[353]
3	#u[354]
3	#u[355]
3	#u[356]
3	#u[357]
3	#u[358]
3	#u[359]
3	#u[360]
3	#u[361]
3	#u[362]
3	#u[363]
3	#u[364]
3	#u[365]
3	#u[366]
3	#u[367]
3	#u[368]
3	#u[369]
3	#u[370]
3	#u[371]
3	#u[372]
3	#u[373]
3	#u[374]
3	#u[375]
3	#u[376]
3	#u[377]
3	#u[378]
3	#u[379]
3	#u[380]
3	#u[381]
3	#u[382]
3	#u[383]
3	#u[384]
3	#u[385]
3	#u[386]
3	#u[387]
3	#u[388]
3	#u[389]
3	#u[390]
3	#u[391]
3	#u[392]
3	#u[393]
3	#u[394]
3	#u[395]
3	#u[396]
3	#u[397]
3	#u[398]
3	#u[399]
3	#u[400]
3	#u[401]
3	#u[402]
3	#u[403]
3	#u[404]
3	#u[405]
3	#u[406]
3	#u[407]
3	#u[408]
3	#u[409]
3	#u[410]
3	#u[411]
3	#u[412]
3	#u[413]
3	#u[414]
3	#u[415]
3	#u[416]
3	#u[417]
3	#u[418]
3	#u[419]
3	#u[420]
3	#u[421]
3	#u[422]
3	#u[423]
3	#u[424]
3	#u[425]
3	#u[426]
3	#u[427]
3	#u[428]
3	#u[429]
3	#u[430]
3	#u[431]
3	#u[432]
3	#u[433]
3	#u[434]
3	#u[435]
3	#u[436]
3	#u[437]
3	#u[438]
3	#u[439]
3	#u[440]
3	#u[441]
3	#u[442]
3	#u[443]
3	#u[444]
3	#u[445]
3	#u[446]
3	#u[447]
3	#u[448]
3	#u[449]
3	#u[450]
3	#u[451]
3	#u[452]
3	#u[453]
3	#u[454]
3	#u[455]
3	#u[456]
3	#u[457]
3	#u[458]
3	#u[459]
3	#u[460]
3	#u[461]
3	#u[462]
3	#u[463]
3	#u[464]
3	#u[465]
3	#u[466]
3	#u[467]
3	#u[468]
3	#u[469]
3	#u[470]
3	#u[471]
3	#u[472]
3	#u[473]
3	#u[474]
3	#u[475]
3	#u[476]
3	#u[477]
3	#u[478]
3	#u[479]
3	#u[480]
3	#u[481]
3	#u[482]
3	#u[483]
3	#u[484]
3	#u[485]
3	#u[486]
3	#u[487]
3	#u[488]
3	#u[489]
3	#u[490]
3	#u[491]
3	#u[492]
3	#u[493]
3	#u[494]
3	#u[495]
3	#u[496]
3	#u[497]
3	#u[498]
3	#u[499]
3	#u[500]
0 -0.05 0.05	#x[1]
0 -0.05 0.05	#x[2]
0 -0.05 0.05	#x[3]
0 -0.05 0.05	#x[4]
0 -0.05 0.05	#x[5]
0 -0.05 0.05	#x[6]
0 -0.05 0.05	#x[7]
0 -0.05 0.05	#x[8]
0 -0.05 0.05	#x[9]
0 -0.05 0.05	#x[10]
0 -0.05 0.05	#x[11]
0 -0.05 0.05	#x[12]
0 -0.05 0.05	#x[13]
0 -0.05 0.05	#x[14]
0 -0.05 0.05	#x[15]
0 -0.05 0.05	#x[16]
0 -0.05 0.05	#x[17]
0 -0.05 0.05	#x[18]
0 -0.05 0.05	#x[19]
0 -0.05 0.05	#x[20]
0 -0.05 0.05	#x[21]
0 -0.05 0.05	#x[22]
0 -0.05 0.05	#x[23]
0 -0.05 0.05	#x[24]
0 -0.05 0.05	#x[25]
0 -0.05 0.05	#x[26]
0 -0.05 0.05	#x[27]
0 -0.05 0.05	#x[28]
0 -0.05 0.05	#x[29]
0 -0.05 0.05	#x[30]
0 -0.05 0.05	#x[31]
0 -0.05 0.05	#x[32]
0 -0.05 0.05	#x[33]
0 -0.05 0.05	#x[34]
0 -0.05 0.05	#x[35]
0 -0.05 0.05	#x[36]
0 -0.05 0.05	#x[37]
0 -0.05 0.05	#x[38]
0 -0.05 0.05	#x[39]
0 -0.05 0.05	#x[40]
0 -0.05 0.05	#x[41]
0 -0.05 0.05	#x[42]
0 -0.05 0.05	#x[43]
0 -0.05 0.05	#x[44]
0 -0.05 0.05	#x[45]
0 -0.05 0.05	#x[46]
0 -0.05 0.05	#x[47]
0 -0.05 0.05	#x[48]
0 -0.05 0.05	#x[49]
0 -0.05 0.05	#x[50]
0 -0.05 0.05	#x[51]
0 -0.05 0.05	#x[52]
0 -0.05 0.05	#x[53]
0 -0.05 0.05	#x[54]
0 -0.05 0.05	#x[55]
0 -0.05 0.05	#x[56]
0 -0.05 0.05	#x[57]
0 -0.05 0.05	#x[58]
0 -0.05 0.05	#x[59]
0 -0.05 0.05	#x[60]
0 -0.05 0.05	#x[61]
0 -0.05 0.05	#x[62]
0 -0.05 0.05	#x[63]
0 -0.05 0.05	#x[64]
0 -0.05 0.05	#x[65]
0 -0.05 0.05	#x[66]
0 -0.05 0.05	#x[67]
0 -0.05 0.05	#x[68]
0 -0.05 0.05	#x[69]
0 -0.05 0.05	#x[70]
0 -0.05 0.05	#x[71]
0 -0.05 0.05	#x[72]
0 -0.05 0.05	#x[73]
0 -0.05 0.05	#x[74]
0 -0.05 0.05	#x[75]
0 -0.05 0.05	#x[76]
0 -0.05 0.05	#x[77]
0 -0.05 0.05	#x[78]
0 -0.05 0.05	#x[79]
0 -0.05 0.05	#x[80]
0 -0.05 0.05	#x[81]
0 -0.05 0.05	#x[82]
0 -0.05 0.05	#x[83]
0 -0.05 0.05	#x[84]
0 -0.05 0.05	#x[85]
0 -0.05 0.05	#x[86]
0 -0.05 0.05	#x[87]
0 -0.05 0.05	#x[88]
0 -0.05 0.05	#x[89]
0 -0.05 0.05	#x[90]
0 -0.05 0.05	#x[91]
0 -0.05 0.05	#x[92]
0 -0.05 0.05	#x[93]
0 -0.05 0.05	#x[94]
0 -0.05 0.05	#x[95]
0 -0.05 0.05	#x[96]
0 -0.05 0.05	#x[97]
0 -0.05 0.05	#x[98]
0 -0.05 0.05	#x[99]
0 -0.05 0.05	#x[100]
0 -0.05 0.05	#x[101]
0 -0.05 0.05	#x[102]
0 -0.05 0.05	#x[103]
0 -0.05 0.05	#x[104]
0 -0.05 0.05	#x[105]
0 -0.05 0.05	#x[106]
0 -0.05 0.05	#x[107]
0 -0.05 0.05	#x[108]
0 -0.05 0.05	#x[109]
0 -0.05 0.05	#x[110]
0 -0.05 0.05	#x[111]
0 -0.05 0.05	#x[112]
0 -0.05 0.05	#x[113]
0 -0.05 0.05	#x[114]
0 -0.05 0.05	#x[115]
0 -0.05 0.05	#x[116]
0 -0.05 0.05	#x[117]
0 -0.05 0.05	#x[118]
0 -0.05 0.05	#x[119]
0 -0.05 0.05	#x[120]
0 -0.05 0.05	#x[121]
0 -0.05 0.05	#x[122]
0 -0.05 0.05	#x[123]
0 -0.05 0.05	#x[124]
0 -0.05 0.05	#x[125]
0 -0.05 0.05	#x[126]
0 -0.05 0.05	#x[127]
0 -0.05 0.05	#x[128]
0 -0.05 0.05	#x[129]
0 -0.05 0.05	#x[130]
0 -0.05 0.05	#x[131]
0 -0.05 0.05	#x[132]
0 -0.05 0.05	#x[133]
0 -0.05 0.05	#x[134]
0 -0.05 0.05	#x[135]
0 -0.05 0.05	#x[136]
0 -0.05 0.05	#x[137]
0 -0.05 0.05	#x[138]
0 -0.05 0.05	#x[139]
0 -0.05 0.05	#x[140]
0 -0.05 0.05	#x[141]
0 -0.05 0.05	#x[142]
0 -0.05 0.05	#x[143]
0 -0.05 0.05	#x[144]
0 -0.05 0.05	#x[145]
0 -0.05 0.05	#x[146]
0 -0.05 0.05	#x[147]
0 -0.05 0.05	#x[148]
0 -0.05 0.05	#x[149]
0 -0.05 0.05	#x[150]
0 -0.05 0.05	#x[151]
0 -0.05 0.05	#x[152]
0 -0.05 0.05	#x[153]
0 -0.05 0.05	#x[154]
0 -0.05 0.05	#x[155]
0 -0.05 0.05	#x[156]
0 -0.05 0.05	#x[157]
0 -0.05 0.05	#x[158]
0 -0.05 0.05	#x[159]
0 -0.05 0.05	#x[160]
0 -0.05 0.05	#x[161]
0 -0.05 0.05	#x[162]
0 -0.05 0.05	#x[163]
0 -0.05 0.05	#x[164]
0 -0.05 0.05	#x[165]
0 -0.05 0.05	#x[166]
0 -0.05 0.05	#x[167]
0 -0.05 0.05	#x[168]
0 -0.05 0.05	#x[169]
0 -0.05 0.05	#x[170]
0 -0.05 0.05	#x[171]
0 -0.05 0.05	#x[172]
0 -0.05 0.05	#x[173]
0 -0.05 0.05	#x[174]
0 -0.05 0.05	#x[175]
0 -0.05 0.05	#x[176]
0 -0.05 0.05	#x[177]
0 -0.05 0.05	#x[178]
0 -0.05 0.05	#x[179]
0 -0.05 0.05	#x[180]
0 -0.05 0.05	#x[181]
0 -0.05 0.05	#x[182]
0 -0.05 0.05	#x[183]
0 -0.05 0.05	#x[184]
0 -0.05 0.05	#x[185]
0 -0.05 0.05	#x[186]
0 -0.05 0.05	#x[187]
0 -0.05 0.05	#x[188]
0 -0.05 0.05	#x[189]
0 -0.05 0.05	#x[190]
0 -0.05 0.05	#x[191]
0 -0.05 0.05	#x[192]
0 -0.05 0.05	#x[193]
0 -0.05 0.05	#x[194]
0 -0.05 0.05	#x[195]
0 -0.05 0.05	#x[196]
0 -0.05 0.05	#x[197]
0 -0.05 0.05	#x[198]
0 -0.05 0.05	#x[199]
0 -0.05 0.05	#x[200]
0 -0.05 0.05	#x[201]
0 -0.05 0.05	#x[202]
0 -0.05 0.05	#x[203]
0 -0.05 0.05	#x[204]
0 -0.05 0.05	#x[205]
0 -0.05 0.05	#x[206]
0 -0.05 0.05	#x[207]
0 -0.05 0.05	#x[208]
0 -0.05 0.05	#x[209]
0 -0.05 0.05	#x[210]
0 -0.05 0.05	#x[211]
0 -0.05 0.05	#x[212]
0 -0.05 0.05	#x[213]
0 -0.05 0.05	#x[214]
0 -0.05 0.05	#x[215]
0 -0.05 0.05	#x[216]
0 -0.05 0.05	#x[217]
0 -0.05 0.05	#x[218]
0 -0.05 0.05	#x[219]
0 -0.05 0.05	#x[220]
0 -0.05 0.05	#x[221]
0 -0.05 0.05	#x[222]
0 -0.05 0.05	#x[223]
0 -0.05 0.05	#x[224]
0 -0.05 0.05	#x[225]
0 -0.05 0.05	#x[226]
0 -0.05 0.05	#x[227]
0 -0.05 0.05	#x[228]
0 -0.05 0.05	#x[229]
0 -0.05 0.05	#x[230]
0 -0.05 0.05	#x[231]
0 -0.05 0.05	#x[232]
0 -0.05 0.05	#x[233]
0 -0.05 0.05	#x[234]
0 -0.05 0.05	#x[235]
0 -0.05 0.05	#x[236]
0 -0.05 0.05	#x[237]
0 -0.05 0.05	#x[238]
0 -0.05 0.05	#x[239]
0 -0.05 0.05	#x[240]
0 -0.05 0.05	#x[241]
0 -0.05 0.05	#x[242]
0 -0.05 0.05	#x[243]
0 -0.05 0.05	#x[244]
0 -0.05 0.05	#x[245]
0 -0.05 0.05	#x[246]
0 -0.05 0.05	#x[247]
0 -0.05 0.05	#x[248]
0 -0.05 0.05	#x[249]
0 -0.05 0.05	#x[250]
0 -0.05 0.05	#x[251]
0 -0.05 0.05	#x[252]
0 -0.05 0.05	#x[253]
0 -0.05 0.05	#x[254]
0 -0.05 0.05	#x[255]
0 -0.05 0.05	#x[256]
0 -0.05 0.05	#x[257]
0 -0.05 0.05	#x[258]
0 -0.05 0.05	#x[259]
0 -0.05 0.05	#x[260]
0 -0.05 0.05	#x[261]
0 -0.05 0.05	#x[262]
0 -0.05 0.05	#x[263]
0 -0.05 0.05	#x[264]
0 -0.05 0.05	#x[265]
0 -0.05 0.05	#x[266]
0 -0.05 0.05	#x[267]
0 -0.05 0.05	#x[268]
0 -0.05 0.05	#x[269]
0 -0.05 0.05	#x[270]
0 -0.05 0.05	#x[271]
0 -0.05 0.05	#x[272]
0 -0.05 0.05	#x[273]
0 -0.05 0.05	#x[274]
0 -0.05 0.05	#x[275]
0 -0.05 0.05	#x[276]
0 -0.05 0.05	#x[277]
0 -0.05 0.05	#x[278]
0 -0.05 0.05	#x[279]
0 -0.05 0.05	#x[280]
0 -0.05 0.05	#x[281]
0 -0.05 0.05	#x[282]
0 -0.05 0.05	#x[283]
0 -0.05 0.05	#x[284]
0 -0.05 0.05	#x[285]
0 -0.05 0.05	#x[286]
0 -0.05 0.05	#x[287]
0 -0.05 0.05	#x[288]
0 -0.05 0.05	#x[289]
0 -0.05 0.05	#x[290]
0 -0.05 0.05	#x[291]
0 -0.05 0.05	#x[292]
0 -0.05 0.05	#x[293]
0 -0.05 0.05	#x[294]
0 -0.05 0.05	#x[295]
0 -0.05 0.05	#x[296]
0 -0.05 0.05	#x[297]
0 -0.05 0.05	#x[298]
0 -0.05 0.05	#x[299]
0 -0.05 0.05	#x[300]
0 -0.05 0.05	#x[301]
0 -0.05 0.05	#x[302]
0 -0.05 0.05	#x[303]
0 -0.05 0.05	#x[304]
0 -0.05 0.05	#x[305]
0 -0.05 0.05	#x[306]
0 -0.05 0.05	#x[307]
0 -0.05 0.05	#x[308]
0 -0.05 0.05	#x[309]
0 -0.05 0.05	#x[310]
0 -0.05 0.05	#x[311]
0 -0.05 0.05	#x[312]
0 -0.05 0.05	#x[313]
0 -0.05 0.05	#x[314]
0 -0.05 0.05	#x[315]
0 -0.05 0.05	#x[316]
0 -0.05 0.05	#x[317]
0 -0.05 0.05	#x[318]
0 -0.05 0.05	#x[319]
0 -0.05 0.05	#x[320]
0 -0.05 0.05	#x[321]
0 -0.05 0.05	#x[322]
0 -0.05 0.05	#x[323]
0 -0.05 0.05	#x[324]
0 -0.05 0.05	#x[325]
0 -0.05 0.05	#x[326]
0 -0.05 0.05	#x[327]
0 -0.05 0.05	#x[328]
0 -0.05 0.05	#x[329]
0 -0.05 0.05	#x[330]
0 -0.05 0.05	#x[331]
0 -0.05 0.05	#x[332]
0 -0.05 0.05	#x[333]
0 -0.05 0.05	#x[334]
0 -0.05 0.05	#x[335]
0 -0.05 0.05	#x[336]
0 -0.05 0.05	#x[337]
0 -0.05 0.05	#x[338]
0 -0.05 0.05	#x[339]
0 -0.05 0.05	#x[340]
0 -0.05 0.05	#x[341]
0 -0.05 0.05	#x[342]
0 -0.05 0.05	#x[343]
0 -0.05 0.05	#x[344]
0 -0.05 0.05	#x[345]
0 -0.05 0.05	#x[346]
0 -0.05 0.05	#x[347]
0 -0.05 0.05	#x[348]
0 -0.05 0.05	#x[349]
0 -0.05 0.05	#x[350]
0 -0.05 0.05	#x[351]
0 -0.05 0.05	#x[352]
0 -0.05 0.05	#x[353]
0 -0.05 0.05	#x[354]
0 -0.05 0.05	#x[355]
0 -0.05 0.05	#x[356]
0 -0.05 0.05	#x[357]
0 -0.05 0.05	#x[358]
0 -0.05 0.05	#x[359]
0 -0.05 0.05	#x[360]
0 -0.05 0.05	#x[361]
0 -0.05 0.05	#x[362]
0 -0.05 0.05	#x[363]
0 -0.05 0.05	#x[364]
0 -0.05 0.05	#x[365]
0 -0.05 0.05	#x[366]
0 -0.05 0.05	#x[367]
0 -0.05 0.05	#x[368]
0 -0.05 0.05	#x[369]
0 -0.05 0.05	#x[370]
0 -0.05 0.05	#x[371]
0 -0.05 0.05	#x[372]
0 -0.05 0.05	#x[373]
0 -0.05 0.05	#x[374]
0 -0.05 0.05	#x[375]
0 -0.05 0.05	#x[376]
0 -0.05 0.05	#x[377]
0 -0.05 0.05	#x[378]
0 -0.05 0.05	#x[379]
0 -0.05 0.05	#x[380]
0 -0.05 0.05	#x[381]
0 -0.05 0.05	#x[382]
0 -0.05 0.05	#x[383]
0 -0.05 0.05	#x[384]
0 -0.05 0.05	#x[385]
0 -0.05 0.05	#x[386]
0 -0.05 0.05	#x[387]
0 -0.05 0.05	#x[388]
0 -0.05 0.05	#x[389]
0 -0.05 0.05	#x[390]
0 -0.05 0.05	#x[391]
0 -0.05 0.05	#x[392]
0 -0.05 0.05	#x[393]
0 -0.05 0.05	#x[394]
0 -0.05 0.05	#x[395]
0 -0.05 0.05	#x[396]
0 -0.05 0.05	#x[397]
0 -0.05 0.05	#x[398]
0 -0.05 0.05	#x[399]
0 -0.05 0.05	#x[400]
0 -0.05 0.05	#x[401]
0 -0.05 0.05	#x[402]
0 -0.05 0.05	#x[403]
0 -0.05 0.05	#x[404]
0 -0.05 0.05	#x[405]
0 -0.05 0.05	#x[406]
0 -0.05 0.05	#x[407]
0 -0.05 0.05	#x[408]
0 -0.05 0.05	#x[409]
0 -0.05 0.05	#x[410]
0 -0.05 0.05	#x[411]
0 -0.05 0.05	#x[412]
0 -0.05 0.05	#x[413]
0 -0.05 0.05	#x[414]
0 -0.05 0.05	#x[415]
0 -0.05 0.05	#x[416]
0 -0.05 0.05	#x[417]
0 -0.05 0.05	#x[418]
0 -0.05 0.05	#x[419]
0 -0.05 0.05	#x[420]
0 -0.05 0.05	#x[421]
0 -0.05 0.05	#x[422]
0 -0.05 0.05	#x[423]
0 -0.05 0.05	#x[424]
0 -0.05 0.05	#x[425]
0 -0.05 0.05	#x[426]
0 -0.05 0.05	#x[427]
0 -0.05 0.05	#x[428]
0 -0.05 0.05	#x[429]
0 -0.05 0.05	#x[430]
0 -0.05 0.05	#x[431]
0 -0.05 0.05	#x[432]
0 -0.05 0.05	#x[433]
0 -0.05 0.05	#x[434]
0 -0.05 0.05	#x[435]
0 -0.05 0.05	#x[436]
0 -0.05 0.05	#x[437]
0 -0.05 0.05	#x[438]
0 -0.05 0.05	#x[439]
0 -0.05 0.05	#x[440]
0 -0.05 0.05	#x[441]
0 -0.05 0.05	#x[442]
0 -0.05 0.05	#x[443]
0 -0.05 0.05	#x[444]
0 -0.05 0.05	#x[445]
0 -0.05 0.05	#x[446]
0 -0.05 0.05	#x[447]
0 -0.05 0.05	#x[448]
0 -0.05 0.05	#x[449]
0 -0.05 0.05	#x[450]
0 -0.05 0.05	#x[451]
0 -0.05 0.05	#x[452]
0 -0.05 0.05	#x[453]
0 -0.05 0.05	#x[454]
0 -0.05 0.05	#x[455]
0 -0.05 0.05	#x[456]
0 -0.05 0.05	#x[457]
0 -0.05 0.05	#x[458]
0 -0.05 0.05	#x[459]
0 -0.05 0.05	#x[460]
0 -0.05 0.05	#x[461]
0 -0.05 0.05	#x[462]
0 -0.05 0.05	#x[463]
0 -0.05 0.05	#x[464]
0 -0.05 0.05	#x[465]
0 -0.05 0.05	#x[466]
0 -0.05 0.05	#x[467]
0 -0.05 0.05	#x[468]
0 -0.05 0.05	#x[469]
0 -0.05 0.05	#x[470]
0 -0.05 0.05	#x[471]
0 -0.05 0.05	#x[472]
0 -0.05 0.05	#x[473]
0 -0.05 0.05	#x[474]
0 -0.05 0.05	#x[475]
0 -0.05 0.05	#x[476]
0 -0.05 0.05	#x[477]
0 -0.05 0.05	#x[478]
0 -0.05 0.05	#x[479]
0 -0.05 0.05	#x[480]
0 -0.05 0.05	#x[481]
0 -0.05 0.05	#x[482]
0 -0.05 0.05	#x[483]
0 -0.05 0.05	#x[484]
0 -0.05 0.05	#x[485]
0 -0.05 0.05	#x[486]
0 -0.05 0.05	#x[487]
0 -0.05 0.05	#x[488]
0 -0.05 0.05	#x[489]
0 -0.05 0.05	#x[490]
0 -0.05 0.05	#x[491]
0 -0.05 0.05	#x[492]
0 -0.05 0.05	#x[493]
0 -0.05 0.05	#x[494]
0 -0.05 0.05	#x[495]
0 -0.05 0.05	#x[496]
0 -0.05 0.05	#x[497]
0 -0.05 0.05	#x[498]
0 -0.05 0.05	#x[499]
k1498	#intermediate Jacobian column lengths
4
8
12
16
20
24
28
32
36
40
44
48
52
56
60
64
68
72
76
80
84
88
92
96
100
104
108
112
116
120
124
128
132
136
140
144
148
152
156
160
164
168
172
176
180
184
188
192
196
200
204
208
212
216
220
224
228
232
236
240
244
248
252
256
260
264
268
272
276
280
284
288
292
296
300
304
308
312
316
320
324
328
332
336
340
344
348
352
356
360
364
368
372
376
380
384
388
392
396
400
404
408
412
416
420
424
428
432
436
440
444
448
452
456
460
464
468
472
476
480
484
488
492
496
500
504
508
512
516
520
524
528
532
536
540
544
548
552
556
560
564
568
572
576
580
584
588
592
596
600
604
608
612
616
620
624
628
632
636
640
644
648
652
656
660
664
668
672
676
680
684
688
692
696
700
704
708
712
716
720
724
728
732
736
740
744
748
752
756
760
764
768
772
776
780
784
788
792
796
800
804
808
812
816
820
824
828
832
836
840
844
848
852
856
860
864
868
872
876
880
884
888
892
896
900
904
908
912
916
920
924
928
932
936
940
944
948
952
956
960
964
968
972
976
980
984
988
992
996
1000
1004
1008
1012
1016
1020
1024
1028
1032
1036
1040
1044
1048
1052
1056
1060
1064
1068
1072
1076
1080
1084
1088
1092
1096
1100
1104
1108
1112
1116
1120
1124
1128
1132
1136
1140
1144
1148
1152
1156
1160
1164
1168
1172
1176
1180
1184
1188
1192
1196
1200
1204
1208
1212
1216
1220
1224
1228
1232
1236
1240
1244
1248
1252
1256
1260
1264
1268
1272
1276
1280
1284
1288
1292
1296
1300
1304
1308
1312
1316
1320
1324
1328
1332
1336
1340
1344
1348
1352
1356
1360
1364
1368
1372
1376
1380
1384
1388
1392
1396
1400
1404
1408
1412
1416
1420
1424
1428
1432
1436
1440
1444
1448
1452
1456
1460
1464
1468
1472
1476
1480
1484
1488
1492
1496
1500
1504
1508
1512
1516
1520
1524
1528
1532
1536
1540
1544
1548
1552
1556
1560
1564
1568
1572
1576
1580
1584
1588
1592
1596
1600
1604
1608
1612
1616
1620
1624
1628
1632
1636
1640
1644
1648
1652
1656
1660
1664
1668
1672
1676
1680
1684
1688
1692
1696
1700
1704
1708
1712
1716
1720
1724
1728
1732
1736
1740
1744
1748
1752
1756
1760
1764
1768
1772
1776
1780
1784
1788
1792
1796
1800
1804
1808
1812
1816
1820
1824
1828
1832
1836
1840
1844
1848
1852
1856
1860
1864
1868
1872
1876
1880
1884
1888
1892
1896
1900
1904
1908
1912
1916
1920
1924
1928
1932
1936
1940
1944
1948
1952
1956
1960
1964
1968
1972
1976
1980
1984
1988
1992
1996
1997
1999
2001
2003
2005
2007
2009
2011
2013
2015
2017
2019
2021
2023
2025
2027
2029
2031
2033
2035
2037
2039
2041
2043
2045
2047
2049
2051
2053
2055
2057
2059
2061
2063
2065
2067
2069
2071
2073
2075
2077
2079
2081
2083
2085
2087
2089
2091
2093
2095
2097
2099
2101
2103
2105
2107
2109
2111
2113
2115
2117
2119
2121
2123
2125
2127
2129
2131
2133
2135
2137
2139
2141
2143
2145
2147
2149
2151
2153
2155
2157
2159
2161
2163
2165
2167
2169
2171
2173
2175
2177
2179
2181
2183
2185
2187
2189
2191
2193
2195
2197
2199
2201
2203
2205
2207
2209
2211
2213
2215
2217
2219
2221
2223
2225
2227
2229
2231
2233
2235
2237
2239
2241
2243
2245
2247
2249
2251
2253
2255
2257
2259
2261
2263
2265
2267
2269
2271
2273
2275
2277
2279
2281
2283
2285
2287
2289
2291
2293
2295
2297
2299
2301
2303
2305
2307
2309
2311
2313
2315
2317
2319
2321
2323
2325
2327
2329
2331
2333
2335
2337
2339
2341
2343
2345
2347
2349
2351
2353
2355
2357
2359
2361
2363
2365
2367
2369
2371
2373
2375
2377
2379
2381
2383
2385
2387
2389
2391
2393
2395
2397
2399
2401
2403
2405
2407
2409
2411
2413
2415
2417
2419
2421
2423
2425
2427
2429
2431
2433
2435
2437
2439
2441
2443
2445
2447
2449
2451
2453
2455
2457
2459
2461
2463
2465
2467
2469
2471
2473
2475
2477
2479
2481
2483
2485
2487
2489
2491
2493
2495
2497
2499
2501
2503
2505
2507
2509
2511
2513
2515
2517
2519
2521
2523
2525
2527
2529
2531
2533
2535
2537
2539
2541
2543
2545
2547
2549
2551
2553
2555
2557
2559
2561
2563
2565
2567
2569
2571
2573
2575
2577
2579
2581
2583
2585
2587
2589
2591
2593
2595
2597
2599
2601
2603
2605
2607
2609
2611
2613
2615
2617
2619
2621
2623
2625
2627
2629
2631
2633
2635
2637
2639
2641
2643
2645
2647
2649
2651
2653
2655
2657
2659
2661
2663
2665
2667
2669
2671
2673
2675
2677
2679
2681
2683
2685
2687
2689
2691
2693
2695
2697
2699
2701
2703
2705
2707
2709
2711
2713
2715
2717
2719
2721
2723
2725
2727
2729
2731
2733
2735
2737
2739
2741
2743
2745
2747
2749
2751
2753
2755
2757
2759
2761
2763
2765
2767
2769
2771
2773
2775
2777
2779
2781
2783
2785
2787
2789
2791
2793
2795
2797
2799
2801
2803
2805
2807
2809
2811
2813
2815
2817
2819
2821
2823
2825
2827
2829
2831
2833
2835
2837
2839
2841
2843
2845
2847
2849
2851
2853
2855
2857
2859
2861
2863
2865
2867
2869
2871
2873
2875
2877
2879
2881
2883
2885
2887
2889
2891
2893
2895
2897
2899
2901
2903
2905
2907
2909
2911
2913
2915
2917
2919
2921
2923
2925
2927
2929
2931
2933
2935
2937
2939
2941
2943
2945
2947
2949
2951
2953
2955
2957
2959
2961
2963
2965
2967
2969
2971
2973
2975
2977
2979
2981
2983
2985
2987
2989
2991
2993
2995
2996
2998
3000
3002
3004
3006
3008
3010
3012
3014
3016
3018
3020
3022
3024
3026
3028
3030
3032
3034
3036
3038
3040
3042
3044
3046
3048
3050
3052
3054
3056
3058
3060
3062
3064
3066
3068
3070
3072
3074
3076
3078
3080
3082
3084
3086
3088
3090
3092
3094
3096
3098
3100
3102
3104
3106
3108
3110
3112
3114
3116
3118
3120
3122
3124
3126
3128
3130
3132
3134
3136
3138
3140
3142
3144
3146
3148
3150
3152
3154
3156
3158
3160
3162
3164
3166
3168
3170
3172
3174
3176
3178
3180
3182
3184
3186
3188
3190
3192
3194
3196
3198
3200
3202
3204
3206
3208
3210
3212
3214
3216
3218
3220
3222
3224
3226
3228
3230
3232
3234
3236
3238
3240
3242
3244
3246
3248
3250
3252
3254
3256
3258
3260
3262
3264
3266
3268
3270
3272
3274
3276
3278
3280
3282
3284
3286
3288
3290
3292
3294
3296
3298
3300
3302
3304
3306
3308
3310
3312
3314
3316
3318
3320
3322
3324
3326
3328
3330
3332
3334
3336
3338
3340
3342
3344
3346
3348
3350
3352
3354
3356
3358
3360
3362
3364
3366
3368
3370
3372
3374
3376
3378
3380
3382
3384
3386
3388
3390
3392
3394
3396
3398
3400
3402
3404
3406
3408
3410
3412
3414
3416
3418
3420
3422
3424
3426
3428
3430
3432
3434
3436
3438
3440
3442
3444
3446
3448
3450
3452
3454
3456
3458
3460
3462
3464
3466
3468
3470
3472
3474
3476
3478
3480
3482
3484
3486
3488
3490
3492
3494
3496
3498
3500
3502
3504
3506
3508
3510
3512
3514
3516
3518
3520
3522
3524
3526
3528
3530
3532
3534
3536
3538
3540
3542
3544
3546
3548
3550
3552
3554
3556
3558
3560
3562
3564
3566
3568
3570
3572
3574
3576
3578
3580
3582
3584
3586
3588
3590
3592
3594
3596
3598
3600
3602
3604
3606
3608
3610
3612
3614
3616
3618
3620
3622
3624
3626
3628
3630
3632
3634
3636
3638
3640
3642
3644
3646
3648
3650
3652
3654
3656
3658
3660
3662
3664
3666
3668
3670
3672
3674
3676
3678
3680
3682
3684
3686
3688
3690
3692
3694
3696
3698
3700
3702
3704
3706
3708
3710
3712
3714
3716
3718
3720
3722
3724
3726
3728
3730
3732
3734
3736
3738
3740
3742
3744
3746
3748
3750
3752
3754
3756
3758
3760
3762
3764
3766
3768
3770
3772
3774
3776
3778
3780
3782
3784
3786
3788
3790
3792
3794
3796
3798
3800
3802
3804
3806
3808
3810
3812
3814
3816
3818
3820
3822
3824
3826
3828
3830
3832
3834
3836
3838
3840
3842
3844
3846
3848
3850
3852
3854
3856
3858
3860
3862
3864
3866
3868
3870
3872
3874
3876
3878
3880
3882
3884
3886
3888
3890
3892
3894
3896
3898
3900
3902
3904
3906
3908
3910
3912
3914
3916
3918
3920
3922
3924
3926
3928
3930
3932
3934
3936
3938
3940
3942
3944
3946
3948
3950
3952
3954
3956
3958
3960
3962
3964
3966
3968
3970
3972
3974
3976
3978
3980
3982
3984
3986
3988
3990
3992
J0 2	#cons1[0]
0 0
1000 1
J1 4	#cons1[1]
0 0
1 0
1000 -1
1001 1
J2 4	#cons1[2]
1 0
2 0
1001 -1
1002 1
J3 4	#cons1[3]
2 0
3 0
1002 -1
1003 1
J4 4	#cons1[4]
3 0
4 0
1003 -1
1004 1
J5 4	#cons1[5]
4 0
5 0
1004 -1
1005 1
J6 4	#cons1[6]
5 0
6 0
1005 -1
1006 1
J7 4	#cons1[7]
6 0
7 0
1006 -1
1007 1
J8 4	#cons1[8]
7 0
8 0
1007 -1
1008 1
J9 4	#cons1[9]
8 0
9 0
1008 -1
1009 1
J10 4	#cons1[10]
9 0
10 0
1009 -1
1010 1
J11 4	#cons1[11]
10 0
11 0
1010 -1
1011 1
J12 4	#cons1[12]
11 0
12 0
1011 -1
1012 1
J13 4	#cons1[13]
12 0
13 0
1012 -1
1013 1
J14 4	#cons1[14]
13 0
14 0
1013 -1
1014 1
J15 4	#cons1[15]
14 0
15 0
1014 -1
1015 1
J16 4	#cons1[16]
15 0
16 0
1015 -1
1016 1
J17 4	#cons1[17]
16 0
17 0
1016 -1
1017 1
J18 4	#cons1[18]
17 0
18 0
1017 -1
1018 1
J19 4	#cons1[19]
18 0
19 0
1018 -1
1019 1
J20 4	#cons1[20]
19 0
20 0
1019 -1
1020 1
J21 4	#cons1[21]
20 0
21 0
1020 -1
1021 1
J22 4	#cons1[22]
21 0
22 0
1021 -1
1022 1
J23 4	#cons1[23]
22 0
23 0
1022 -1
1023 1
J24 4	#cons1[24]
23 0
24 0
1023 -1
1024 1
J25 4	#cons1[25]
24 0
25 0
1024 -1
1025 1
J26 4	#cons1[26]
25 0
26 0
1025 -1
1026 1
J27 4	#cons1[27]
26 0
27 0
1026 -1
1027 1
J28 4	#cons1[28]
27 0
28 0
1027 -1
1028 1
J29 4	#cons1[29]
28 0
29 0
1028 -1
1029 1
J30 4	#cons1[30]
29 0
30 0
1029 -1
1030 1
J31 4	#cons1[31]
30 0
31 0
1030 -1
1031 1
J32 4	#cons1[32]
31 0
32 0
1031 -1
1032 1
J33 4	#cons1[33]
32 0
33 0
1032 -1
1033 1
J34 4	#cons1[34]
33 0
34 0
1033 -1
1034 1
J35 4	#cons1[35]
34 0
35 0
1034 -1
1035 1
J36 4	#cons1[36]
35 0
36 0
1035 -1
1036 1
J37 4	#cons1[37]
36 0
37 0
1036 -1
1037 1
J38 4	#cons1[38]
37 0
38 0
1037 -1
1038 1
J39 4	#cons1[39]
38 0
39 0
1038 -1
1039 1
J40 4	#cons1[40]
39 0
40 0
1039 -1
1040 1
J41 4	#cons1[41]
40 0
41 0
1040 -1
1041 1
J42 4	#cons1[42]
41 0
42 0
1041 -1
1042 1
J43 4	#cons1[43]
42 0
43 0
1042 -1
1043 1
J44 4	#cons1[44]
43 0
44 0
1043 -1
1044 1
J45 4	#cons1[45]
44 0
45 0
1044 -1
1045 1
J46 4	#cons1[46]
45 0
46 0
1045 -1
1046 1
J47 4	#cons1[47]
46 0
47 0
1046 -1
1047 1
J48 4	#cons1[48]
47 0
48 0
1047 -1
1048 1
J49 4	#cons1[49]
48 0
49 0
1048 -1
1049 1
J50 4	#cons1[50]
49 0
50 0
1049 -1
1050 1
J51 4	#cons1[51]
50 0
51 0
1050 -1
1051 1
J52 4	#cons1[52]
51 0
52 0
1051 -1
1052 1
J53 4	#cons1[53]
52 0
53 0
1052 -1
1053 1
J54 4	#cons1[54]
53 0
54 0
1053 -1
1054 1
J55 4	#cons1[55]
54 0
55 0
1054 -1
1055 1
J56 4	#cons1[56]
55 0
56 0
1055 -1
1056 1
J57 4	#cons1[57]
56 0
57 0
1056 -1
1057 1
J58 4	#cons1[58]
57 0
58 0
1057 -1
1058 1
J59 4	#cons1[59]
58 0
59 0
1058 -1
1059 1
J60 4	#cons1[60]
59 0
60 0
1059 -1
1060 1
J61 4	#cons1[61]
60 0
61 0
1060 -1
1061 1
J62 4	#cons1[62]
61 0
62 0
1061 -1
1062 1
J63 4	#cons1[63]
62 0
63 0
1062 -1
1063 1
J64 4	#cons1[64]
63 0
64 0
1063 -1
1064 1
J65 4	#cons1[65]
64 0
65 0
1064 -1
1065 1
J66 4	#cons1[66]
65 0
66 0
1065 -1
1066 1
J67 4	#cons1[67]
66 0
67 0
1066 -1
1067 1
J68 4	#cons1[68]
67 0
68 0
1067 -1
1068 1
J69 4	#cons1[69]
68 0
69 0
1068 -1
1069 1
J70 4	#cons1[70]
69 0
70 0
1069 -1
1070 1
J71 4	#cons1[71]
70 0
71 0
1070 -1
1071 1
J72 4	#cons1[72]
71 0
72 0
1071 -1
1072 1
J73 4	#cons1[73]
72 0
73 0
1072 -1
1073 1
J74 4	#cons1[74]
73 0
74 0
1073 -1
1074 1
J75 4	#cons1[75]
74 0
75 0
1074 -1
1075 1
J76 4	#cons1[76]
75 0
76 0
1075 -1
1076 1
J77 4	#cons1[77]
76 0
77 0
1076 -1
1077 1
J78 4	#cons1[78]
77 0
78 0
1077 -1
1078 1
J79 4	#cons1[79]
78 0
79 0
1078 -1
1079 1
J80 4	#cons1[80]
79 0
80 0
1079 -1
1080 1
J81 4	#cons1[81]
80 0
81 0
1080 -1
1081 1
J82 4	#cons1[82]
81 0
82 0
1081 -1
1082 1
J83 4	#cons1[83]
82 0
83 0
1082 -1
1083 1
J84 4	#cons1[84]
83 0
84 0
1083 -1
1084 1
J85 4	#cons1[85]
84 0
85 0
1084 -1
1085 1
J86 4	#cons1[86]
85 0
86 0
1085 -1
1086 1
J87 4	#cons1[87]
86 0
87 0
1086 -1
1087 1
J88 4	#cons1[88]
87 0
88 0
1087 -1
1088 1
J89 4	#cons1[89]
88 0
89 0
1088 -1
1089 1
J90 4	#cons1[90]
89 0
90 0
1089 -1
1090 1
J91 4	#cons1[91]
90 0
91 0
1090 -1
1091 1
J92 4	#cons1[92]
91 0
92 0
1091 -1
1092 1
J93 4	#cons1[93]
92 0
93 0
1092 -1
1093 1
J94 4	#cons1[94]
93 0
94 0
1093 -1
1094 1
J95 4	#cons1[95]
94 0
95 0
1094 -1
1095 1
J96 4	#cons1[96]
95 0
96 0
1095 -1
1096 1
J97 4	#cons1[97]
96 0
97 0
1096 -1
1097 1
J98 4	#cons1[98]
97 0
98 0
1097 -1
1098 1
J99 4	#cons1[99]
98 0
99 0
1098 -1
1099 1
J100 4	#cons1[100]
99 0
100 0
1099 -1
1100 1
J101 4	#cons1[101]
100 0
101 0
1100 -1
1101 1
J102 4	#cons1[102]
101 0
102 0
1101 -1
1102 1
J103 4	#cons1[103]
102 0
103 0
1102 -1
1103 1
J104 4	#cons1[104]
103 0
104 0
1103 -1
1104 1
J105 4	#cons1[105]
104 0
105 0
1104 -1
1105 1
J106 4	#cons1[106]
105 0
106 0
1105 -1
1106 1
J107 4	#cons1[107]
106 0
107 0
1106 -1
1107 1
J108 4	#cons1[108]
107 0
108 0
1107 -1
1108 1
J109 4	#cons1[109]
108 0
109 0
1108 -1
1109 1
J110 4	#cons1[110]
109 0
110 0
1109 -1
1110 1
J111 4	#cons1[111]
110 0
111 0
1110 -1
1111 1
J112 4	#cons1[112]
111 0
112 0
1111 -1
1112 1
J113 4	#cons1[113]
112 0
113 0
1112 -1
1113 1
J114 4	#cons1[114]
113 0
114 0
1113 -1
1114 1
J115 4	#cons1[115]
114 0
115 0
1114 -1
1115 1
J116 4	#cons1[116]
115 0
116 0
1115 -1
1116 1
J117 4	#cons1[117]
116 0
117 0
1116 -1
1117 1
J118 4	#cons1[118]
117 0
118 0
1117 -1
1118 1
J119 4	#cons1[119]
118 0
119 0
1118 -1
1119 1
J120 4	#cons1[120]
119 0
120 0
1119 -1
1120 1
J121 4	#cons1[121]
120 0
121 0
1120 -1
1121 1
J122 4	#cons1[122]
121 0
122 0
1121 -1
1122 1
J123 4	#cons1[123]
122 0
123 0
1122 -1
1123 1
J124 4	#cons1[124]
123 0
124 0
1123 -1
1124 1
J125 4	#cons1[125]
124 0
125 0
1124 -1
1125 1
J126 4	#cons1[126]
125 0
126 0
1125 -1
1126 1
J127 4	#cons1[127]
126 0
127 0
1126 -1
1127 1
J128 4	#cons1[128]
127 0
128 0
1127 -1
1128 1
J129 4	#cons1[129]
128 0
129 0
1128 -1
1129 1
J130 4	#cons1[130]
129 0
130 0
1129 -1
1130 1
J131 4	#cons1[131]
130 0
131 0
1130 -1
1131 1
J132 4	#cons1[132]
131 0
132 0
1131 -1
1132 1
J133 4	#cons1[133]
132 0
133 0
1132 -1
1133 1
J134 4	#cons1[134]
133 0
134 0
1133 -1
1134 1
J135 4	#cons1[135]
134 0
135 0
1134 -1
1135 1
J136 4	#cons1[136]
135 0
136 0
1135 -1
1136 1
J137 4	#cons1[137]
136 0
137 0
1136 -1
1137 1
J138 4	#cons1[138]
137 0
138 0
1137 -1
1138 1
J139 4	#cons1[139]
138 0
139 0
1138 -1
1139 1
J140 4	#cons1[140]
139 0
140 0
1139 -1
1140 1
J141 4	#cons1[141]
140 0
141 0
1140 -1
1141 1
J142 4	#cons1[142]
141 0
142 0
1141 -1
1142 1
J143 4	#cons1[143]
142 0
143 0
1142 -1
1143 1
J144 4	#cons1[144]
143 0
144 0
1143 -1
1144 1
J145 4	#cons1[145]
144 0
145 0
1144 -1
1145 1
J146 4	#cons1[146]
145 0
146 0
1145 -1
1146 1
J147 4	#cons1[147]
146 0
147 0
1146 -1
1147 1
J148 4	#cons1[148]
147 0
148 0
1147 -1
1148 1
J149 4	#cons1[149]
148 0
149 0
1148 -1
1149 1
J150 4	#cons1[150]
149 0
150 0
1149 -1
1150 1
J151 4	#cons1[151]
150 0
151 0
1150 -1
1151 1
J152 4	#cons1[152]
151 0
152 0
1151 -1
1152 1
J153 4	#cons1[153]
152 0
153 0
1152 -1
1153 1
J154 4	#cons1[154]
153 0
154 0
1153 -1
1154 1
J155 4	#cons1[155]
154 0
155 0
1154 -1
1155 1
J156 4	#cons1[156]
155 0
156 0
1155 -1
1156 1
J157 4	#cons1[157]
156 0
157 0
1156 -1
1157 1
J158 4	#cons1[158]
157 0
158 0
1157 -1
1158 1
J159 4	#cons1[159]
158 0
159 0
1158 -1
1159 1
J160 4	#cons1[160]
159 0
160 0
1159 -1
1160 1
J161 4	#cons1[161]
160 0
161 0
1160 -1
1161 1
J162 4	#cons1[162]
161 0
162 0
1161 -1
1162 1
J163 4	#cons1[163]
162 0
163 0
1162 -1
1163 1
J164 4	#cons1[164]
163 0
164 0
1163 -1
1164 1
J165 4	#cons1[165]
164 0
165 0
1164 -1
1165 1
J166 4	#cons1[166]
165 0
166 0
1165 -1
1166 1
J167 4	#cons1[167]
166 0
167 0
1166 -1
1167 1
J168 4	#cons1[168]
167 0
168 0
1167 -1
1168 1
J169 4	#cons1[169]
168 0
169 0
1168 -1
1169 1
J170 4	#cons1[170]
169 0
170 0
1169 -1
1170 1
J171 4	#cons1[171]
170 0
171 0
1170 -1
1171 1
J172 4	#cons1[172]
171 0
172 0
1171 -1
1172 1
J173 4	#cons1[173]
172 0
173 0
1172 -1
1173 1
J174 4	#cons1[174]
173 0
174 0
1173 -1
1174 1
J175 4	#cons1[175]
174 0
175 0
1174 -1
1175 1
J176 4	#cons1[176]
175 0
176 0
1175 -1
1176 1
J177 4	#cons1[177]
176 0
177 0
1176 -1
1177 1
J178 4	#cons1[178]
177 0
178 0
1177 -1
1178 1
J179 4	#cons1[179]
178 0
179 0
1178 -1
1179 1
J180 4	#cons1[180]
179 0
180 0
1179 -1
1180 1
J181 4	#cons1[181]
180 0
181 0
1180 -1
1181 1
J182 4	#cons1[182]
181 0
182 0
1181 -1
1182 1
J183 4	#cons1[183]
182 0
183 0
1182 -1
1183 1
J184 4	#cons1[184]
183 0
184 0
1183 -1
1184 1
J185 4	#cons1[185]
184 0
185 0
1184 -1
1185 1
J186 4	#cons1[186]
185 0
186 0
1185 -1
1186 1
J187 4	#cons1[187]
186 0
187 0
1186 -1
1187 1
J188 4	#cons1[188]
187 0
188 0
1187 -1
1188 1
J189 4	#cons1[189]
188 0
189 0
1188 -1
1189 1
J190 4	#cons1[190]
189 0
190 0
1189 -1
1190 1
J191 4	#cons1[191]
190 0
191 0
1190 -1
1191 1
J192 4	#cons1[192]
191 0
192 0
1191 -1
1192 1
J193 4	#cons1[193]
192 0
193 0
1192 -1
1193 1
J194 4	#cons1[194]
193 0
194 0
1193 -1
1194 1
J195 4	#cons1[195]
194 0
195 0
1194 -1
1195 1
J196 4	#cons1[196]
195 0
196 0
1195 -1
1196 1
J197 4	#cons1[197]
196 0
197 0
1196 -1
1197 1
J198 4	#cons1[198]
197 0
198 0
1197 -1
1198 1
J199 4	#cons1[199]
198 0
199 0
1198 -1
1199 1
J200 4	#cons1[200]
199 0
200 0
1199 -1
1200 1
J201 4	#cons1[201]
200 0
201 0
1200 -1
1201 1
J202 4	#cons1[202]
201 0
202 0
1201 -1
1202 1
J203 4	#cons1[203]
202 0
203 0
1202 -1
1203 1
J204 4	#cons1[204]
203 0
204 0
1203 -1
1204 1
J205 4	#cons1[205]
204 0
205 0
1204 -1
1205 1
J206 4	#cons1[206]
205 0
206 0
1205 -1
1206 1
J207 4	#cons1[207]
206 0
207 0
1206 -1
1207 1
J208 4	#cons1[208]
207 0
208 0
1207 -1
1208 1
J209 4	#cons1[209]
208 0
209 0
1208 -1
1209 1
J210 4	#cons1[210]
209 0
210 0
1209 -1
1210 1
J211 4	#cons1[211]
210 0
211 0
1210 -1
1211 1
J212 4	#cons1[212]
211 0
212 0
1211 -1
1212 1
J213 4	#cons1[213]
212 0
213 0
1212 -1
1213 1
J214 4	#cons1[214]
213 0
214 0
1213 -1
1214 1
J215 4	#cons1[215]
214 0
215 0
1214 -1
1215 1
J216 4	#cons1[216]
215 0
216 0
1215 -1
1216 1
J217 4	#cons1[217]
216 0
217 0
1216 -1
1217 1
J218 4	#cons1[218]
217 0
218 0
1217 -1
1218 1
J219 4	#cons1[219]
218 0
219 0
1218 -1
1219 1
J220 4	#cons1[220]
219 0
220 0
1219 -1
1220 1
J221 4	#cons1[221]
220 0
221 0
1220 -1
1221 1
J222 4	#cons1[222]
221 0
222 0
1221 -1
1222 1
J223 4	#cons1[223]
222 0
223 0
1222 -1
1223 1
J224 4	#cons1[224]
223 0
224 0
1223 -1
1224 1
J225 4	#cons1[225]
224 0
225 0
1224 -1
1225 1
J226 4	#cons1[226]
225 0
226 0
1225 -1
1226 1
J227 4	#cons1[227]
226 0
227 0
1226 -1
1227 1
J228 4	#cons1[228]
227 0
228 0
1227 -1
1228 1
J229 4	#cons1[229]
228 0
229 0
1228 -1
1229 1
J230 4	#cons1[230]
229 0
230 0
1229 -1
1230 1
J231 4	#cons1[231]
230 0
231 0
1230 -1
1231 1
J232 4	#cons1[232]
231 0
232 0
1231 -1
1232 1
J233 4	#cons1[233]
232 0
233 0
1232 -1
1233 1
J234 4	#cons1[234]
233 0
234 0
1233 -1
1234 1
J235 4	#cons1[235]
234 0
235 0
1234 -1
1235 1
J236 4	#cons1[236]
235 0
236 0
1235 -1
1236 1
J237 4	#cons1[237]
236 0
237 0
1236 -1
1237 1
J238 4	#cons1[238]
237 0
238 0
1237 -1
1238 1
J239 4	#cons1[239]
238 0
239 0
1238 -1
1239 1
J240 4	#cons1[240]
239 0
240 0
1239 -1
1240 1
J241 4	#cons1[241]
240 0
241 0
1240 -1
1241 1
J242 4	#cons1[242]
241 0
242 0
1241 -1
1242 1
J243 4	#cons1[243]
242 0
243 0
1242 -1
1243 1
J244 4	#cons1[244]
243 0
244 0
1243 -1
1244 1
J245 4	#cons1[245]
244 0
245 0
1244 -1
1245 1
J246 4	#cons1[246]
245 0
246 0
1245 -1
1246 1
J247 4	#cons1[247]
246 0
247 0
1246 -1
1247 1
J248 4	#cons1[248]
247 0
248 0
1247 -1
1248 1
J249 4	#cons1[249]
248 0
249 0
1248 -1
1249 1
J250 4	#cons1[250]
249 0
250 0
1249 -1
1250 1
J251 4	#cons1[251]
250 0
251 0
1250 -1
1251 1
J252 4	#cons1[252]
251 0
252 0
1251 -1
1252 1
J253 4	#cons1[253]
252 0
253 0
1252 -1
1253 1
J254 4	#cons1[254]
253 0
254 0
1253 -1
1254 1
J255 4	#cons1[255]
254 0
255 0
1254 -1
1255 1
J256 4	#cons1[256]
255 0
256 0
1255 -1
1256 1
J257 4	#cons1[257]
256 0
257 0
1256 -1
1257 1
J258 4	#cons1[258]
257 0
258 0
1257 -1
1258 1
J259 4	#cons1[259]
258 0
259 0
1258 -1
1259 1
J260 4	#cons1[260]
259 0
260 0
1259 -1
1260 1
J261 4	#cons1[261]
260 0
261 0
1260 -1
1261 1
J262 4	#cons1[262]
261 0
262 0
1261 -1
1262 1
J263 4	#cons1[263]
262 0
263 0
1262 -1
1263 1
J264 4	#cons1[264]
263 0
264 0
1263 -1
1264 1
J265 4	#cons1[265]
264 0
265 0
1264 -1
1265 1
J266 4	#cons1[266]
265 0
266 0
1265 -1
1266 1
J267 4	#cons1[267]
266 0
267 0
1266 -1
1267 1
J268 4	#cons1[268]
267 0
268 0
1267 -1
1268 1
J269 4	#cons1[269]
268 0
269 0
1268 -1
1269 1
J270 4	#cons1[270]
269 0
270 0
1269 -1
1270 1
J271 4	#cons1[271]
270 0
271 0
1270 -1
1271 1
J272 4	#cons1[272]
271 0
272 0
1271 -1
1272 1
J273 4	#cons1[273]
272 0
273 0
1272 -1
1273 1
J274 4	#cons1[274]
273 0
274 0
1273 -1
1274 1
J275 4	#cons1[275]
274 0
275 0
1274 -1
1275 1
J276 4	#cons1[276]
275 0
276 0
1275 -1
1276 1
J277 4	#cons1[277]
276 0
277 0
1276 -1
1277 1
J278 4	#cons1[278]
277 0
278 0
1277 -1
1278 1
J279 4	#cons1[279]
278 0
279 0
1278 -1
1279 1
J280 4	#cons1[280]
279 0
280 0
1279 -1
1280 1
J281 4	#cons1[281]
280 0
281 0
1280 -1
1281 1
J282 4	#cons1[282]
281 0
282 0
1281 -1
1282 1
J283 4	#cons1[283]
282 0
283 0
1282 -1
1283 1
J284 4	#cons1[284]
283 0
284 0
1283 -1
1284 1
J285 4	#cons1[285]
284 0
285 0
1284 -1
1285 1
J286 4	#cons1[286]
285 0
286 0
1285 -1
1286 1
J287 4	#cons1[287]
286 0
287 0
1286 -1
1287 1
J288 4	#cons1[288]
287 0
288 0
1287 -1
1288 1
J289 4	#cons1[289]
288 0
289 0
1288 -1
1289 1
J290 4	#cons1[290]
289 0
290 0
1289 -1
1290 1
J291 4	#cons1[291]
290 0
291 0
1290 -1
1291 1
J292 4	#cons1[292]
291 0
292 0
1291 -1
1292 1
J293 4	#cons1[293]
292 0
293 0
1292 -1
1293 1
J294 4	#cons1[294]
293 0
294 0
1293 -1
1294 1
J295 4	#cons1[295]
294 0
295 0
1294 -1
1295 1
J296 4	#cons1[296]
295 0
296 0
1295 -1
1296 1
J297 4	#cons1[297]
296 0
297 0
1296 -1
1297 1
J298 4	#cons1[298]
297 0
298 0
1297 -1
1298 1
J299 4	#cons1[299]
298 0
299 0
1298 -1
1299 1
J300 4	#cons1[300]
299 0
300 0
1299 -1
1300 1
J301 4	#cons1[301]
300 0
301 0
1300 -1
1301 1
J302 4	#cons1[302]
301 0
302 0
1301 -1
1302 1
J303 4	#cons1[303]
302 0
303 0
1302 -1
1303 1
J304 4	#cons1[304]
303 0
304 0
1303 -1
1304 1
J305 4	#cons1[305]
304 0
305 0
1304 -1
1305 1
J306 4	#cons1[306]
305 0
306 0
1305 -1
1306 1
J307 4	#cons1[307]
306 0
307 0
1306 -1
1307 1
J308 4	#cons1[308]
307 0
308 0
1307 -1
1308 1
J309 4	#cons1[309]
308 0
309 0
1308 -1
1309 1
J310 4	#cons1[310]
309 0
310 0
1309 -1
1310 1
J311 4	#cons1[311]
310 0
311 0
1310 -1
1311 1
J312 4	#cons1[312]
311 0
312 0
1311 -1
1312 1
J313 4	#cons1[313]
312 0
313 0
1312 -1
1313 1
J314 4	#cons1[314]
313 0
314 0
1313 -1
1314 1
J315 4	#cons1[315]
314 0
315 0
1314 -1
1315 1
J316 4	#cons1[316]
315 0
316 0
1315 -1
1316 1
J317 4	#cons1[317]
316 0
317 0
1316 -1
1317 1
J318 4	#cons1[318]
317 0
318 0
1317 -1
1318 1
J319 4	#cons1[319]
318 0
319 0
1318 -1
1319 1
J320 4	#cons1[320]
319 0
320 0
1319 -1
1320 1
J321 4	#cons1[321]
320 0
321 0
1320 -1
1321 1
J322 4	#cons1[322]
321 0
322 0
1321 -1
1322 1
J323 4	#cons1[323]
322 0
323 0
1322 -1
1323 1
J324 4	#cons1[324]
323 0
324 0
1323 -1
1324 1
J325 4	#cons1[325]
324 0
325 0
1324 -1
1325 1
J326 4	#cons1[326]
325 0
326 0
1325 -1
1326 1
J327 4	#cons1[327]
326 0
327 0
1326 -1
1327 1
J328 4	#cons1[328]
327 0
328 0
1327 -1
1328 1
J329 4	#cons1[329]
328 0
329 0
1328 -1
1329 1
J330 4	#cons1[330]
329 0
330 0
1329 -1
1330 1
J331 4	#cons1[331]
330 0
331 0
1330 -1
1331 1
J332 4	#cons1[332]
331 0
332 0
1331 -1
1332 1
J333 4	#cons1[333]
332 0
333 0
1332 -1
1333 1
J334 4	#cons1[334]
333 0
334 0
1333 -1
1334 1
J335 4	#cons1[335]
334 0
335 0
1334 -1
1335 1
J336 4	#cons1[336]
335 0
336 0
1335 -1
1336 1
J337 4	#cons1[337]
336 0
337 0
1336 -1
1337 1
J338 4	#cons1[338]
337 0
338 0
1337 -1
1338 1
J339 4	#cons1[339]
338 0
339 0
1338 -1
1339 1
J340 4	#cons1[340]
339 0
340 0
1339 -1
1340 1
J341 4	#cons1[341]
340 0
341 0
1340 -1
1341 1
J342 4	#cons1[342]
341 0
342 0
1341 -1
1342 1
J343 4	#cons1[343]
342 0
343 0
1342 -1
1343 1
J344 4	#cons1[344]
343 0
344 0
1343 -1
1344 1
J345 4	#cons1[345]
344 0
345 0
1344 -1
1345 1
J346 4	#cons1[346]
345 0
346 0
1345 -1
1346 1
J347 4	#cons1[347]
346 0
347 0
1346 -1
1347 1
J348 4	#cons1[348]
347 0
348 0
1347 -1
1348 1
J349 4	#cons1[349]
348 0
349 0
1348 -1
1349 1
J350 4	#cons1[350]
349 0
350 0
1349 -1
1350 1
J351 4	#cons1[351]
350 0
351 0
1350 -1
1351 1
J352 4	#cons1[352]
351 0
352 0
1351 -1
1352 1
J353 4	#cons1[353]
352 0
353 0
1352 -1
1353 1
J354 4	#cons1[354]
353 0
354 0
1353 -1
1354 1
J355 4	#cons1[355]
354 0
355 0
1354 -1
1355 1
J356 4	#cons1[356]
355 0
356 0
1355 -1
1356 1
J357 4	#cons1[357]
356 0
357 0
1356 -1
1357 1
J358 4	#cons1[358]
357 0
358 0
1357 -1
1358 1
J359 4	#cons1[359]
358 0
359 0
1358 -1
1359 1
J360 4	#cons1[360]
359 0
360 0
1359 -1
1360 1
J361 4	#cons1[361]
360 0
361 0
1360 -1
1361 1
J362 4	#cons1[362]
361 0
362 0
1361 -1
1362 1
J363 4	#cons1[363]
362 0
363 0
1362 -1
1363 1
J364 4	#cons1[364]
363 0
364 0
1363 -1
1364 1
J365 4	#cons1[365]
364 0
365 0
1364 -1
1365 1
J366 4	#cons1[366]
365 0
366 0
1365 -1
1366 1
J367 4	#cons1[367]
366 0
367 0
1366 -1
1367 1
J368 4	#cons1[368]
367 0
368 0
1367 -1
1368 1
J369 4	#cons1[369]
368 0
369 0
1368 -1
1369 1
J370 4	#cons1[370]
369 0
370 0
1369 -1
1370 1
J371 4	#cons1[371]
370 0
371 0
1370 -1
1371 1
J372 4	#cons1[372]
371 0
372 0
1371 -1
1372 1
J373 4	#cons1[373]
372 0
373 0
1372 -1
1373 1
J374 4	#cons1[374]
373 0
374 0
1373 -1
1374 1
J375 4	#cons1[375]
374 0
375 0
1374 -1
1375 1
J376 4	#cons1[376]
375 0
376 0
1375 -1
1376 1
J377 4	#cons1[377]
376 0
377 0
1376 -1
1377 1
J378 4	#cons1[378]
377 0
378 0
1377 -1
1378 1
J379 4	#cons1[379]
378 0
379 0
1378 -1
1379 1
J380 4	#cons1[380]
379 0
380 0
1379 -1
1380 1
J381 4	#cons1[381]
380 0
381 0
1380 -1
1381 1
J382 4	#cons1[382]
381 0
382 0
1381 -1
1382 1
J383 4	#cons1[383]
382 0
383 0
1382 -1
1383 1
J384 4	#cons1[384]
383 0
384 0
1383 -1
1384 1
J385 4	#cons1[385]
384 0
385 0
1384 -1
1385 1
J386 4	#cons1[386]
385 0
386 0
1385 -1
1386 1
J387 4	#cons1[387]
386 0
387 0
1386 -1
1387 1
J388 4	#cons1[388]
387 0
388 0
1387 -1
1388 1
J389 4	#cons1[389]
388 0
389 0
1388 -1
1389 1
J390 4	#cons1[390]
389 0
390 0
1389 -1
1390 1
J391 4	#cons1[391]
390 0
391 0
1390 -1
1391 1
J392 4	#cons1[392]
391 0
392 0
1391 -1
1392 1
J393 4	#cons1[393]
392 0
393 0
1392 -1
1393 1
J394 4	#cons1[394]
393 0
394 0
1393 -1
1394 1
J395 4	#cons1[395]
394 0
395 0
1394 -1
1395 1
J396 4	#cons1[396]
395 0
396 0
1395 -1
1396 1
J397 4	#cons1[397]
396 0
397 0
1396 -1
1397 1
J398 4	#cons1[398]
397 0
398 0
1397 -1
1398 1
J399 4	#cons1[399]
398 0
399 0
1398 -1
1399 1
J400 4	#cons1[400]
399 0
400 0
1399 -1
1400 1
J401 4	#cons1[401]
400 0
401 0
1400 -1
1401 1
J402 4	#cons1[402]
401 0
402 0
1401 -1
1402 1
J403 4	#cons1[403]
402 0
403 0
1402 -1
1403 1
J404 4	#cons1[404]
403 0
404 0
1403 -1
1404 1
J405 4	#cons1[405]
404 0
405 0
1404 -1
1405 1
J406 4	#cons1[406]
405 0
406 0
1405 -1
1406 1
J407 4	#cons1[407]
406 0
407 0
1406 -1
1407 1
J408 4	#cons1[408]
407 0
408 0
1407 -1
1408 1
J409 4	#cons1[409]
408 0
409 0
1408 -1
1409 1
J410 4	#cons1[410]
409 0
410 0
1409 -1
1410 1
J411 4	#cons1[411]
410 0
411 0
1410 -1
1411 1
J412 4	#cons1[412]
411 0
412 0
1411 -1
1412 1
J413 4	#cons1[413]
412 0
413 0
1412 -1
1413 1
J414 4	#cons1[414]
413 0
414 0
1413 -1
1414 1
J415 4	#cons1[415]
414 0
415 0
1414 -1
1415 1
J416 4	#cons1[416]
415 0
416 0
1415 -1
1416 1
J417 4	#cons1[417]
416 0
417 0
1416 -1
1417 1
J418 4	#cons1[418]
417 0
418 0
1417 -1
1418 1
J419 4	#cons1[419]
418 0
419 0
1418 -1
1419 1
J420 4	#cons1[420]
419 0
420 0
1419 -1
1420 1
J421 4	#cons1[421]
420 0
421 0
1420 -1
1421 1
J422 4	#cons1[422]
421 0
422 0
1421 -1
1422 1
J423 4	#cons1[423]
422 0
423 0
1422 -1
1423 1
J424 4	#cons1[424]
423 0
424 0
1423 -1
1424 1
J425 4	#cons1[425]
424 0
425 0
1424 -1
1425 1
J426 4	#cons1[426]
425 0
426 0
1425 -1
1426 1
J427 4	#cons1[427]
426 0
427 0
1426 -1
1427 1
J428 4	#cons1[428]
427 0
428 0
1427 -1
1428 1
J429 4	#cons1[429]
428 0
429 0
1428 -1
1429 1
J430 4	#cons1[430]
429 0
430 0
1429 -1
1430 1
J431 4	#cons1[431]
430 0
431 0
1430 -1
1431 1
J432 4	#cons1[432]
431 0
432 0
1431 -1
1432 1
J433 4	#cons1[433]
432 0
433 0
1432 -1
1433 1
J434 4	#cons1[434]
433 0
434 0
1433 -1
1434 1
J435 4	#cons1[435]
434 0
435 0
1434 -1
1435 1
J436 4	#cons1[436]
435 0
436 0
1435 -1
1436 1
J437 4	#cons1[437]
436 0
437 0
1436 -1
1437 1
J438 4	#cons1[438]
437 0
438 0
1437 -1
1438 1
J439 4	#cons1[439]
438 0
439 0
1438 -1
1439 1
J440 4	#cons1[440]
439 0
440 0
1439 -1
1440 1
J441 4	#cons1[441]
440 0
441 0
1440 -1
1441 1
J442 4	#cons1[442]
441 0
442 0
1441 -1
1442 1
J443 4	#cons1[443]
442 0
443 0
1442 -1
1443 1
J444 4	#cons1[444]
443 0
444 0
1443 -1
1444 1
J445 4	#cons1[445]
444 0
445 0
1444 -1
1445 1
J446 4	#cons1[446]
445 0
446 0
1445 -1
1446 1
J447 4	#cons1[447]
446 0
447 0
1446 -1
1447 1
J448 4	#cons1[448]
447 0
448 0
1447 -1
1448 1
J449 4	#cons1[449]
448 0
449 0
1448 -1
1449 1
J450 4	#cons1[450]
449 0
450 0
1449 -1
1450 1
J451 4	#cons1[451]
450 0
451 0
1450 -1
1451 1
J452 4	#cons1[452]
451 0
452 0
1451 -1
1452 1
J453 4	#cons1[453]
452 0
453 0
1452 -1
1453 1
J454 4	#cons1[454]
453 0
454 0
1453 -1
1454 1
J455 4	#cons1[455]
454 0
455 0
1454 -1
1455 1
J456 4	#cons1[456]
455 0
456 0
1455 -1
1456 1
J457 4	#cons1[457]
456 0
457 0
1456 -1
1457 1
J458 4	#cons1[458]
457 0
458 0
1457 -1
1458 1
J459 4	#cons1[459]
458 0
459 0
1458 -1
1459 1
J460 4	#cons1[460]
459 0
460 0
1459 -1
1460 1
J461 4	#cons1[461]
460 0
461 0
1460 -1
1461 1
J462 4	#cons1[462]
461 0
462 0
1461 -1
1462 1
J463 4	#cons1[463]
462 0
463 0
1462 -1
1463 1
J464 4	#cons1[464]
463 0
464 0
1463 -1
1464 1
J465 4	#cons1[465]
464 0
465 0
1464 -1
1465 1
J466 4	#cons1[466]
465 0
466 0
1465 -1
1466 1
J467 4	#cons1[467]
466 0
467 0
1466 -1
1467 1
J468 4	#cons1[468]
467 0
468 0
1467 -1
1468 1
J469 4	#cons1[469]
468 0
469 0
1468 -1
1469 1
J470 4	#cons1[470]
469 0
470 0
1469 -1
1470 1
J471 4	#cons1[471]
470 0
471 0
1470 -1
1471 1
J472 4	#cons1[472]
471 0
472 0
1471 -1
1472 1
J473 4	#cons1[473]
472 0
473 0
1472 -1
1473 1
J474 4	#cons1[474]
473 0
474 0
1473 -1
1474 1
J475 4	#cons1[475]
474 0
475 0
1474 -1
1475 1
J476 4	#cons1[476]
475 0
476 0
1475 -1
1476 1
J477 4	#cons1[477]
476 0
477 0
1476 -1
1477 1
J478 4	#cons1[478]
477 0
478 0
1477 -1
1478 1
J479 4	#cons1[479]
478 0
479 0
1478 -1
1479 1
J480 4	#cons1[480]
479 0
480 0
1479 -1
1480 1
J481 4	#cons1[481]
480 0
481 0
1480 -1
1481 1
J482 4	#cons1[482]
481 0
482 0
1481 -1
1482 1
J483 4	#cons1[483]
482 0
483 0
1482 -1
1483 1
J484 4	#cons1[484]
483 0
484 0
1483 -1
1484 1
J485 4	#cons1[485]
484 0
485 0
1484 -1
1485 1
J486 4	#cons1[486]
485 0
486 0
1485 -1
1486 1
J487 4	#cons1[487]
486 0
487 0
1486 -1
1487 1
J488 4	#cons1[488]
487 0
488 0
1487 -1
1488 1
J489 4	#cons1[489]
488 0
489 0
1488 -1
1489 1
J490 4	#cons1[490]
489 0
490 0
1489 -1
1490 1
J491 4	#cons1[491]
490 0
491 0
1490 -1
1491 1
J492 4	#cons1[492]
491 0
492 0
1491 -1
1492 1
J493 4	#cons1[493]
492 0
493 0
1492 -1
1493 1
J494 4	#cons1[494]
493 0
494 0
1493 -1
1494 1
J495 4	#cons1[495]
494 0
495 0
1494 -1
1495 1
J496 4	#cons1[496]
495 0
496 0
1495 -1
1496 1
J497 4	#cons1[497]
496 0
497 0
1496 -1
1497 1
J498 4	#cons1[498]
497 0
498 0
1497 -1
1498 1
J499 2	#cons1[499]
498 0
1498 -1
J500 3	#cons2[0]
0 1
499 -0.001
500 -0.001
J501 4	#cons2[1]
0 -1
1 1
500 -0.001
501 -0.001
J502 4	#cons2[2]
1 -1
2 1
501 -0.001
502 -0.001
J503 4	#cons2[3]
2 -1
3 1
502 -0.001
503 -0.001
J504 4	#cons2[4]
3 -1
4 1
503 -0.001
504 -0.001
J505 4	#cons2[5]
4 -1
5 1
504 -0.001
505 -0.001
J506 4	#cons2[6]
5 -1
6 1
505 -0.001
506 -0.001
J507 4	#cons2[7]
6 -1
7 1
506 -0.001
507 -0.001
J508 4	#cons2[8]
7 -1
8 1
507 -0.001
508 -0.001
J509 4	#cons2[9]
8 -1
9 1
508 -0.001
509 -0.001
J510 4	#cons2[10]
9 -1
10 1
509 -0.001
510 -0.001
J511 4	#cons2[11]
10 -1
11 1
510 -0.001
511 -0.001
J512 4	#cons2[12]
11 -1
12 1
511 -0.001
512 -0.001
J513 4	#cons2[13]
12 -1
13 1
512 -0.001
513 -0.001
J514 4	#cons2[14]
13 -1
14 1
513 -0.001
514 -0.001
J515 4	#cons2[15]
14 -1
15 1
514 -0.001
515 -0.001
J516 4	#cons2[16]
15 -1
16 1
515 -0.001
516 -0.001
J517 4	#cons2[17]
16 -1
17 1
516 -0.001
517 -0.001
J518 4	#cons2[18]
17 -1
18 1
517 -0.001
518 -0.001
J519 4	#cons2[19]
18 -1
19 1
518 -0.001
519 -0.001
J520 4	#cons2[20]
19 -1
20 1
519 -0.001
520 -0.001
J521 4	#cons2[21]
20 -1
21 1
520 -0.001
521 -0.001
J522 4	#cons2[22]
21 -1
22 1
521 -0.001
522 -0.001
J523 4	#cons2[23]
22 -1
23 1
522 -0.001
523 -0.001
J524 4	#cons2[24]
23 -1
24 1
523 -0.001
524 -0.001
J525 4	#cons2[25]
24 -1
25 1
524 -0.001
525 -0.001
J526 4	#cons2[26]
25 -1
26 1
525 -0.001
526 -0.001
J527 4	#cons2[27]
26 -1
27 1
526 -0.001
527 -0.001
J528 4	#cons2[28]
27 -1
28 1
527 -0.001
528 -0.001
J529 4	#cons2[29]
28 -1
29 1
528 -0.001
529 -0.001
J530 4	#cons2[30]
29 -1
30 1
529 -0.001
530 -0.001
J531 4	#cons2[31]
30 -1
31 1
530 -0.001
531 -0.001
J532 4	#cons2[32]
31 -1
32 1
531 -0.001
532 -0.001
J533 4	#cons2[33]
32 -1
33 1
532 -0.001
533 -0.001
J534 4	#cons2[34]
33 -1
34 1
533 -0.001
534 -0.001
J535 4	#cons2[35]
34 -1
35 1
534 -0.001
535 -0.001
J536 4	#cons2[36]
35 -1
36 1
535 -0.001
536 -0.001
J537 4	#cons2[37]
36 -1
37 1
536 -0.001
537 -0.001
J538 4	#cons2[38]
37 -1
38 1
537 -0.001
538 -0.001
J539 4	#cons2[39]
38 -1
39 1
538 -0.001
539 -0.001
J540 4	#cons2[40]
39 -1
40 1
539 -0.001
540 -0.001
J541 4	#cons2[41]
40 -1
41 1
540 -0.001
541 -0.001
J542 4	#cons2[42]
41 -1
42 1
541 -0.001
542 -0.001
J543 4	#cons2[43]
42 -1
43 1
542 -0.001
543 -0.001
J544 4	#cons2[44]
43 -1
44 1
543 -0.001
544 -0.001
J545 4	#cons2[45]
44 -1
45 1
544 -0.001
545 -0.001
J546 4	#cons2[46]
45 -1
46 1
545 -0.001
546 -0.001
J547 4	#cons2[47]
46 -1
47 1
546 -0.001
547 -0.001
J548 4	#cons2[48]
47 -1
48 1
547 -0.001
548 -0.001
J549 4	#cons2[49]
48 -1
49 1
548 -0.001
549 -0.001
J550 4	#cons2[50]
49 -1
50 1
549 -0.001
550 -0.001
J551 4	#cons2[51]
50 -1
51 1
550 -0.001
551 -0.001
J552 4	#cons2[52]
51 -1
52 1
551 -0.001
552 -0.001
J553 4	#cons2[53]
52 -1
53 1
552 -0.001
553 -0.001
J554 4	#cons2[54]
53 -1
54 1
553 -0.001
554 -0.001
J555 4	#cons2[55]
54 -1
55 1
554 -0.001
555 -0.001
J556 4	#cons2[56]
55 -1
56 1
555 -0.001
556 -0.001
J557 4	#cons2[57]
56 -1
57 1
556 -0.001
557 -0.001
J558 4	#cons2[58]
57 -1
58 1
557 -0.001
558 -0.001
J559 4	#cons2[59]
58 -1
59 1
558 -0.001
559 -0.001
J560 4	#cons2[60]
59 -1
60 1
559 -0.001
560 -0.001
J561 4	#cons2[61]
60 -1
61 1
560 -0.001
561 -0.001
J562 4	#cons2[62]
61 -1
62 1
561 -0.001
562 -0.001
J563 4	#cons2[63]
62 -1
63 1
562 -0.001
563 -0.001
J564 4	#cons2[64]
63 -1
64 1
563 -0.001
564 -0.001
J565 4	#cons2[65]
64 -1
65 1
564 -0.001
565 -0.001
J566 4	#cons2[66]
65 -1
66 1
565 -0.001
566 -0.001
J567 4	#cons2[67]
66 -1
67 1
566 -0.001
567 -0.001
J568 4	#cons2[68]
67 -1
68 1
567 -0.001
568 -0.001
J569 4	#cons2[69]
68 -1
69 1
568 -0.001
569 -0.001
J570 4	#cons2[70]
69 -1
70 1
569 -0.001
570 -0.001
J571 4	#cons2[71]
70 -1
71 1
570 -0.001
571 -0.001
J572 4	#cons2[72]
71 -1
72 1
571 -0.001
572 -0.001
J573 4	#cons2[73]
72 -1
73 1
572 -0.001
573 -0.001
J574 4	#cons2[74]
73 -1
74 1
573 -0.001
574 -0.001
J575 4	#cons2[75]
74 -1
75 1
574 -0.001
575 -0.001
J576 4	#cons2[76]
75 -1
76 1
575 -0.001
576 -0.001
J577 4	#cons2[77]
76 -1
77 1
576 -0.001
577 -0.001
J578 4	#cons2[78]
77 -1
78 1
577 -0.001
578 -0.001
J579 4	#cons2[79]
78 -1
79 1
578 -0.001
579 -0.001
J580 4	#cons2[80]
79 -1
80 1
579 -0.001
580 -0.001
J581 4	#cons2[81]
80 -1
81 1
580 -0.001
581 -0.001
J582 4	#cons2[82]
81 -1
82 1
581 -0.001
582 -0.001
J583 4	#cons2[83]
82 -1
83 1
582 -0.001
583 -0.001
J584 4	#cons2[84]
83 -1
84 1
583 -0.001
584 -0.001
J585 4	#cons2[85]
84 -1
85 1
584 -0.001
585 -0.001
J586 4	#cons2[86]
85 -1
86 1
585 -0.001
586 -0.001
J587 4	#cons2[87]
86 -1
87 1
586 -0.001
587 -0.001
J588 4	#cons2[88]
87 -1
88 1
587 -0.001
588 -0.001
J589 4	#cons2[89]
88 -1
89 1
588 -0.001
589 -0.001
J590 4	#cons2[90]
89 -1
90 1
589 -0.001
590 -0.001
J591 4	#cons2[91]
90 -1
91 1
590 -0.001
591 -0.001
J592 4	#cons2[92]
91 -1
92 1
591 -0.001
592 -0.001
J593 4	#cons2[93]
92 -1
93 1
592 -0.001
593 -0.001
J594 4	#cons2[94]
93 -1
94 1
593 -0.001
594 -0.001
J595 4	#cons2[95]
94 -1
95 1
594 -0.001
595 -0.001
J596 4	#cons2[96]
95 -1
96 1
595 -0.001
596 -0.001
J597 4	#cons2[97]
96 -1
97 1
596 -0.001
597 -0.001
J598 4	#cons2[98]
97 -1
98 1
597 -0.001
598 -0.001
J599 4	#cons2[99]
98 -1
99 1
598 -0.001
599 -0.001
J600 4	#cons2[100]
99 -1
100 1
599 -0.001
600 -0.001
J601 4	#cons2[101]
100 -1
101 1
600 -0.001
601 -0.001
J602 4	#cons2[102]
101 -1
102 1
601 -0.001
602 -0.001
J603 4	#cons2[103]
102 -1
103 1
602 -0.001
603 -0.001
J604 4	#cons2[104]
103 -1
104 1
603 -0.001
604 -0.001
J605 4	#cons2[105]
104 -1
105 1
604 -0.001
605 -0.001
J606 4	#cons2[106]
105 -1
106 1
605 -0.001
606 -0.001
J607 4	#cons2[107]
106 -1
107 1
606 -0.001
607 -0.001
J608 4	#cons2[108]
107 -1
108 1
607 -0.001
608 -0.001
J609 4	#cons2[109]
108 -1
109 1
608 -0.001
609 -0.001
J610 4	#cons2[110]
109 -1
110 1
609 -0.001
610 -0.001
J611 4	#cons2[111]
110 -1
111 1
610 -0.001
611 -0.001
J612 4	#cons2[112]
111 -1
112 1
611 -0.001
612 -0.001
J613 4	#cons2[113]
112 -1
113 1
612 -0.001
613 -0.001
J614 4	#cons2[114]
113 -1
114 1
613 -0.001
614 -0.001
J615 4	#cons2[115]
114 -1
115 1
614 -0.001
615 -0.001
J616 4	#cons2[116]
115 -1
116 1
615 -0.001
616 -0.001
J617 4	#cons2[117]
116 -1
117 1
616 -0.001
617 -0.001
J618 4	#cons2[118]
117 -1
118 1
617 -0.001
618 -0.001
J619 4	#cons2[119]
118 -1
119 1
618 -0.001
619 -0.001
J620 4	#cons2[120]
119 -1
120 1
619 -0.001
620 -0.001
J621 4	#cons2[121]
120 -1
121 1
620 -0.001
621 -0.001
J622 4	#cons2[122]
121 -1
122 1
621 -0.001
622 -0.001
J623 4	#cons2[123]
122 -1
123 1
622 -0.001
623 -0.001
J624 4	#cons2[124]
123 -1
124 1
623 -0.001
624 -0.001
J625 4	#cons2[125]
124 -1
125 1
624 -0.001
625 -0.001
J626 4	#cons2[126]
125 -1
126 1
625 -0.001
626 -0.001
J627 4	#cons2[127]
126 -1
127 1
626 -0.001
627 -0.001
J628 4	#cons2[128]
127 -1
128 1
627 -0.001
628 -0.001
J629 4	#cons2[129]
128 -1
129 1
628 -0.001
629 -0.001
J630 4	#cons2[130]
129 -1
130 1
629 -0.001
630 -0.001
J631 4	#cons2[131]
130 -1
131 1
630 -0.001
631 -0.001
J632 4	#cons2[132]
131 -1
132 1
631 -0.001
632 -0.001
J633 4	#cons2[133]
132 -1
133 1
632 -0.001
633 -0.001
J634 4	#cons2[134]
133 -1
134 1
633 -0.001
634 -0.001
J635 4	#cons2[135]
134 -1
135 1
634 -0.001
635 -0.001
J636 4	#cons2[136]
135 -1
136 1
635 -0.001
636 -0.001
J637 4	#cons2[137]
136 -1
137 1
636 -0.001
637 -0.001
J638 4	#cons2[138]
137 -1
138 1
637 -0.001
638 -0.001
J639 4	#cons2[139]
138 -1
139 1
638 -0.001
639 -0.001
J640 4	#cons2[140]
139 -1
140 1
639 -0.001
640 -0.001
J641 4	#cons2[141]
140 -1
141 1
640 -0.001
641 -0.001
J642 4	#cons2[142]
141 -1
142 1
641 -0.001
642 -0.001
J643 4	#cons2[143]
142 -1
143 1
642 -0.001
643 -0.001
J644 4	#cons2[144]
143 -1
144 1
643 -0.001
644 -0.001
J645 4	#cons2[145]
144 -1
145 1
644 -0.001
645 -0.001
J646 4	#cons2[146]
145 -1
146 1
645 -0.001
646 -0.001
J647 4	#cons2[147]
146 -1
147 1
646 -0.001
647 -0.001
J648 4	#cons2[148]
147 -1
148 1
647 -0.001
648 -0.001
J649 4	#cons2[149]
148 -1
149 1
648 -0.001
649 -0.001
J650 4	#cons2[150]
149 -1
150 1
649 -0.001
650 -0.001
J651 4	#cons2[151]
150 -1
151 1
650 -0.001
651 -0.001
J652 4	#cons2[152]
151 -1
152 1
651 -0.001
652 -0.001
J653 4	#cons2[153]
152 -1
153 1
652 -0.001
653 -0.001
J654 4	#cons2[154]
153 -1
154 1
653 -0.001
654 -0.001
J655 4	#cons2[155]
154 -1
155 1
654 -0.001
655 -0.001
J656 4	#cons2[156]
155 -1
156 1
655 -0.001
656 -0.001
J657 4	#cons2[157]
156 -1
157 1
656 -0.001
657 -0.001
J658 4	#cons2[158]
157 -1
158 1
657 -0.001
658 -0.001
J659 4	#cons2[159]
158 -1
159 1
658 -0.001
659 -0.001
J660 4	#cons2[160]
159 -1
160 1
659 -0.001
660 -0.001
J661 4	#cons2[161]
160 -1
161 1
660 -0.001
661 -0.001
J662 4	#cons2[162]
161 -1
162 1
661 -0.001
662 -0.001
J663 4	#cons2[163]
162 -1
163 1
662 -0.001
663 -0.001
J664 4	#cons2[164]
163 -1
164 1
663 -0.001
664 -0.001
J665 4	#cons2[165]
164 -1
165 1
664 -0.001
665 -0.001
J666 4	#cons2[166]
165 -1
166 1
665 -0.001
666 -0.001
J667 4	#cons2[167]
166 -1
167 1
666 -0.001
667 -0.001
J668 4	#cons2[168]
167 -1
168 1
667 -0.001
668 -0.001
J669 4	#cons2[169]
168 -1
169 1
668 -0.001
669 -0.001
J670 4	#cons2[170]
169 -1
170 1
669 -0.001
670 -0.001
J671 4	#cons2[171]
170 -1
171 1
670 -0.001
671 -0.001
J672 4	#cons2[172]
171 -1
172 1
671 -0.001
672 -0.001
J673 4	#cons2[173]
172 -1
173 1
672 -0.001
673 -0.001
J674 4	#cons2[174]
173 -1
174 1
673 -0.001
674 -0.001
J675 4	#cons2[175]
174 -1
175 1
674 -0.001
675 -0.001
J676 4	#cons2[176]
175 -1
176 1
675 -0.001
676 -0.001
J677 4	#cons2[177]
176 -1
177 1
676 -0.001
677 -0.001
J678 4	#cons2[178]
177 -1
178 1
677 -0.001
678 -0.001
J679 4	#cons2[179]
178 -1
179 1
678 -0.001
679 -0.001
J680 4	#cons2[180]
179 -1
180 1
679 -0.001
680 -0.001
J681 4	#cons2[181]
180 -1
181 1
680 -0.001
681 -0.001
J682 4	#cons2[182]
181 -1
182 1
681 -0.001
682 -0.001
J683 4	#cons2[183]
182 -1
183 1
682 -0.001
683 -0.001
J684 4	#cons2[184]
183 -1
184 1
683 -0.001
684 -0.001
J685 4	#cons2[185]
184 -1
185 1
684 -0.001
685 -0.001
J686 4	#cons2[186]
185 -1
186 1
685 -0.001
686 -0.001
J687 4	#cons2[187]
186 -1
187 1
686 -0.001
687 -0.001
J688 4	#cons2[188]
187 -1
188 1
687 -0.001
688 -0.001
J689 4	#cons2[189]
188 -1
189 1
688 -0.001
689 -0.001
J690 4	#cons2[190]
189 -1
190 1
689 -0.001
690 -0.001
J691 4	#cons2[191]
190 -1
191 1
690 -0.001
691 -0.001
J692 4	#cons2[192]
191 -1
192 1
691 -0.001
692 -0.001
J693 4	#cons2[193]
192 -1
193 1
692 -0.001
693 -0.001
J694 4	#cons2[194]
193 -1
194 1
693 -0.001
694 -0.001
J695 4	#cons2[195]
194 -1
195 1
694 -0.001
695 -0.001
J696 4	#cons2[196]
195 -1
196 1
695 -0.001
696 -0.001
J697 4	#cons2[197]
196 -1
197 1
696 -0.001
697 -0.001
J698 4	#cons2[198]
197 -1
198 1
697 -0.001
698 -0.001
J699 4	#cons2[199]
198 -1
199 1
698 -0.001
699 -0.001
J700 4	#cons2[200]
199 -1
200 1
699 -0.001
700 -0.001
J701 4	#cons2[201]
200 -1
201 1
700 -0.001
701 -0.001
J702 4	#cons2[202]
201 -1
202 1
701 -0.001
702 -0.001
J703 4	#cons2[203]
202 -1
203 1
702 -0.001
703 -0.001
J704 4	#cons2[204]
203 -1
204 1
703 -0.001
704 -0.001
J705 4	#cons2[205]
204 -1
205 1
704 -0.001
705 -0.001
J706 4	#cons2[206]
205 -1
206 1
705 -0.001
706 -0.001
J707 4	#cons2[207]
206 -1
207 1
706 -0.001
707 -0.001
J708 4	#cons2[208]
207 -1
208 1
707 -0.001
708 -0.001
J709 4	#cons2[209]
208 -1
209 1
708 -0.001
709 -0.001
J710 4	#cons2[210]
209 -1
210 1
709 -0.001
710 -0.001
J711 4	#cons2[211]
210 -1
211 1
710 -0.001
711 -0.001
J712 4	#cons2[212]
211 -1
212 1
711 -0.001
712 -0.001
J713 4	#cons2[213]
212 -1
213 1
712 -0.001
713 -0.001
J714 4	#cons2[214]
213 -1
214 1
713 -0.001
714 -0.001
J715 4	#cons2[215]
214 -1
215 1
714 -0.001
715 -0.001
J716 4	#cons2[216]
215 -1
216 1
715 -0.001
716 -0.001
J717 4	#cons2[217]
216 -1
217 1
716 -0.001
717 -0.001
J718 4	#cons2[218]
217 -1
218 1
717 -0.001
718 -0.001
J719 4	#cons2[219]
218 -1
219 1
718 -0.001
719 -0.001
J720 4	#cons2[220]
219 -1
220 1
719 -0.001
720 -0.001
J721 4	#cons2[221]
220 -1
221 1
720 -0.001
721 -0.001
J722 4	#cons2[222]
221 -1
222 1
721 -0.001
722 -0.001
J723 4	#cons2[223]
222 -1
223 1
722 -0.001
723 -0.001
J724 4	#cons2[224]
223 -1
224 1
723 -0.001
724 -0.001
J725 4	#cons2[225]
224 -1
225 1
724 -0.001
725 -0.001
J726 4	#cons2[226]
225 -1
226 1
725 -0.001
726 -0.001
J727 4	#cons2[227]
226 -1
227 1
726 -0.001
727 -0.001
J728 4	#cons2[228]
227 -1
228 1
727 -0.001
728 -0.001
J729 4	#cons2[229]
228 -1
229 1
728 -0.001
729 -0.001
J730 4	#cons2[230]
229 -1
230 1
729 -0.001
730 -0.001
J731 4	#cons2[231]
230 -1
231 1
730 -0.001
731 -0.001
J732 4	#cons2[232]
231 -1
232 1
731 -0.001
732 -0.001
J733 4	#cons2[233]
232 -1
233 1
732 -0.001
733 -0.001
J734 4	#cons2[234]
233 -1
234 1
733 -0.001
734 -0.001
J735 4	#cons2[235]
234 -1
235 1
734 -0.001
735 -0.001
J736 4	#cons2[236]
235 -1
236 1
735 -0.001
736 -0.001
J737 4	#cons2[237]
236 -1
237 1
736 -0.001
737 -0.001
J738 4	#cons2[238]
237 -1
238 1
737 -0.001
738 -0.001
J739 4	#cons2[239]
238 -1
239 1
738 -0.001
739 -0.001
J740 4	#cons2[240]
239 -1
240 1
739 -0.001
740 -0.001
J741 4	#cons2[241]
240 -1
241 1
740 -0.001
741 -0.001
J742 4	#cons2[242]
241 -1
242 1
741 -0.001
742 -0.001
J743 4	#cons2[243]
242 -1
243 1
742 -0.001
743 -0.001
J744 4	#cons2[244]
243 -1
244 1
743 -0.001
744 -0.001
J745 4	#cons2[245]
244 -1
245 1
744 -0.001
745 -0.001
J746 4	#cons2[246]
245 -1
246 1
745 -0.001
746 -0.001
J747 4	#cons2[247]
246 -1
247 1
746 -0.001
747 -0.001
J748 4	#cons2[248]
247 -1
248 1
747 -0.001
748 -0.001
J749 4	#cons2[249]
248 -1
249 1
748 -0.001
749 -0.001
J750 4	#cons2[250]
249 -1
250 1
749 -0.001
750 -0.001
J751 4	#cons2[251]
250 -1
251 1
750 -0.001
751 -0.001
J752 4	#cons2[252]
251 -1
252 1
751 -0.001
752 -0.001
J753 4	#cons2[253]
252 -1
253 1
752 -0.001
753 -0.001
J754 4	#cons2[254]
253 -1
254 1
753 -0.001
754 -0.001
J755 4	#cons2[255]
254 -1
255 1
754 -0.001
755 -0.001
J756 4	#cons2[256]
255 -1
256 1
755 -0.001
756 -0.001
J757 4	#cons2[257]
256 -1
257 1
756 -0.001
757 -0.001
J758 4	#cons2[258]
257 -1
258 1
757 -0.001
758 -0.001
J759 4	#cons2[259]
258 -1
259 1
758 -0.001
759 -0.001
J760 4	#cons2[260]
259 -1
260 1
759 -0.001
760 -0.001
J761 4	#cons2[261]
260 -1
261 1
760 -0.001
761 -0.001
J762 4	#cons2[262]
261 -1
262 1
761 -0.001
762 -0.001
J763 4	#cons2[263]
262 -1
263 1
762 -0.001
763 -0.001
J764 4	#cons2[264]
263 -1
264 1
763 -0.001
764 -0.001
J765 4	#cons2[265]
264 -1
265 1
764 -0.001
765 -0.001
J766 4	#cons2[266]
265 -1
266 1
765 -0.001
766 -0.001
J767 4	#cons2[267]
266 -1
267 1
766 -0.001
767 -0.001
J768 4	#cons2[268]
267 -1
268 1
767 -0.001
768 -0.001
J769 4	#cons2[269]
268 -1
269 1
768 -0.001
769 -0.001
J770 4	#cons2[270]
269 -1
270 1
769 -0.001
770 -0.001
J771 4	#cons2[271]
270 -1
271 1
770 -0.001
771 -0.001
J772 4	#cons2[272]
271 -1
272 1
771 -0.001
772 -0.001
J773 4	#cons2[273]
272 -1
273 1
772 -0.001
773 -0.001
J774 4	#cons2[274]
273 -1
274 1
773 -0.001
774 -0.001
J775 4	#cons2[275]
274 -1
275 1
774 -0.001
775 -0.001
J776 4	#cons2[276]
275 -1
276 1
775 -0.001
776 -0.001
J777 4	#cons2[277]
276 -1
277 1
776 -0.001
777 -0.001
J778 4	#cons2[278]
277 -1
278 1
777 -0.001
778 -0.001
J779 4	#cons2[279]
278 -1
279 1
778 -0.001
779 -0.001
J780 4	#cons2[280]
279 -1
280 1
779 -0.001
780 -0.001
J781 4	#cons2[281]
280 -1
281 1
780 -0.001
781 -0.001
J782 4	#cons2[282]
281 -1
282 1
781 -0.001
782 -0.001
J783 4	#cons2[283]
282 -1
283 1
782 -0.001
783 -0.001
J784 4	#cons2[284]
283 -1
284 1
783 -0.001
784 -0.001
J785 4	#cons2[285]
284 -1
285 1
784 -0.001
785 -0.001
J786 4	#cons2[286]
285 -1
286 1
785 -0.001
786 -0.001
J787 4	#cons2[287]
286 -1
287 1
786 -0.001
787 -0.001
J788 4	#cons2[288]
287 -1
288 1
787 -0.001
788 -0.001
J789 4	#cons2[289]
288 -1
289 1
788 -0.001
789 -0.001
J790 4	#cons2[290]
289 -1
290 1
789 -0.001
790 -0.001
J791 4	#cons2[291]
290 -1
291 1
790 -0.001
791 -0.001
J792 4	#cons2[292]
291 -1
292 1
791 -0.001
792 -0.001
J793 4	#cons2[293]
292 -1
293 1
792 -0.001
793 -0.001
J794 4	#cons2[294]
293 -1
294 1
793 -0.001
794 -0.001
J795 4	#cons2[295]
294 -1
295 1
794 -0.001
795 -0.001
J796 4	#cons2[296]
295 -1
296 1
795 -0.001
796 -0.001
J797 4	#cons2[297]
296 -1
297 1
796 -0.001
797 -0.001
J798 4	#cons2[298]
297 -1
298 1
797 -0.001
798 -0.001
J799 4	#cons2[299]
298 -1
299 1
798 -0.001
799 -0.001
J800 4	#cons2[300]
299 -1
300 1
799 -0.001
800 -0.001
J801 4	#cons2[301]
300 -1
301 1
800 -0.001
801 -0.001
J802 4	#cons2[302]
301 -1
302 1
801 -0.001
802 -0.001
J803 4	#cons2[303]
302 -1
303 1
802 -0.001
803 -0.001
J804 4	#cons2[304]
303 -1
304 1
803 -0.001
804 -0.001
J805 4	#cons2[305]
304 -1
305 1
804 -0.001
805 -0.001
J806 4	#cons2[306]
305 -1
306 1
805 -0.001
806 -0.001
J807 4	#cons2[307]
306 -1
307 1
806 -0.001
807 -0.001
J808 4	#cons2[308]
307 -1
308 1
807 -0.001
808 -0.001
J809 4	#cons2[309]
308 -1
309 1
808 -0.001
809 -0.001
J810 4	#cons2[310]
309 -1
310 1
809 -0.001
810 -0.001
J811 4	#cons2[311]
310 -1
311 1
810 -0.001
811 -0.001
J812 4	#cons2[312]
311 -1
312 1
811 -0.001
812 -0.001
J813 4	#cons2[313]
312 -1
313 1
812 -0.001
813 -0.001
J814 4	#cons2[314]
313 -1
314 1
813 -0.001
814 -0.001
J815 4	#cons2[315]
314 -1
315 1
814 -0.001
815 -0.001
J816 4	#cons2[316]
315 -1
316 1
815 -0.001
816 -0.001
J817 4	#cons2[317]
316 -1
317 1
816 -0.001
817 -0.001
J818 4	#cons2[318]
317 -1
318 1
817 -0.001
818 -0.001
J819 4	#cons2[319]
318 -1
319 1
818 -0.001
819 -0.001
J820 4	#cons2[320]
319 -1
320 1
819 -0.001
820 -0.001
J821 4	#cons2[321]
320 -1
321 1
820 -0.001
821 -0.001
J822 4	#cons2[322]
321 -1
322 1
821 -0.001
822 -0.001
J823 4	#cons2[323]
322 -1
323 1
822 -0.001
823 -0.001
J824 4	#cons2[324]
323 -1
324 1
823 -0.001
824 -0.001
J825 4	#cons2[325]
324 -1
325 1
824 -0.001
825 -0.001
J826 4	#cons2[326]
325 -1
326 1
825 -0.001
826 -0.001
J827 4	#cons2[327]
326 -1
327 1
826 -0.001
827 -0.001
J828 4	#cons2[328]
327 -1
328 1
827 -0.001
828 -0.001
J829 4	#cons2[329]
328 -1
329 1
828 -0.001
829 -0.001
J830 4	#cons2[330]
329 -1
330 1
829 -0.001
830 -0.001
J831 4	#cons2[331]
330 -1
331 1
830 -0.001
831 -0.001
J832 4	#cons2[332]
331 -1
332 1
831 -0.001
832 -0.001
J833 4	#cons2[333]
332 -1
333 1
832 -0.001
833 -0.001
J834 4	#cons2[334]
333 -1
334 1
833 -0.001
834 -0.001
J835 4	#cons2[335]
334 -1
335 1
834 -0.001
835 -0.001
J836 4	#cons2[336]
335 -1
336 1
835 -0.001
836 -0.001
J837 4	#cons2[337]
336 -1
337 1
836 -0.001
837 -0.001
J838 4	#cons2[338]
337 -1
338 1
837 -0.001
838 -0.001
J839 4	#cons2[339]
338 -1
339 1
838 -0.001
839 -0.001
J840 4	#cons2[340]
339 -1
340 1
839 -0.001
840 -0.001
J841 4	#cons2[341]
340 -1
341 1
840 -0.001
841 -0.001
J842 4	#cons2[342]
341 -1
342 1
841 -0.001
842 -0.001
J843 4	#cons2[343]
342 -1
343 1
842 -0.001
843 -0.001
J844 4	#cons2[344]
343 -1
344 1
843 -0.001
844 -0.001
J845 4	#cons2[345]
344 -1
345 1
844 -0.001
845 -0.001
J846 4	#cons2[346]
345 -1
346 1
845 -0.001
846 -0.001
J847 4	#cons2[347]
346 -1
347 1
846 -0.001
847 -0.001
J848 4	#cons2[348]
347 -1
348 1
847 -0.001
848 -0.001
J849 4	#cons2[349]
348 -1
349 1
848 -0.001
849 -0.001
J850 4	#cons2[350]
349 -1
350 1
849 -0.001
850 -0.001
J851 4	#cons2[351]
350 -1
351 1
850 -0.001
851 -0.001
J852 4	#cons2[352]
351 -1
352 1
851 -0.001
852 -0.001
J853 4	#cons2[353]
352 -1
353 1
852 -0.001
853 -0.001
J854 4	#cons2[354]
353 -1
354 1
853 -0.001
854 -0.001
J855 4	#cons2[355]
354 -1
355 1
854 -0.001
855 -0.001
J856 4	#cons2[356]
355 -1
356 1
855 -0.001
856 -0.001
J857 4	#cons2[357]
356 -1
357 1
856 -0.001
857 -0.001
J858 4	#cons2[358]
357 -1
358 1
857 -0.001
858 -0.001
J859 4	#cons2[359]
358 -1
359 1
858 -0.001
859 -0.001
J860 4	#cons2[360]
359 -1
360 1
859 -0.001
860 -0.001
J861 4	#cons2[361]
360 -1
361 1
860 -0.001
861 -0.001
J862 4	#cons2[362]
361 -1
362 1
861 -0.001
862 -0.001
J863 4	#cons2[363]
362 -1
363 1
862 -0.001
863 -0.001
J864 4	#cons2[364]
363 -1
364 1
863 -0.001
864 -0.001
J865 4	#cons2[365]
364 -1
365 1
864 -0.001
865 -0.001
J866 4	#cons2[366]
365 -1
366 1
865 -0.001
866 -0.001
J867 4	#cons2[367]
366 -1
367 1
866 -0.001
867 -0.001
J868 4	#cons2[368]
367 -1
368 1
867 -0.001
868 -0.001
J869 4	#cons2[369]
368 -1
369 1
868 -0.001
869 -0.001
J870 4	#cons2[370]
369 -1
370 1
869 -0.001
870 -0.001
J871 4	#cons2[371]
370 -1
371 1
870 -0.001
871 -0.001
J872 4	#cons2[372]
371 -1
372 1
871 -0.001
872 -0.001
J873 4	#cons2[373]
372 -1
373 1
872 -0.001
873 -0.001
J874 4	#cons2[374]
373 -1
374 1
873 -0.001
874 -0.001
J875 4	#cons2[375]
374 -1
375 1
874 -0.001
875 -0.001
J876 4	#cons2[376]
375 -1
376 1
875 -0.001
876 -0.001
J877 4	#cons2[377]
376 -1
377 1
876 -0.001
877 -0.001
J878 4	#cons2[378]
377 -1
378 1
877 -0.001
878 -0.001
J879 4	#cons2[379]
378 -1
379 1
878 -0.001
879 -0.001
J880 4	#cons2[380]
379 -1
380 1
879 -0.001
880 -0.001
J881 4	#cons2[381]
380 -1
381 1
880 -0.001
881 -0.001
J882 4	#cons2[382]
381 -1
382 1
881 -0.001
882 -0.001
J883 4	#cons2[383]
382 -1
383 1
882 -0.001
883 -0.001
J884 4	#cons2[384]
383 -1
384 1
883 -0.001
884 -0.001
J885 4	#cons2[385]
384 -1
385 1
884 -0.001
885 -0.001
J886 4	#cons2[386]
385 -1
386 1
885 -0.001
886 -0.001
J887 4	#cons2[387]
386 -1
387 1
886 -0.001
887 -0.001
J888 4	#cons2[388]
387 -1
388 1
887 -0.001
888 -0.001
J889 4	#cons2[389]
388 -1
389 1
888 -0.001
889 -0.001
J890 4	#cons2[390]
389 -1
390 1
889 -0.001
890 -0.001
J891 4	#cons2[391]
390 -1
391 1
890 -0.001
891 -0.001
J892 4	#cons2[392]
391 -1
392 1
891 -0.001
892 -0.001
J893 4	#cons2[393]
392 -1
393 1
892 -0.001
893 -0.001
J894 4	#cons2[394]
393 -1
394 1
893 -0.001
894 -0.001
J895 4	#cons2[395]
394 -1
395 1
894 -0.001
895 -0.001
J896 4	#cons2[396]
395 -1
396 1
895 -0.001
896 -0.001
J897 4	#cons2[397]
396 -1
397 1
896 -0.001
897 -0.001
J898 4	#cons2[398]
397 -1
398 1
897 -0.001
898 -0.001
J899 4	#cons2[399]
398 -1
399 1
898 -0.001
899 -0.001
J900 4	#cons2[400]
399 -1
400 1
899 -0.001
900 -0.001
J901 4	#cons2[401]
400 -1
401 1
900 -0.001
901 -0.001
J902 4	#cons2[402]
401 -1
402 1
901 -0.001
902 -0.001
J903 4	#cons2[403]
402 -1
403 1
902 -0.001
903 -0.001
J904 4	#cons2[404]
403 -1
404 1
903 -0.001
904 -0.001
J905 4	#cons2[405]
404 -1
405 1
904 -0.001
905 -0.001
J906 4	#cons2[406]
405 -1
406 1
905 -0.001
906 -0.001
J907 4	#cons2[407]
406 -1
407 1
906 -0.001
907 -0.001
J908 4	#cons2[408]
407 -1
408 1
907 -0.001
908 -0.001
J909 4	#cons2[409]
408 -1
409 1
908 -0.001
909 -0.001
J910 4	#cons2[410]
409 -1
410 1
909 -0.001
910 -0.001
J911 4	#cons2[411]
410 -1
411 1
910 -0.001
911 -0.001
J912 4	#cons2[412]
411 -1
412 1
911 -0.001
912 -0.001
J913 4	#cons2[413]
412 -1
413 1
912 -0.001
913 -0.001
J914 4	#cons2[414]
413 -1
414 1
913 -0.001
914 -0.001
J915 4	#cons2[415]
414 -1
415 1
914 -0.001
915 -0.001
J916 4	#cons2[416]
415 -1
416 1
915 -0.001
916 -0.001
J917 4	#cons2[417]
416 -1
417 1
916 -0.001
917 -0.001
J918 4	#cons2[418]
417 -1
418 1
917 -0.001
918 -0.001
J919 4	#cons2[419]
418 -1
419 1
918 -0.001
919 -0.001
J920 4	#cons2[420]
419 -1
420 1
919 -0.001
920 -0.001
J921 4	#cons2[421]
420 -1
421 1
920 -0.001
921 -0.001
J922 4	#cons2[422]
421 -1
422 1
921 -0.001
922 -0.001
J923 4	#cons2[423]
422 -1
423 1
922 -0.001
923 -0.001
J924 4	#cons2[424]
423 -1
424 1
923 -0.001
924 -0.001
J925 4	#cons2[425]
424 -1
425 1
924 -0.001
925 -0.001
J926 4	#cons2[426]
425 -1
426 1
925 -0.001
926 -0.001
J927 4	#cons2[427]
426 -1
427 1
926 -0.001
927 -0.001
J928 4	#cons2[428]
427 -1
428 1
927 -0.001
928 -0.001
J929 4	#cons2[429]
428 -1
429 1
928 -0.001
929 -0.001
J930 4	#cons2[430]
429 -1
430 1
929 -0.001
930 -0.001
J931 4	#cons2[431]
430 -1
431 1
930 -0.001
931 -0.001
J932 4	#cons2[432]
431 -1
432 1
931 -0.001
932 -0.001
J933 4	#cons2[433]
432 -1
433 1
932 -0.001
933 -0.001
J934 4	#cons2[434]
433 -1
434 1
933 -0.001
934 -0.001
J935 4	#cons2[435]
434 -1
435 1
934 -0.001
935 -0.001
J936 4	#cons2[436]
435 -1
436 1
935 -0.001
936 -0.001
J937 4	#cons2[437]
436 -1
437 1
936 -0.001
937 -0.001
J938 4	#cons2[438]
437 -1
438 1
937 -0.001
938 -0.001
J939 4	#cons2[439]
438 -1
439 1
938 -0.001
939 -0.001
J940 4	#cons2[440]
439 -1
440 1
939 -0.001
940 -0.001
J941 4	#cons2[441]
440 -1
441 1
940 -0.001
941 -0.001
J942 4	#cons2[442]
441 -1
442 1
941 -0.001
942 -0.001
J943 4	#cons2[443]
442 -1
443 1
942 -0.001
943 -0.001
J944 4	#cons2[444]
443 -1
444 1
943 -0.001
944 -0.001
J945 4	#cons2[445]
444 -1
445 1
944 -0.001
945 -0.001
J946 4	#cons2[446]
445 -1
446 1
945 -0.001
946 -0.001
J947 4	#cons2[447]
446 -1
447 1
946 -0.001
947 -0.001
J948 4	#cons2[448]
447 -1
448 1
947 -0.001
948 -0.001
J949 4	#cons2[449]
448 -1
449 1
948 -0.001
949 -0.001
J950 4	#cons2[450]
449 -1
450 1
949 -0.001
950 -0.001
J951 4	#cons2[451]
450 -1
451 1
950 -0.001
951 -0.001
J952 4	#cons2[452]
451 -1
452 1
951 -0.001
952 -0.001
J953 4	#cons2[453]
452 -1
453 1
952 -0.001
953 -0.001
J954 4	#cons2[454]
453 -1
454 1
953 -0.001
954 -0.001
J955 4	#cons2[455]
454 -1
455 1
954 -0.001
955 -0.001
J956 4	#cons2[456]
455 -1
456 1
955 -0.001
956 -0.001
J957 4	#cons2[457]
456 -1
457 1
956 -0.001
957 -0.001
J958 4	#cons2[458]
457 -1
458 1
957 -0.001
958 -0.001
J959 4	#cons2[459]
458 -1
459 1
958 -0.001
959 -0.001
J960 4	#cons2[460]
459 -1
460 1
959 -0.001
960 -0.001
J961 4	#cons2[461]
460 -1
461 1
960 -0.001
961 -0.001
J962 4	#cons2[462]
461 -1
462 1
961 -0.001
962 -0.001
J963 4	#cons2[463]
462 -1
463 1
962 -0.001
963 -0.001
J964 4	#cons2[464]
463 -1
464 1
963 -0.001
964 -0.001
J965 4	#cons2[465]
464 -1
465 1
964 -0.001
965 -0.001
J966 4	#cons2[466]
465 -1
466 1
965 -0.001
966 -0.001
J967 4	#cons2[467]
466 -1
467 1
966 -0.001
967 -0.001
J968 4	#cons2[468]
467 -1
468 1
967 -0.001
968 -0.001
J969 4	#cons2[469]
468 -1
469 1
968 -0.001
969 -0.001
J970 4	#cons2[470]
469 -1
470 1
969 -0.001
970 -0.001
J971 4	#cons2[471]
470 -1
471 1
970 -0.001
971 -0.001
J972 4	#cons2[472]
471 -1
472 1
971 -0.001
972 -0.001
J973 4	#cons2[473]
472 -1
473 1
972 -0.001
973 -0.001
J974 4	#cons2[474]
473 -1
474 1
973 -0.001
974 -0.001
J975 4	#cons2[475]
474 -1
475 1
974 -0.001
975 -0.001
J976 4	#cons2[476]
475 -1
476 1
975 -0.001
976 -0.001
J977 4	#cons2[477]
476 -1
477 1
976 -0.001
977 -0.001
J978 4	#cons2[478]
477 -1
478 1
977 -0.001
978 -0.001
J979 4	#cons2[479]
478 -1
479 1
978 -0.001
979 -0.001
J980 4	#cons2[480]
479 -1
480 1
979 -0.001
980 -0.001
J981 4	#cons2[481]
480 -1
481 1
980 -0.001
981 -0.001
J982 4	#cons2[482]
481 -1
482 1
981 -0.001
982 -0.001
J983 4	#cons2[483]
482 -1
483 1
982 -0.001
983 -0.001
J984 4	#cons2[484]
483 -1
484 1
983 -0.001
984 -0.001
J985 4	#cons2[485]
484 -1
485 1
984 -0.001
985 -0.001
J986 4	#cons2[486]
485 -1
486 1
985 -0.001
986 -0.001
J987 4	#cons2[487]
486 -1
487 1
986 -0.001
987 -0.001
J988 4	#cons2[488]
487 -1
488 1
987 -0.001
988 -0.001
J989 4	#cons2[489]
488 -1
489 1
988 -0.001
989 -0.001
J990 4	#cons2[490]
489 -1
490 1
989 -0.001
990 -0.001
J991 4	#cons2[491]
490 -1
491 1
990 -0.001
991 -0.001
J992 4	#cons2[492]
491 -1
492 1
991 -0.001
992 -0.001
J993 4	#cons2[493]
492 -1
493 1
992 -0.001
993 -0.001
J994 4	#cons2[494]
493 -1
494 1
993 -0.001
994 -0.001
J995 4	#cons2[495]
494 -1
495 1
994 -0.001
995 -0.001
J996 4	#cons2[496]
495 -1
496 1
995 -0.001
996 -0.001
J997 4	#cons2[497]
496 -1
497 1
996 -0.001
997 -0.001
J998 4	#cons2[498]
497 -1
498 1
997 -0.001
998 -0.001
J999 3	#cons2[499]
498 -1
998 -0.001
999 -0.001
G0 1000	#f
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
37 0
38 0
39 0
40 0
41 0
42 0
43 0
44 0
45 0
46 0
47 0
48 0
49 0
50 0
51 0
52 0
53 0
54 0
55 0
56 0
57 0
58 0
59 0
60 0
61 0
62 0
63 0
64 0
65 0
66 0
67 0
68 0
69 0
70 0
71 0
72 0
73 0
74 0
75 0
76 0
77 0
78 0
79 0
80 0
81 0
82 0
83 0
84 0
85 0
86 0
87 0
88 0
89 0
90 0
91 0
92 0
93 0
94 0
95 0
96 0
97 0
98 0
99 0
100 0
101 0
102 0
103 0
104 0
105 0
106 0
107 0
108 0
109 0
110 0
111 0
112 0
113 0
114 0
115 0
116 0
117 0
118 0
119 0
120 0
121 0
122 0
123 0
124 0
125 0
126 0
127 0
128 0
129 0
130 0
131 0
132 0
133 0
134 0
135 0
136 0
137 0
138 0
139 0
140 0
141 0
142 0
143 0
144 0
145 0
146 0
147 0
148 0
149 0
150 0
151 0
152 0
153 0
154 0
155 0
156 0
157 0
158 0
159 0
160 0
161 0
162 0
163 0
164 0
165 0
166 0
167 0
168 0
169 0
170 0
171 0
172 0
173 0
174 0
175 0
176 0
177 0
178 0
179 0
180 0
181 0
182 0
183 0
184 0
185 0
186 0
187 0
188 0
189 0
190 0
191 0
192 0
193 0
194 0
195 0
196 0
197 0
198 0
199 0
200 0
201 0
202 0
203 0
204 0
205 0
206 0
207 0
208 0
209 0
210 0
211 0
212 0
213 0
214 0
215 0
216 0
217 0
218 0
219 0
220 0
221 0
222 0
223 0
224 0
225 0
226 0
227 0
228 0
229 0
230 0
231 0
232 0
233 0
234 0
235 0
236 0
237 0
238 0
239 0
240 0
241 0
242 0
243 0
244 0
245 0
246 0
247 0
248 0
249 0
250 0
251 0
252 0
253 0
254 0
255 0
256 0
257 0
258 0
259 0
260 0
261 0
262 0
263 0
264 0
265 0
266 0
267 0
268 0
269 0
270 0
271 0
272 0
273 0
274 0
275 0
276 0
277 0
278 0
279 0
280 0
281 0
282 0
283 0
284 0
285 0
286 0
287 0
288 0
289 0
290 0
291 0
292 0
293 0
294 0
295 0
296 0
297 0
298 0
299 0
300 0
301 0
302 0
303 0
304 0
305 0
306 0
307 0
308 0
309 0
310 0
311 0
312 0
313 0
314 0
315 0
316 0
317 0
318 0
319 0
320 0
321 0
322 0
323 0
324 0
325 0
326 0
327 0
328 0
329 0
330 0
331 0
332 0
333 0
334 0
335 0
336 0
337 0
338 0
339 0
340 0
341 0
342 0
343 0
344 0
345 0
346 0
347 0
348 0
349 0
350 0
351 0
352 0
353 0
354 0
355 0
356 0
357 0
358 0
359 0
360 0
361 0
362 0
363 0
364 0
365 0
366 0
367 0
368 0
369 0
370 0
371 0
372 0
373 0
374 0
375 0
376 0
377 0
378 0
379 0
380 0
381 0
382 0
383 0
384 0
385 0
386 0
387 0
388 0
389 0
390 0
391 0
392 0
393 0
394 0
395 0
396 0
397 0
398 0
399 0
400 0
401 0
402 0
403 0
404 0
405 0
406 0
407 0
408 0
409 0
410 0
411 0
412 0
413 0
414 0
415 0
416 0
417 0
418 0
419 0
420 0
421 0
422 0
423 0
424 0
425 0
426 0
427 0
428 0
429 0
430 0
431 0
432 0
433 0
434 0
435 0
436 0
437 0
438 0
439 0
440 0
441 0
442 0
443 0
444 0
445 0
446 0
447 0
448 0
449 0
450 0
451 0
452 0
453 0
454 0
455 0
456 0
457 0
458 0
459 0
460 0
461 0
462 0
463 0
464 0
465 0
466 0
467 0
468 0
469 0
470 0
471 0
472 0
473 0
474 0
475 0
476 0
477 0
478 0
479 0
480 0
481 0
482 0
483 0
484 0
485 0
486 0
487 0
488 0
489 0
490 0
491 0
492 0
493 0
494 0
495 0
496 0
497 0
498 0
499 0
500 0
501 0
502 0
503 0
504 0
505 0
506 0
507 0
508 0
509 0
510 0
511 0
512 0
513 0
514 0
515 0
516 0
517 0
518 0
519 0
520 0
521 0
522 0
523 0
524 0
525 0
526 0
527 0
528 0
529 0
530 0
531 0
532 0
533 0
534 0
535 0
536 0
537 0
538 0
539 0
540 0
541 0
542 0
543 0
544 0
545 0
546 0
547 0
548 0
549 0
550 0
551 0
552 0
553 0
554 0
555 0
556 0
557 0
558 0
559 0
560 0
561 0
562 0
563 0
564 0
565 0
566 0
567 0
568 0
569 0
570 0
571 0
572 0
573 0
574 0
575 0
576 0
577 0
578 0
579 0
580 0
581 0
582 0
583 0
584 0
585 0
586 0
587 0
588 0
589 0
590 0
591 0
592 0
593 0
594 0
595 0
596 0
597 0
598 0
599 0
600 0
601 0
602 0
603 0
604 0
605 0
606 0
607 0
608 0
609 0
610 0
611 0
612 0
613 0
614 0
615 0
616 0
617 0
618 0
619 0
620 0
621 0
622 0
623 0
624 0
625 0
626 0
627 0
628 0
629 0
630 0
631 0
632 0
633 0
634 0
635 0
636 0
637 0
638 0
639 0
640 0
641 0
642 0
643 0
644 0
645 0
646 0
647 0
648 0
649 0
650 0
651 0
652 0
653 0
654 0
655 0
656 0
657 0
658 0
659 0
660 0
661 0
662 0
663 0
664 0
665 0
666 0
667 0
668 0
669 0
670 0
671 0
672 0
673 0
674 0
675 0
676 0
677 0
678 0
679 0
680 0
681 0
682 0
683 0
684 0
685 0
686 0
687 0
688 0
689 0
690 0
691 0
692 0
693 0
694 0
695 0
696 0
697 0
698 0
699 0
700 0
701 0
702 0
703 0
704 0
705 0
706 0
707 0
708 0
709 0
710 0
711 0
712 0
713 0
714 0
715 0
716 0
717 0
718 0
719 0
720 0
721 0
722 0
723 0
724 0
725 0
726 0
727 0
728 0
729 0
730 0
731 0
732 0
733 0
734 0
735 0
736 0
737 0
738 0
739 0
740 0
741 0
742 0
743 0
744 0
745 0
746 0
747 0
748 0
749 0
750 0
751 0
752 0
753 0
754 0
755 0
756 0
757 0
758 0
759 0
760 0
761 0
762 0
763 0
764 0
765 0
766 0
767 0
768 0
769 0
770 0
771 0
772 0
773 0
774 0
775 0
776 0
777 0
778 0
779 0
780 0
781 0
782 0
783 0
784 0
785 0
786 0
787 0
788 0
789 0
790 0
791 0
792 0
793 0
794 0
795 0
796 0
797 0
798 0
799 0
800 0
801 0
802 0
803 0
804 0
805 0
806 0
807 0
808 0
809 0
810 0
811 0
812 0
813 0
814 0
815 0
816 0
817 0
818 0
819 0
820 0
821 0
822 0
823 0
824 0
825 0
826 0
827 0
828 0
829 0
830 0
831 0
832 0
833 0
834 0
835 0
836 0
837 0
838 0
839 0
840 0
841 0
842 0
843 0
844 0
845 0
846 0
847 0
848 0
849 0
850 0
851 0
852 0
853 0
854 0
855 0
856 0
857 0
858 0
859 0
860 0
861 0
862 0
863 0
864 0
865 0
866 0
867 0
868 0
869 0
870 0
871 0
872 0
873 0
874 0
875 0
876 0
877 0
878 0
879 0
880 0
881 0
882 0
883 0
884 0
885 0
886 0
887 0
888 0
889 0
890 0
891 0
892 0
893 0
894 0
895 0
896 0
897 0
898 0
899 0
900 0
901 0
902 0
903 0
904 0
905 0
906 0
907 0
908 0
909 0
910 0
911 0
912 0
913 0
914 0
915 0
916 0
917 0
918 0
919 0
920 0
921 0
922 0
923 0
924 0
925 0
926 0
927 0
928 0
929 0
930 0
931 0
932 0
933 0
934 0
935 0
936 0
937 0
938 0
939 0
940 0
941 0
942 0
943 0
944 0
945 0
946 0
947 0
948 0
949 0
950 0
951 0
952 0
953 0
954 0
955 0
956 0
957 0
958 0
959 0
960 0
961 0
962 0
963 0
964 0
965 0
966 0
967 0
968 0
969 0
970 0
971 0
972 0
973 0
974 0
975 0
976 0
977 0
978 0
979 0
980 0
981 0
982 0
983 0
984 0
985 0
986 0
987 0
988 0
989 0
990 0
991 0
992 0
993 0
994 0
995 0
996 0
997 0
998 0
999 0
