g3 1 1 0	# problem unknown
 5000 2500 1 0 2500 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 5000 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 7499 5000 	# nonzeros in Jacobian, obj. gradient
 11 7	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0	#cons1[1]
n0
C1	#cons1[2]
n0
C2	#cons1[3]
n0
C3	#cons1[4]
n0
C4	#cons1[5]
n0
C5	#cons1[6]
n0
C6	#cons1[7]
n0
C7	#cons1[8]
n0
C8	#cons1[9]
n0
C9	#cons1[10]
n0
C10	#cons1[11]
n0
C11	#cons1[12]
n0
C12	#cons1[13]
n0
C13	#cons1[14]
n0
C14	#cons1[15]
n0
C15	#cons1[16]
n0
C16	#cons1[17]
n0
C17	#cons1[18]
n0
C18	#cons1[19]
n0
C19	#cons1[20]
n0
C20	#cons1[21]
n0
C21	#cons1[22]
n0
C22	#cons1[23]
n0
C23	#cons1[24]
n0
C24	#cons1[25]
n0
C25	#cons1[26]
n0
C26	#cons1[27]
n0
C27	#cons1[28]
n0
C28	#cons1[29]
n0
C29	#cons1[30]
n0
C30	#cons1[31]
n0
C31	#cons1[32]
n0
C32	#cons1[33]
n0
C33	#cons1[34]
n0
C34	#cons1[35]
n0
C35	#cons1[36]
n0
C36	#cons1[37]
n0
C37	#cons1[38]
n0
C38	#cons1[39]
n0
C39	#cons1[40]
n0
C40	#cons1[41]
n0
C41	#cons1[42]
n0
C42	#cons1[43]
n0
C43	#cons1[44]
n0
C44	#cons1[45]
n0
C45	#cons1[46]
n0
C46	#cons1[47]
n0
C47	#cons1[48]
n0
C48	#cons1[49]
n0
C49	#cons1[50]
n0
C50	#cons1[51]
n0
C51	#cons1[52]
n0
C52	#cons1[53]
n0
C53	#cons1[54]
n0
C54	#cons1[55]
n0
C55	#cons1[56]
n0
C56	#cons1[57]
n0
C57	#cons1[58]
n0
C58	#cons1[59]
n0
C59	#cons1[60]
n0
C60	#cons1[61]
n0
C61	#cons1[62]
n0
C62	#cons1[63]
n0
C63	#cons1[64]
n0
C64	#cons1[65]
n0
C65	#cons1[66]
n0
C66	#cons1[67]
n0
C67	#cons1[68]
n0
C68	#cons1[69]
n0
C69	#cons1[70]
n0
C70	#cons1[71]
n0
C71	#cons1[72]
n0
C72	#cons1[73]
n0
C73	#cons1[74]
n0
C74	#cons1[75]
n0
C75	#cons1[76]
n0
C76	#cons1[77]
n0
C77	#cons1[78]
n0
C78	#cons1[79]
n0
C79	#cons1[80]
n0
C80	#cons1[81]
n0
C81	#cons1[82]
n0
C82	#cons1[83]
n0
C83	#cons1[84]
n0
C84	#cons1[85]
n0
C85	#cons1[86]
n0
C86	#cons1[87]
n0
C87	#cons1[88]
n0
C88	#cons1[89]
n0
C89	#cons1[90]
n0
C90	#cons1[91]
n0
C91	#cons1[92]
n0
C92	#cons1[93]
n0
C93	#cons1[94]
n0
C94	#cons1[95]
n0
C95	#cons1[96]
n0
C96	#cons1[97]
n0
C97	#cons1[98]
n0
C98	#cons1[99]
n0
C99	#cons1[100]
n0
C100	#cons1[101]
n0
C101	#cons1[102]
n0
C102	#cons1[103]
n0
C103	#cons1[104]
n0
C104	#cons1[105]
n0
C105	#cons1[106]
n0
C106	#cons1[107]
n0
C107	#cons1[108]
n0
C108	#cons1[109]
n0
C109	#cons1[110]
n0
C110	#cons1[111]
n0
C111	#cons1[112]
n0
C112	#cons1[113]
n0
C113	#cons1[114]
n0
C114	#cons1[115]
n0
C115	#cons1[116]
n0
C116	#cons1[117]
n0
C117	#cons1[118]
n0
C118	#cons1[119]
n0
C119	#cons1[120]
n0
C120	#cons1[121]
n0
C121	#cons1[122]
n0
C122	#cons1[123]
n0
C123	#cons1[124]
n0
C124	#cons1[125]
n0
C125	#cons1[126]
n0
C126	#cons1[127]
n0
C127	#cons1[128]
n0
C128	#cons1[129]
n0
C129	#cons1[130]
n0
C130	#cons1[131]
n0
C131	#cons1[132]
n0
C132	#cons1[133]
n0
C133	#cons1[134]
n0
C134	#cons1[135]
n0
C135	#cons1[136]
n0
C136	#cons1[137]
n0
C137	#cons1[138]
n0
C138	#cons1[139]
n0
C139	#cons1[140]
n0
C140	#cons1[141]
n0
C141	#cons1[142]
n0
C142	#cons1[143]
n0
C143	#cons1[144]
n0
C144	#cons1[145]
n0
C145	#cons1[146]
n0
C146	#cons1[147]
n0
C147	#cons1[148]
n0
C148	#cons1[149]
n0
C149	#cons1[150]
n0
C150	#cons1[151]
n0
C151	#cons1[152]
n0
C152	#cons1[153]
n0
C153	#cons1[154]
n0
C154	#cons1[155]
n0
C155	#cons1[156]
n0
C156	#cons1[157]
n0
C157	#cons1[158]
n0
C158	#cons1[159]
n0
C159	#cons1[160]
n0
C160	#cons1[161]
n0
C161	#cons1[162]
n0
C162	#cons1[163]
n0
C163	#cons1[164]
n0
C164	#cons1[165]
n0
C165	#cons1[166]
n0
C166	#cons1[167]
n0
C167	#cons1[168]
n0
C168	#cons1[169]
n0
C169	#cons1[170]
n0
C170	#cons1[171]
n0
C171	#cons1[172]
n0
C172	#cons1[173]
n0
C173	#cons1[174]
n0
C174	#cons1[175]
n0
C175	#cons1[176]
n0
C176	#cons1[177]
n0
C177	#cons1[178]
n0
C178	#cons1[179]
n0
C179	#cons1[180]
n0
C180	#cons1[181]
n0
C181	#cons1[182]
n0
C182	#cons1[183]
n0
C183	#cons1[184]
n0
C184	#cons1[185]
n0
C185	#cons1[186]
n0
C186	#cons1[187]
n0
C187	#cons1[188]
n0
C188	#cons1[189]
n0
C189	#cons1[190]
n0
C190	#cons1[191]
n0
C191	#cons1[192]
n0
C192	#cons1[193]
n0
C193	#cons1[194]
n0
C194	#cons1[195]
n0
C195	#cons1[196]
n0
C196	#cons1[197]
n0
C197	#cons1[198]
n0
C198	#cons1[199]
n0
C199	#cons1[200]
n0
C200	#cons1[201]
n0
C201	#cons1[202]
n0
C202	#cons1[203]
n0
C203	#cons1[204]
n0
C204	#cons1[205]
n0
C205	#cons1[206]
n0
C206	#cons1[207]
n0
C207	#cons1[208]
n0
C208	#cons1[209]
n0
C209	#cons1[210]
n0
C210	#cons1[211]
n0
C211	#cons1[212]
n0
C212	#cons1[213]
n0
C213	#cons1[214]
n0
C214	#cons1[215]
n0
C215	#cons1[216]
n0
C216	#cons1[217]
n0
C217	#cons1[218]
n0
C218	#cons1[219]
n0
C219	#cons1[220]
n0
C220	#cons1[221]
n0
C221	#cons1[222]
n0
C222	#cons1[223]
n0
C223	#cons1[224]
n0
C224	#cons1[225]
n0
C225	#cons1[226]
n0
C226	#cons1[227]
n0
C227	#cons1[228]
n0
C228	#cons1[229]
n0
C229	#cons1[230]
n0
C230	#cons1[231]
n0
C231	#cons1[232]
n0
C232	#cons1[233]
n0
C233	#cons1[234]
n0
C234	#cons1[235]
n0
C235	#cons1[236]
n0
C236	#cons1[237]
n0
C237	#cons1[238]
n0
C238	#cons1[239]
n0
C239	#cons1[240]
n0
C240	#cons1[241]
n0
C241	#cons1[242]
n0
C242	#cons1[243]
n0
C243	#cons1[244]
n0
C244	#cons1[245]
n0
C245	#cons1[246]
n0
C246	#cons1[247]
n0
C247	#cons1[248]
n0
C248	#cons1[249]
n0
C249	#cons1[250]
n0
C250	#cons1[251]
n0
C251	#cons1[252]
n0
C252	#cons1[253]
n0
C253	#cons1[254]
n0
C254	#cons1[255]
n0
C255	#cons1[256]
n0
C256	#cons1[257]
n0
C257	#cons1[258]
n0
C258	#cons1[259]
n0
C259	#cons1[260]
n0
C260	#cons1[261]
n0
C261	#cons1[262]
n0
C262	#cons1[263]
n0
C263	#cons1[264]
n0
C264	#cons1[265]
n0
C265	#cons1[266]
n0
C266	#cons1[267]
n0
C267	#cons1[268]
n0
C268	#cons1[269]
n0
C269	#cons1[270]
n0
C270	#cons1[271]
n0
C271	#cons1[272]
n0
C272	#cons1[273]
n0
C273	#cons1[274]
n0
C274	#cons1[275]
n0
C275	#cons1[276]
n0
C276	#cons1[277]
n0
C277	#cons1[278]
n0
C278	#cons1[279]
n0
C279	#cons1[280]
n0
C280	#cons1[281]
n0
C281	#cons1[282]
n0
C282	#cons1[283]
n0
C283	#cons1[284]
n0
C284	#cons1[285]
n0
C285	#cons1[286]
n0
C286	#cons1[287]
n0
C287	#cons1[288]
n0
C288	#cons1[289]
n0
C289	#cons1[290]
n0
C290	#cons1[291]
n0
C291	#cons1[292]
n0
C292	#cons1[293]
n0
C293	#cons1[294]
n0
C294	#cons1[295]
n0
C295	#cons1[296]
n0
C296	#cons1[297]
n0
C297	#cons1[298]
n0
C298	#cons1[299]
n0
C299	#cons1[300]
n0
C300	#cons1[301]
n0
C301	#cons1[302]
n0
C302	#cons1[303]
n0
C303	#cons1[304]
n0
C304	#cons1[305]
n0
C305	#cons1[306]
n0
C306	#cons1[307]
n0
C307	#cons1[308]
n0
C308	#cons1[309]
n0
C309	#cons1[310]
n0
C310	#cons1[311]
n0
C311	#cons1[312]
n0
C312	#cons1[313]
n0
C313	#cons1[314]
n0
C314	#cons1[315]
n0
C315	#cons1[316]
n0
C316	#cons1[317]
n0
C317	#cons1[318]
n0
C318	#cons1[319]
n0
C319	#cons1[320]
n0
C320	#cons1[321]
n0
C321	#cons1[322]
n0
C322	#cons1[323]
n0
C323	#cons1[324]
n0
C324	#cons1[325]
n0
C325	#cons1[326]
n0
C326	#cons1[327]
n0
C327	#cons1[328]
n0
C328	#cons1[329]
n0
C329	#cons1[330]
n0
C330	#cons1[331]
n0
C331	#cons1[332]
n0
C332	#cons1[333]
n0
C333	#cons1[334]
n0
C334	#cons1[335]
n0
C335	#cons1[336]
n0
C336	#cons1[337]
n0
C337	#cons1[338]
n0
C338	#cons1[339]
n0
C339	#cons1[340]
n0
C340	#cons1[341]
n0
C341	#cons1[342]
n0
C342	#cons1[343]
n0
C343	#cons1[344]
n0
C344	#cons1[345]
n0
C345	#cons1[346]
n0
C346	#cons1[347]
n0
C347	#cons1[348]
n0
C348	#cons1[349]
n0
C349	#cons1[350]
n0
C350	#cons1[351]
n0
C351	#cons1[352]
n0
C352	#cons1[353]
n0
C353	#cons1[354]
n0
C354	#cons1[355]
n0
C355	#cons1[356]
n0
C356	#cons1[357]
n0
C357	#cons1[358]
n0
C358	#cons1[359]
n0
C359	#cons1[360]
n0
C360	#cons1[361]
n0
C361	#cons1[362]
n0
C362	#cons1[363]
n0
C363	#cons1[364]
n0
C364	#cons1[365]
n0
C365	#cons1[366]
n0
C366	#cons1[367]
n0
C367	#cons1[368]
n0
C368	#cons1[369]
n0
C369	#cons1[370]
n0
C370	#cons1[371]
n0
C371	#cons1[372]
n0
C372	#cons1[373]
n0
C373	#cons1[374]
n0
C374	#cons1[375]
n0
C375	#cons1[376]
n0
C376	#cons1[377]
n0
C377	#cons1[378]
n0
C378	#cons1[379]
n0
C379	#cons1[380]
n0
C380	#cons1[381]
n0
C381	#cons1[382]
n0
C382	#cons1[383]
n0
C383	#cons1[384]
n0
C384	#cons1[385]
n0
C385	#cons1[386]
n0
C386	#cons1[387]
n0
C387	#cons1[388]
n0
C388	#cons1[389]
n0
C389	#cons1[390]
n0
C390	#cons1[391]
n0
C391	#cons1[392]
n0
C392	#cons1[393]
n0
C393	#cons1[394]
n0
C394	#cons1[395]
n0
C395	#cons1[396]
n0
C396	#cons1[397]
n0
C397	#cons1[398]
n0
C398	#cons1[399]
n0
C399	#cons1[400]
n0
C400	#cons1[401]
n0
C401	#cons1[402]
n0
C402	#cons1[403]
n0
C403	#cons1[404]
n0
C404	#cons1[405]
n0
C405	#cons1[406]
n0
C406	#cons1[407]
n0
C407	#cons1[408]
n0
C408	#cons1[409]
n0
C409	#cons1[410]
n0
C410	#cons1[411]
n0
C411	#cons1[412]
n0
C412	#cons1[413]
n0
C413	#cons1[414]
n0
C414	#cons1[415]
n0
C415	#cons1[416]
n0
C416	#cons1[417]
n0
C417	#cons1[418]
n0
C418	#cons1[419]
n0
C419	#cons1[420]
n0
C420	#cons1[421]
n0
C421	#cons1[422]
n0
C422	#cons1[423]
n0
C423	#cons1[424]
n0
C424	#cons1[425]
n0
C425	#cons1[426]
n0
C426	#cons1[427]
n0
C427	#cons1[428]
n0
C428	#cons1[429]
n0
C429	#cons1[430]
n0
C430	#cons1[431]
n0
C431	#cons1[432]
n0
C432	#cons1[433]
n0
C433	#cons1[434]
n0
C434	#cons1[435]
n0
C435	#cons1[436]
n0
C436	#cons1[437]
n0
C437	#cons1[438]
n0
C438	#cons1[439]
n0
C439	#cons1[440]
n0
C440	#cons1[441]
n0
C441	#cons1[442]
n0
C442	#cons1[443]
n0
C443	#cons1[444]
n0
C444	#cons1[445]
n0
C445	#cons1[446]
n0
C446	#cons1[447]
n0
C447	#cons1[448]
n0
C448	#cons1[449]
n0
C449	#cons1[450]
n0
C450	#cons1[451]
n0
C451	#cons1[452]
n0
C452	#cons1[453]
n0
C453	#cons1[454]
n0
C454	#cons1[455]
n0
C455	#cons1[456]
n0
C456	#cons1[457]
n0
C457	#cons1[458]
n0
C458	#cons1[459]
n0
C459	#cons1[460]
n0
C460	#cons1[461]
n0
C461	#cons1[462]
n0
C462	#cons1[463]
n0
C463	#cons1[464]
n0
C464	#cons1[465]
n0
C465	#cons1[466]
n0
C466	#cons1[467]
n0
C467	#cons1[468]
n0
C468	#cons1[469]
n0
C469	#cons1[470]
n0
C470	#cons1[471]
n0
C471	#cons1[472]
n0
C472	#cons1[473]
n0
C473	#cons1[474]
n0
C474	#cons1[475]
n0
C475	#cons1[476]
n0
C476	#cons1[477]
n0
C477	#cons1[478]
n0
C478	#cons1[479]
n0
C479	#cons1[480]
n0
C480	#cons1[481]
n0
C481	#cons1[482]
n0
C482	#cons1[483]
n0
C483	#cons1[484]
n0
C484	#cons1[485]
n0
C485	#cons1[486]
n0
C486	#cons1[487]
n0
C487	#cons1[488]
n0
C488	#cons1[489]
n0
C489	#cons1[490]
n0
C490	#cons1[491]
n0
C491	#cons1[492]
n0
C492	#cons1[493]
n0
C493	#cons1[494]
n0
C494	#cons1[495]
n0
C495	#cons1[496]
n0
C496	#cons1[497]
n0
C497	#cons1[498]
n0
C498	#cons1[499]
n0
C499	#cons1[500]
n0
C500	#cons1[501]
n0
C501	#cons1[502]
n0
C502	#cons1[503]
n0
C503	#cons1[504]
n0
C504	#cons1[505]
n0
C505	#cons1[506]
n0
C506	#cons1[507]
n0
C507	#cons1[508]
n0
C508	#cons1[509]
n0
C509	#cons1[510]
n0
C510	#cons1[511]
n0
C511	#cons1[512]
n0
C512	#cons1[513]
n0
C513	#cons1[514]
n0
C514	#cons1[515]
n0
C515	#cons1[516]
n0
C516	#cons1[517]
n0
C517	#cons1[518]
n0
C518	#cons1[519]
n0
C519	#cons1[520]
n0
C520	#cons1[521]
n0
C521	#cons1[522]
n0
C522	#cons1[523]
n0
C523	#cons1[524]
n0
C524	#cons1[525]
n0
C525	#cons1[526]
n0
C526	#cons1[527]
n0
C527	#cons1[528]
n0
C528	#cons1[529]
n0
C529	#cons1[530]
n0
C530	#cons1[531]
n0
C531	#cons1[532]
n0
C532	#cons1[533]
n0
C533	#cons1[534]
n0
C534	#cons1[535]
n0
C535	#cons1[536]
n0
C536	#cons1[537]
n0
C537	#cons1[538]
n0
C538	#cons1[539]
n0
C539	#cons1[540]
n0
C540	#cons1[541]
n0
C541	#cons1[542]
n0
C542	#cons1[543]
n0
C543	#cons1[544]
n0
C544	#cons1[545]
n0
C545	#cons1[546]
n0
C546	#cons1[547]
n0
C547	#cons1[548]
n0
C548	#cons1[549]
n0
C549	#cons1[550]
n0
C550	#cons1[551]
n0
C551	#cons1[552]
n0
C552	#cons1[553]
n0
C553	#cons1[554]
n0
C554	#cons1[555]
n0
C555	#cons1[556]
n0
C556	#cons1[557]
n0
C557	#cons1[558]
n0
C558	#cons1[559]
n0
C559	#cons1[560]
n0
C560	#cons1[561]
n0
C561	#cons1[562]
n0
C562	#cons1[563]
n0
C563	#cons1[564]
n0
C564	#cons1[565]
n0
C565	#cons1[566]
n0
C566	#cons1[567]
n0
C567	#cons1[568]
n0
C568	#cons1[569]
n0
C569	#cons1[570]
n0
C570	#cons1[571]
n0
C571	#cons1[572]
n0
C572	#cons1[573]
n0
C573	#cons1[574]
n0
C574	#cons1[575]
n0
C575	#cons1[576]
n0
C576	#cons1[577]
n0
C577	#cons1[578]
n0
C578	#cons1[579]
n0
C579	#cons1[580]
n0
C580	#cons1[581]
n0
C581	#cons1[582]
n0
C582	#cons1[583]
n0
C583	#cons1[584]
n0
C584	#cons1[585]
n0
C585	#cons1[586]
n0
C586	#cons1[587]
n0
C587	#cons1[588]
n0
C588	#cons1[589]
n0
C589	#cons1[590]
n0
C590	#cons1[591]
n0
C591	#cons1[592]
n0
C592	#cons1[593]
n0
C593	#cons1[594]
n0
C594	#cons1[595]
n0
C595	#cons1[596]
n0
C596	#cons1[597]
n0
C597	#cons1[598]
n0
C598	#cons1[599]
n0
C599	#cons1[600]
n0
C600	#cons1[601]
n0
C601	#cons1[602]
n0
C602	#cons1[603]
n0
C603	#cons1[604]
n0
C604	#cons1[605]
n0
C605	#cons1[606]
n0
C606	#cons1[607]
n0
C607	#cons1[608]
n0
C608	#cons1[609]
n0
C609	#cons1[610]
n0
C610	#cons1[611]
n0
C611	#cons1[612]
n0
C612	#cons1[613]
n0
C613	#cons1[614]
n0
C614	#cons1[615]
n0
C615	#cons1[616]
n0
C616	#cons1[617]
n0
C617	#cons1[618]
n0
C618	#cons1[619]
n0
C619	#cons1[620]
n0
C620	#cons1[621]
n0
C621	#cons1[622]
n0
C622	#cons1[623]
n0
C623	#cons1[624]
n0
C624	#cons1[625]
n0
C625	#cons1[626]
n0
C626	#cons1[627]
n0
C627	#cons1[628]
n0
C628	#cons1[629]
n0
C629	#cons1[630]
n0
C630	#cons1[631]
n0
C631	#cons1[632]
n0
C632	#cons1[633]
n0
C633	#cons1[634]
n0
C634	#cons1[635]
n0
C635	#cons1[636]
n0
C636	#cons1[637]
n0
C637	#cons1[638]
n0
C638	#cons1[639]
n0
C639	#cons1[640]
n0
C640	#cons1[641]
n0
C641	#cons1[642]
n0
C642	#cons1[643]
n0
C643	#cons1[644]
n0
C644	#cons1[645]
n0
C645	#cons1[646]
n0
C646	#cons1[647]
n0
C647	#cons1[648]
n0
C648	#cons1[649]
n0
C649	#cons1[650]
n0
C650	#cons1[651]
n0
C651	#cons1[652]
n0
C652	#cons1[653]
n0
C653	#cons1[654]
n0
C654	#cons1[655]
n0
C655	#cons1[656]
n0
C656	#cons1[657]
n0
C657	#cons1[658]
n0
C658	#cons1[659]
n0
C659	#cons1[660]
n0
C660	#cons1[661]
n0
C661	#cons1[662]
n0
C662	#cons1[663]
n0
C663	#cons1[664]
n0
C664	#cons1[665]
n0
C665	#cons1[666]
n0
C666	#cons1[667]
n0
C667	#cons1[668]
n0
C668	#cons1[669]
n0
C669	#cons1[670]
n0
C670	#cons1[671]
n0
C671	#cons1[672]
n0
C672	#cons1[673]
n0
C673	#cons1[674]
n0
C674	#cons1[675]
n0
C675	#cons1[676]
n0
C676	#cons1[677]
n0
C677	#cons1[678]
n0
C678	#cons1[679]
n0
C679	#cons1[680]
n0
C680	#cons1[681]
n0
C681	#cons1[682]
n0
C682	#cons1[683]
n0
C683	#cons1[684]
n0
C684	#cons1[685]
n0
C685	#cons1[686]
n0
C686	#cons1[687]
n0
C687	#cons1[688]
n0
C688	#cons1[689]
n0
C689	#cons1[690]
n0
C690	#cons1[691]
n0
C691	#cons1[692]
n0
C692	#cons1[693]
n0
C693	#cons1[694]
n0
C694	#cons1[695]
n0
C695	#cons1[696]
n0
C696	#cons1[697]
n0
C697	#cons1[698]
n0
C698	#cons1[699]
n0
C699	#cons1[700]
n0
C700	#cons1[701]
n0
C701	#cons1[702]
n0
C702	#cons1[703]
n0
C703	#cons1[704]
n0
C704	#cons1[705]
n0
C705	#cons1[706]
n0
C706	#cons1[707]
n0
C707	#cons1[708]
n0
C708	#cons1[709]
n0
C709	#cons1[710]
n0
C710	#cons1[711]
n0
C711	#cons1[712]
n0
C712	#cons1[713]
n0
C713	#cons1[714]
n0
C714	#cons1[715]
n0
C715	#cons1[716]
n0
C716	#cons1[717]
n0
C717	#cons1[718]
n0
C718	#cons1[719]
n0
C719	#cons1[720]
n0
C720	#cons1[721]
n0
C721	#cons1[722]
n0
C722	#cons1[723]
n0
C723	#cons1[724]
n0
C724	#cons1[725]
n0
C725	#cons1[726]
n0
C726	#cons1[727]
n0
C727	#cons1[728]
n0
C728	#cons1[729]
n0
C729	#cons1[730]
n0
C730	#cons1[731]
n0
C731	#cons1[732]
n0
C732	#cons1[733]
n0
C733	#cons1[734]
n0
C734	#cons1[735]
n0
C735	#cons1[736]
n0
C736	#cons1[737]
n0
C737	#cons1[738]
n0
C738	#cons1[739]
n0
C739	#cons1[740]
n0
C740	#cons1[741]
n0
C741	#cons1[742]
n0
C742	#cons1[743]
n0
C743	#cons1[744]
n0
C744	#cons1[745]
n0
C745	#cons1[746]
n0
C746	#cons1[747]
n0
C747	#cons1[748]
n0
C748	#cons1[749]
n0
C749	#cons1[750]
n0
C750	#cons1[751]
n0
C751	#cons1[752]
n0
C752	#cons1[753]
n0
C753	#cons1[754]
n0
C754	#cons1[755]
n0
C755	#cons1[756]
n0
C756	#cons1[757]
n0
C757	#cons1[758]
n0
C758	#cons1[759]
n0
C759	#cons1[760]
n0
C760	#cons1[761]
n0
C761	#cons1[762]
n0
C762	#cons1[763]
n0
C763	#cons1[764]
n0
C764	#cons1[765]
n0
C765	#cons1[766]
n0
C766	#cons1[767]
n0
C767	#cons1[768]
n0
C768	#cons1[769]
n0
C769	#cons1[770]
n0
C770	#cons1[771]
n0
C771	#cons1[772]
n0
C772	#cons1[773]
n0
C773	#cons1[774]
n0
C774	#cons1[775]
n0
C775	#cons1[776]
n0
C776	#cons1[777]
n0
C777	#cons1[778]
n0
C778	#cons1[779]
n0
C779	#cons1[780]
n0
C780	#cons1[781]
n0
C781	#cons1[782]
n0
C782	#cons1[783]
n0
C783	#cons1[784]
n0
C784	#cons1[785]
n0
C785	#cons1[786]
n0
C786	#cons1[787]
n0
C787	#cons1[788]
n0
C788	#cons1[789]
n0
C789	#cons1[790]
n0
C790	#cons1[791]
n0
C791	#cons1[792]
n0
C792	#cons1[793]
n0
C793	#cons1[794]
n0
C794	#cons1[795]
n0
C795	#cons1[796]
n0
C796	#cons1[797]
n0
C797	#cons1[798]
n0
C798	#cons1[799]
n0
C799	#cons1[800]
n0
C800	#cons1[801]
n0
C801	#cons1[802]
n0
C802	#cons1[803]
n0
C803	#cons1[804]
n0
C804	#cons1[805]
n0
C805	#cons1[806]
n0
C806	#cons1[807]
n0
C807	#cons1[808]
n0
C808	#cons1[809]
n0
C809	#cons1[810]
n0
C810	#cons1[811]
n0
C811	#cons1[812]
n0
C812	#cons1[813]
n0
C813	#cons1[814]
n0
C814	#cons1[815]
n0
C815	#cons1[816]
n0
C816	#cons1[817]
n0
C817	#cons1[818]
n0
C818	#cons1[819]
n0
C819	#cons1[820]
n0
C820	#cons1[821]
n0
C821	#cons1[822]
n0
C822	#cons1[823]
n0
C823	#cons1[824]
n0
C824	#cons1[825]
n0
C825	#cons1[826]
n0
C826	#cons1[827]
n0
C827	#cons1[828]
n0
C828	#cons1[829]
n0
C829	#cons1[830]
n0
C830	#cons1[831]
n0
C831	#cons1[832]
n0
C832	#cons1[833]
n0
C833	#cons1[834]
n0
C834	#cons1[835]
n0
C835	#cons1[836]
n0
C836	#cons1[837]
n0
C837	#cons1[838]
n0
C838	#cons1[839]
n0
C839	#cons1[840]
n0
C840	#cons1[841]
n0
C841	#cons1[842]
n0
C842	#cons1[843]
n0
C843	#cons1[844]
n0
C844	#cons1[845]
n0
C845	#cons1[846]
n0
C846	#cons1[847]
n0
C847	#cons1[848]
n0
C848	#cons1[849]
n0
C849	#cons1[850]
n0
C850	#cons1[851]
n0
C851	#cons1[852]
n0
C852	#cons1[853]
n0
C853	#cons1[854]
n0
C854	#cons1[855]
n0
C855	#cons1[856]
n0
C856	#cons1[857]
n0
C857	#cons1[858]
n0
C858	#cons1[859]
n0
C859	#cons1[860]
n0
C860	#cons1[861]
n0
C861	#cons1[862]
n0
C862	#cons1[863]
n0
C863	#cons1[864]
n0
C864	#cons1[865]
n0
C865	#cons1[866]
n0
C866	#cons1[867]
n0
C867	#cons1[868]
n0
C868	#cons1[869]
n0
C869	#cons1[870]
n0
C870	#cons1[871]
n0
C871	#cons1[872]
n0
C872	#cons1[873]
n0
C873	#cons1[874]
n0
C874	#cons1[875]
n0
C875	#cons1[876]
n0
C876	#cons1[877]
n0
C877	#cons1[878]
n0
C878	#cons1[879]
n0
C879	#cons1[880]
n0
C880	#cons1[881]
n0
C881	#cons1[882]
n0
C882	#cons1[883]
n0
C883	#cons1[884]
n0
C884	#cons1[885]
n0
C885	#cons1[886]
n0
C886	#cons1[887]
n0
C887	#cons1[888]
n0
C888	#cons1[889]
n0
C889	#cons1[890]
n0
C890	#cons1[891]
n0
C891	#cons1[892]
n0
C892	#cons1[893]
n0
C893	#cons1[894]
n0
C894	#cons1[895]
n0
C895	#cons1[896]
n0
C896	#cons1[897]
n0
C897	#cons1[898]
n0
C898	#cons1[899]
n0
C899	#cons1[900]
n0
C900	#cons1[901]
n0
C901	#cons1[902]
n0
C902	#cons1[903]
n0
C903	#cons1[904]
n0
C904	#cons1[905]
n0
C905	#cons1[906]
n0
C906	#cons1[907]
n0
C907	#cons1[908]
n0
C908	#cons1[909]
n0
C909	#cons1[910]
n0
C910	#cons1[911]
n0
C911	#cons1[912]
n0
C912	#cons1[913]
n0
C913	#cons1[914]
n0
C914	#cons1[915]
n0
C915	#cons1[916]
n0
C916	#cons1[917]
n0
C917	#cons1[918]
n0
C918	#cons1[919]
n0
C919	#cons1[920]
n0
C920	#cons1[921]
n0
C921	#cons1[922]
n0
C922	#cons1[923]
n0
C923	#cons1[924]
n0
C924	#cons1[925]
n0
C925	#cons1[926]
n0
C926	#cons1[927]
n0
C927	#cons1[928]
n0
C928	#cons1[929]
n0
C929	#cons1[930]
n0
C930	#cons1[931]
n0
C931	#cons1[932]
n0
C932	#cons1[933]
n0
C933	#cons1[934]
n0
C934	#cons1[935]
n0
C935	#cons1[936]
n0
C936	#cons1[937]
n0
C937	#cons1[938]
n0
C938	#cons1[939]
n0
C939	#cons1[940]
n0
C940	#cons1[941]
n0
C941	#cons1[942]
n0
C942	#cons1[943]
n0
C943	#cons1[944]
n0
C944	#cons1[945]
n0
C945	#cons1[946]
n0
C946	#cons1[947]
n0
C947	#cons1[948]
n0
C948	#cons1[949]
n0
C949	#cons1[950]
n0
C950	#cons1[951]
n0
C951	#cons1[952]
n0
C952	#cons1[953]
n0
C953	#cons1[954]
n0
C954	#cons1[955]
n0
C955	#cons1[956]
n0
C956	#cons1[957]
n0
C957	#cons1[958]
n0
C958	#cons1[959]
n0
C959	#cons1[960]
n0
C960	#cons1[961]
n0
C961	#cons1[962]
n0
C962	#cons1[963]
n0
C963	#cons1[964]
n0
C964	#cons1[965]
n0
C965	#cons1[966]
n0
C966	#cons1[967]
n0
C967	#cons1[968]
n0
C968	#cons1[969]
n0
C969	#cons1[970]
n0
C970	#cons1[971]
n0
C971	#cons1[972]
n0
C972	#cons1[973]
n0
C973	#cons1[974]
n0
C974	#cons1[975]
n0
C975	#cons1[976]
n0
C976	#cons1[977]
n0
C977	#cons1[978]
n0
C978	#cons1[979]
n0
C979	#cons1[980]
n0
C980	#cons1[981]
n0
C981	#cons1[982]
n0
C982	#cons1[983]
n0
C983	#cons1[984]
n0
C984	#cons1[985]
n0
C985	#cons1[986]
n0
C986	#cons1[987]
n0
C987	#cons1[988]
n0
C988	#cons1[989]
n0
C989	#cons1[990]
n0
C990	#cons1[991]
n0
C991	#cons1[992]
n0
C992	#cons1[993]
n0
C993	#cons1[994]
n0
C994	#cons1[995]
n0
C995	#cons1[996]
n0
C996	#cons1[997]
n0
C997	#cons1[998]
n0
C998	#cons1[999]
n0
C999	#cons1[1000]
n0
C1000	#cons1[1001]
n0
C1001	#cons1[1002]
n0
C1002	#cons1[1003]
n0
C1003	#cons1[1004]
n0
C1004	#cons1[1005]
n0
C1005	#cons1[1006]
n0
C1006	#cons1[1007]
n0
C1007	#cons1[1008]
n0
C1008	#cons1[1009]
n0
C1009	#cons1[1010]
n0
C1010	#cons1[1011]
n0
C1011	#cons1[1012]
n0
C1012	#cons1[1013]
n0
C1013	#cons1[1014]
n0
C1014	#cons1[1015]
n0
C1015	#cons1[1016]
n0
C1016	#cons1[1017]
n0
C1017	#cons1[1018]
n0
C1018	#cons1[1019]
n0
C1019	#cons1[1020]
n0
C1020	#cons1[1021]
n0
C1021	#cons1[1022]
n0
C1022	#cons1[1023]
n0
C1023	#cons1[1024]
n0
C1024	#cons1[1025]
n0
C1025	#cons1[1026]
n0
C1026	#cons1[1027]
n0
C1027	#cons1[1028]
n0
C1028	#cons1[1029]
n0
C1029	#cons1[1030]
n0
C1030	#cons1[1031]
n0
C1031	#cons1[1032]
n0
C1032	#cons1[1033]
n0
C1033	#cons1[1034]
n0
C1034	#cons1[1035]
n0
C1035	#cons1[1036]
n0
C1036	#cons1[1037]
n0
C1037	#cons1[1038]
n0
C1038	#cons1[1039]
n0
C1039	#cons1[1040]
n0
C1040	#cons1[1041]
n0
C1041	#cons1[1042]
n0
C1042	#cons1[1043]
n0
C1043	#cons1[1044]
n0
C1044	#cons1[1045]
n0
C1045	#cons1[1046]
n0
C1046	#cons1[1047]
n0
C1047	#cons1[1048]
n0
C1048	#cons1[1049]
n0
C1049	#cons1[1050]
n0
C1050	#cons1[1051]
n0
C1051	#cons1[1052]
n0
C1052	#cons1[1053]
n0
C1053	#cons1[1054]
n0
C1054	#cons1[1055]
n0
C1055	#cons1[1056]
n0
C1056	#cons1[1057]
n0
C1057	#cons1[1058]
n0
C1058	#cons1[1059]
n0
C1059	#cons1[1060]
n0
C1060	#cons1[1061]
n0
C1061	#cons1[1062]
n0
C1062	#cons1[1063]
n0
C1063	#cons1[1064]
n0
C1064	#cons1[1065]
n0
C1065	#cons1[1066]
n0
C1066	#cons1[1067]
n0
C1067	#cons1[1068]
n0
C1068	#cons1[1069]
n0
C1069	#cons1[1070]
n0
C1070	#cons1[1071]
n0
C1071	#cons1[1072]
n0
C1072	#cons1[1073]
n0
C1073	#cons1[1074]
n0
C1074	#cons1[1075]
n0
C1075	#cons1[1076]
n0
C1076	#cons1[1077]
n0
C1077	#cons1[1078]
n0
C1078	#cons1[1079]
n0
C1079	#cons1[1080]
n0
C1080	#cons1[1081]
n0
C1081	#cons1[1082]
n0
C1082	#cons1[1083]
n0
C1083	#cons1[1084]
n0
C1084	#cons1[1085]
n0
C1085	#cons1[1086]
n0
C1086	#cons1[1087]
n0
C1087	#cons1[1088]
n0
C1088	#cons1[1089]
n0
C1089	#cons1[1090]
n0
C1090	#cons1[1091]
n0
C1091	#cons1[1092]
n0
C1092	#cons1[1093]
n0
C1093	#cons1[1094]
n0
C1094	#cons1[1095]
n0
C1095	#cons1[1096]
n0
C1096	#cons1[1097]
n0
C1097	#cons1[1098]
n0
C1098	#cons1[1099]
n0
C1099	#cons1[1100]
n0
C1100	#cons1[1101]
n0
C1101	#cons1[1102]
n0
C1102	#cons1[1103]
n0
C1103	#cons1[1104]
n0
C1104	#cons1[1105]
n0
C1105	#cons1[1106]
n0
C1106	#cons1[1107]
n0
C1107	#cons1[1108]
n0
C1108	#cons1[1109]
n0
C1109	#cons1[1110]
n0
C1110	#cons1[1111]
n0
C1111	#cons1[1112]
n0
C1112	#cons1[1113]
n0
C1113	#cons1[1114]
n0
C1114	#cons1[1115]
n0
C1115	#cons1[1116]
n0
C1116	#cons1[1117]
n0
C1117	#cons1[1118]
n0
C1118	#cons1[1119]
n0
C1119	#cons1[1120]
n0
C1120	#cons1[1121]
n0
C1121	#cons1[1122]
n0
C1122	#cons1[1123]
n0
C1123	#cons1[1124]
n0
C1124	#cons1[1125]
n0
C1125	#cons1[1126]
n0
C1126	#cons1[1127]
n0
C1127	#cons1[1128]
n0
C1128	#cons1[1129]
n0
C1129	#cons1[1130]
n0
C1130	#cons1[1131]
n0
C1131	#cons1[1132]
n0
C1132	#cons1[1133]
n0
C1133	#cons1[1134]
n0
C1134	#cons1[1135]
n0
C1135	#cons1[1136]
n0
C1136	#cons1[1137]
n0
C1137	#cons1[1138]
n0
C1138	#cons1[1139]
n0
C1139	#cons1[1140]
n0
C1140	#cons1[1141]
n0
C1141	#cons1[1142]
n0
C1142	#cons1[1143]
n0
C1143	#cons1[1144]
n0
C1144	#cons1[1145]
n0
C1145	#cons1[1146]
n0
C1146	#cons1[1147]
n0
C1147	#cons1[1148]
n0
C1148	#cons1[1149]
n0
C1149	#cons1[1150]
n0
C1150	#cons1[1151]
n0
C1151	#cons1[1152]
n0
C1152	#cons1[1153]
n0
C1153	#cons1[1154]
n0
C1154	#cons1[1155]
n0
C1155	#cons1[1156]
n0
C1156	#cons1[1157]
n0
C1157	#cons1[1158]
n0
C1158	#cons1[1159]
n0
C1159	#cons1[1160]
n0
C1160	#cons1[1161]
n0
C1161	#cons1[1162]
n0
C1162	#cons1[1163]
n0
C1163	#cons1[1164]
n0
C1164	#cons1[1165]
n0
C1165	#cons1[1166]
n0
C1166	#cons1[1167]
n0
C1167	#cons1[1168]
n0
C1168	#cons1[1169]
n0
C1169	#cons1[1170]
n0
C1170	#cons1[1171]
n0
C1171	#cons1[1172]
n0
C1172	#cons1[1173]
n0
C1173	#cons1[1174]
n0
C1174	#cons1[1175]
n0
C1175	#cons1[1176]
n0
C1176	#cons1[1177]
n0
C1177	#cons1[1178]
n0
C1178	#cons1[1179]
n0
C1179	#cons1[1180]
n0
C1180	#cons1[1181]
n0
C1181	#cons1[1182]
n0
C1182	#cons1[1183]
n0
C1183	#cons1[1184]
n0
C1184	#cons1[1185]
n0
C1185	#cons1[1186]
n0
C1186	#cons1[1187]
n0
C1187	#cons1[1188]
n0
C1188	#cons1[1189]
n0
C1189	#cons1[1190]
n0
C1190	#cons1[1191]
n0
C1191	#cons1[1192]
n0
C1192	#cons1[1193]
n0
C1193	#cons1[1194]
n0
C1194	#cons1[1195]
n0
C1195	#cons1[1196]
n0
C1196	#cons1[1197]
n0
C1197	#cons1[1198]
n0
C1198	#cons1[1199]
n0
C1199	#cons1[1200]
n0
C1200	#cons1[1201]
n0
C1201	#cons1[1202]
n0
C1202	#cons1[1203]
n0
C1203	#cons1[1204]
n0
C1204	#cons1[1205]
n0
C1205	#cons1[1206]
n0
C1206	#cons1[1207]
n0
C1207	#cons1[1208]
n0
C1208	#cons1[1209]
n0
C1209	#cons1[1210]
n0
C1210	#cons1[1211]
n0
C1211	#cons1[1212]
n0
C1212	#cons1[1213]
n0
C1213	#cons1[1214]
n0
C1214	#cons1[1215]
n0
C1215	#cons1[1216]
n0
C1216	#cons1[1217]
n0
C1217	#cons1[1218]
n0
C1218	#cons1[1219]
n0
C1219	#cons1[1220]
n0
C1220	#cons1[1221]
n0
C1221	#cons1[1222]
n0
C1222	#cons1[1223]
n0
C1223	#cons1[1224]
n0
C1224	#cons1[1225]
n0
C1225	#cons1[1226]
n0
C1226	#cons1[1227]
n0
C1227	#cons1[1228]
n0
C1228	#cons1[1229]
n0
C1229	#cons1[1230]
n0
C1230	#cons1[1231]
n0
C1231	#cons1[1232]
n0
C1232	#cons1[1233]
n0
C1233	#cons1[1234]
n0
C1234	#cons1[1235]
n0
C1235	#cons1[1236]
n0
C1236	#cons1[1237]
n0
C1237	#cons1[1238]
n0
C1238	#cons1[1239]
n0
C1239	#cons1[1240]
n0
C1240	#cons1[1241]
n0
C1241	#cons1[1242]
n0
C1242	#cons1[1243]
n0
C1243	#cons1[1244]
n0
C1244	#cons1[1245]
n0
C1245	#cons1[1246]
n0
C1246	#cons1[1247]
n0
C1247	#cons1[1248]
n0
C1248	#cons1[1249]
n0
C1249	#cons1[1250]
n0
C1250	#cons1[1251]
n0
C1251	#cons1[1252]
n0
C1252	#cons1[1253]
n0
C1253	#cons1[1254]
n0
C1254	#cons1[1255]
n0
C1255	#cons1[1256]
n0
C1256	#cons1[1257]
n0
C1257	#cons1[1258]
n0
C1258	#cons1[1259]
n0
C1259	#cons1[1260]
n0
C1260	#cons1[1261]
n0
C1261	#cons1[1262]
n0
C1262	#cons1[1263]
n0
C1263	#cons1[1264]
n0
C1264	#cons1[1265]
n0
C1265	#cons1[1266]
n0
C1266	#cons1[1267]
n0
C1267	#cons1[1268]
n0
C1268	#cons1[1269]
n0
C1269	#cons1[1270]
n0
C1270	#cons1[1271]
n0
C1271	#cons1[1272]
n0
C1272	#cons1[1273]
n0
C1273	#cons1[1274]
n0
C1274	#cons1[1275]
n0
C1275	#cons1[1276]
n0
C1276	#cons1[1277]
n0
C1277	#cons1[1278]
n0
C1278	#cons1[1279]
n0
C1279	#cons1[1280]
n0
C1280	#cons1[1281]
n0
C1281	#cons1[1282]
n0
C1282	#cons1[1283]
n0
C1283	#cons1[1284]
n0
C1284	#cons1[1285]
n0
C1285	#cons1[1286]
n0
C1286	#cons1[1287]
n0
C1287	#cons1[1288]
n0
C1288	#cons1[1289]
n0
C1289	#cons1[1290]
n0
C1290	#cons1[1291]
n0
C1291	#cons1[1292]
n0
C1292	#cons1[1293]
n0
C1293	#cons1[1294]
n0
C1294	#cons1[1295]
n0
C1295	#cons1[1296]
n0
C1296	#cons1[1297]
n0
C1297	#cons1[1298]
n0
C1298	#cons1[1299]
n0
C1299	#cons1[1300]
n0
C1300	#cons1[1301]
n0
C1301	#cons1[1302]
n0
C1302	#cons1[1303]
n0
C1303	#cons1[1304]
n0
C1304	#cons1[1305]
n0
C1305	#cons1[1306]
n0
C1306	#cons1[1307]
n0
C1307	#cons1[1308]
n0
C1308	#cons1[1309]
n0
C1309	#cons1[1310]
n0
C1310	#cons1[1311]
n0
C1311	#cons1[1312]
n0
C1312	#cons1[1313]
n0
C1313	#cons1[1314]
n0
C1314	#cons1[1315]
n0
C1315	#cons1[1316]
n0
C1316	#cons1[1317]
n0
C1317	#cons1[1318]
n0
C1318	#cons1[1319]
n0
C1319	#cons1[1320]
n0
C1320	#cons1[1321]
n0
C1321	#cons1[1322]
n0
C1322	#cons1[1323]
n0
C1323	#cons1[1324]
n0
C1324	#cons1[1325]
n0
C1325	#cons1[1326]
n0
C1326	#cons1[1327]
n0
C1327	#cons1[1328]
n0
C1328	#cons1[1329]
n0
C1329	#cons1[1330]
n0
C1330	#cons1[1331]
n0
C1331	#cons1[1332]
n0
C1332	#cons1[1333]
n0
C1333	#cons1[1334]
n0
C1334	#cons1[1335]
n0
C1335	#cons1[1336]
n0
C1336	#cons1[1337]
n0
C1337	#cons1[1338]
n0
C1338	#cons1[1339]
n0
C1339	#cons1[1340]
n0
C1340	#cons1[1341]
n0
C1341	#cons1[1342]
n0
C1342	#cons1[1343]
n0
C1343	#cons1[1344]
n0
C1344	#cons1[1345]
n0
C1345	#cons1[1346]
n0
C1346	#cons1[1347]
n0
C1347	#cons1[1348]
n0
C1348	#cons1[1349]
n0
C1349	#cons1[1350]
n0
C1350	#cons1[1351]
n0
C1351	#cons1[1352]
n0
C1352	#cons1[1353]
n0
C1353	#cons1[1354]
n0
C1354	#cons1[1355]
n0
C1355	#cons1[1356]
n0
C1356	#cons1[1357]
n0
C1357	#cons1[1358]
n0
C1358	#cons1[1359]
n0
C1359	#cons1[1360]
n0
C1360	#cons1[1361]
n0
C1361	#cons1[1362]
n0
C1362	#cons1[1363]
n0
C1363	#cons1[1364]
n0
C1364	#cons1[1365]
n0
C1365	#cons1[1366]
n0
C1366	#cons1[1367]
n0
C1367	#cons1[1368]
n0
C1368	#cons1[1369]
n0
C1369	#cons1[1370]
n0
C1370	#cons1[1371]
n0
C1371	#cons1[1372]
n0
C1372	#cons1[1373]
n0
C1373	#cons1[1374]
n0
C1374	#cons1[1375]
n0
C1375	#cons1[1376]
n0
C1376	#cons1[1377]
n0
C1377	#cons1[1378]
n0
C1378	#cons1[1379]
n0
C1379	#cons1[1380]
n0
C1380	#cons1[1381]
n0
C1381	#cons1[1382]
n0
C1382	#cons1[1383]
n0
C1383	#cons1[1384]
n0
C1384	#cons1[1385]
n0
C1385	#cons1[1386]
n0
C1386	#cons1[1387]
n0
C1387	#cons1[1388]
n0
C1388	#cons1[1389]
n0
C1389	#cons1[1390]
n0
C1390	#cons1[1391]
n0
C1391	#cons1[1392]
n0
C1392	#cons1[1393]
n0
C1393	#cons1[1394]
n0
C1394	#cons1[1395]
n0
C1395	#cons1[1396]
n0
C1396	#cons1[1397]
n0
C1397	#cons1[1398]
n0
C1398	#cons1[1399]
n0
C1399	#cons1[1400]
n0
C1400	#cons1[1401]
n0
C1401	#cons1[1402]
n0
C1402	#cons1[1403]
n0
C1403	#cons1[1404]
n0
C1404	#cons1[1405]
n0
C1405	#cons1[1406]
n0
C1406	#cons1[1407]
n0
C1407	#cons1[1408]
n0
C1408	#cons1[1409]
n0
C1409	#cons1[1410]
n0
C1410	#cons1[1411]
n0
C1411	#cons1[1412]
n0
C1412	#cons1[1413]
n0
C1413	#cons1[1414]
n0
C1414	#cons1[1415]
n0
C1415	#cons1[1416]
n0
C1416	#cons1[1417]
n0
C1417	#cons1[1418]
n0
C1418	#cons1[1419]
n0
C1419	#cons1[1420]
n0
C1420	#cons1[1421]
n0
C1421	#cons1[1422]
n0
C1422	#cons1[1423]
n0
C1423	#cons1[1424]
n0
C1424	#cons1[1425]
n0
C1425	#cons1[1426]
n0
C1426	#cons1[1427]
n0
C1427	#cons1[1428]
n0
C1428	#cons1[1429]
n0
C1429	#cons1[1430]
n0
C1430	#cons1[1431]
n0
C1431	#cons1[1432]
n0
C1432	#cons1[1433]
n0
C1433	#cons1[1434]
n0
C1434	#cons1[1435]
n0
C1435	#cons1[1436]
n0
C1436	#cons1[1437]
n0
C1437	#cons1[1438]
n0
C1438	#cons1[1439]
n0
C1439	#cons1[1440]
n0
C1440	#cons1[1441]
n0
C1441	#cons1[1442]
n0
C1442	#cons1[1443]
n0
C1443	#cons1[1444]
n0
C1444	#cons1[1445]
n0
C1445	#cons1[1446]
n0
C1446	#cons1[1447]
n0
C1447	#cons1[1448]
n0
C1448	#cons1[1449]
n0
C1449	#cons1[1450]
n0
C1450	#cons1[1451]
n0
C1451	#cons1[1452]
n0
C1452	#cons1[1453]
n0
C1453	#cons1[1454]
n0
C1454	#cons1[1455]
n0
C1455	#cons1[1456]
n0
C1456	#cons1[1457]
n0
C1457	#cons1[1458]
n0
C1458	#cons1[1459]
n0
C1459	#cons1[1460]
n0
C1460	#cons1[1461]
n0
C1461	#cons1[1462]
n0
C1462	#cons1[1463]
n0
C1463	#cons1[1464]
n0
C1464	#cons1[1465]
n0
C1465	#cons1[1466]
n0
C1466	#cons1[1467]
n0
C1467	#cons1[1468]
n0
C1468	#cons1[1469]
n0
C1469	#cons1[1470]
n0
C1470	#cons1[1471]
n0
C1471	#cons1[1472]
n0
C1472	#cons1[1473]
n0
C1473	#cons1[1474]
n0
C1474	#cons1[1475]
n0
C1475	#cons1[1476]
n0
C1476	#cons1[1477]
n0
C1477	#cons1[1478]
n0
C1478	#cons1[1479]
n0
C1479	#cons1[1480]
n0
C1480	#cons1[1481]
n0
C1481	#cons1[1482]
n0
C1482	#cons1[1483]
n0
C1483	#cons1[1484]
n0
C1484	#cons1[1485]
n0
C1485	#cons1[1486]
n0
C1486	#cons1[1487]
n0
C1487	#cons1[1488]
n0
C1488	#cons1[1489]
n0
C1489	#cons1[1490]
n0
C1490	#cons1[1491]
n0
C1491	#cons1[1492]
n0
C1492	#cons1[1493]
n0
C1493	#cons1[1494]
n0
C1494	#cons1[1495]
n0
C1495	#cons1[1496]
n0
C1496	#cons1[1497]
n0
C1497	#cons1[1498]
n0
C1498	#cons1[1499]
n0
C1499	#cons1[1500]
n0
C1500	#cons1[1501]
n0
C1501	#cons1[1502]
n0
C1502	#cons1[1503]
n0
C1503	#cons1[1504]
n0
C1504	#cons1[1505]
n0
C1505	#cons1[1506]
n0
C1506	#cons1[1507]
n0
C1507	#cons1[1508]
n0
C1508	#cons1[1509]
n0
C1509	#cons1[1510]
n0
C1510	#cons1[1511]
n0
C1511	#cons1[1512]
n0
C1512	#cons1[1513]
n0
C1513	#cons1[1514]
n0
C1514	#cons1[1515]
n0
C1515	#cons1[1516]
n0
C1516	#cons1[1517]
n0
C1517	#cons1[1518]
n0
C1518	#cons1[1519]
n0
C1519	#cons1[1520]
n0
C1520	#cons1[1521]
n0
C1521	#cons1[1522]
n0
C1522	#cons1[1523]
n0
C1523	#cons1[1524]
n0
C1524	#cons1[1525]
n0
C1525	#cons1[1526]
n0
C1526	#cons1[1527]
n0
C1527	#cons1[1528]
n0
C1528	#cons1[1529]
n0
C1529	#cons1[1530]
n0
C1530	#cons1[1531]
n0
C1531	#cons1[1532]
n0
C1532	#cons1[1533]
n0
C1533	#cons1[1534]
n0
C1534	#cons1[1535]
n0
C1535	#cons1[1536]
n0
C1536	#cons1[1537]
n0
C1537	#cons1[1538]
n0
C1538	#cons1[1539]
n0
C1539	#cons1[1540]
n0
C1540	#cons1[1541]
n0
C1541	#cons1[1542]
n0
C1542	#cons1[1543]
n0
C1543	#cons1[1544]
n0
C1544	#cons1[1545]
n0
C1545	#cons1[1546]
n0
C1546	#cons1[1547]
n0
C1547	#cons1[1548]
n0
C1548	#cons1[1549]
n0
C1549	#cons1[1550]
n0
C1550	#cons1[1551]
n0
C1551	#cons1[1552]
n0
C1552	#cons1[1553]
n0
C1553	#cons1[1554]
n0
C1554	#cons1[1555]
n0
C1555	#cons1[1556]
n0
C1556	#cons1[1557]
n0
C1557	#cons1[1558]
n0
C1558	#cons1[1559]
n0
C1559	#cons1[1560]
n0
C1560	#cons1[1561]
n0
C1561	#cons1[1562]
n0
C1562	#cons1[1563]
n0
C1563	#cons1[1564]
n0
C1564	#cons1[1565]
n0
C1565	#cons1[1566]
n0
C1566	#cons1[1567]
n0
C1567	#cons1[1568]
n0
C1568	#cons1[1569]
n0
C1569	#cons1[1570]
n0
C1570	#cons1[1571]
n0
C1571	#cons1[1572]
n0
C1572	#cons1[1573]
n0
C1573	#cons1[1574]
n0
C1574	#cons1[1575]
n0
C1575	#cons1[1576]
n0
C1576	#cons1[1577]
n0
C1577	#cons1[1578]
n0
C1578	#cons1[1579]
n0
C1579	#cons1[1580]
n0
C1580	#cons1[1581]
n0
C1581	#cons1[1582]
n0
C1582	#cons1[1583]
n0
C1583	#cons1[1584]
n0
C1584	#cons1[1585]
n0
C1585	#cons1[1586]
n0
C1586	#cons1[1587]
n0
C1587	#cons1[1588]
n0
C1588	#cons1[1589]
n0
C1589	#cons1[1590]
n0
C1590	#cons1[1591]
n0
C1591	#cons1[1592]
n0
C1592	#cons1[1593]
n0
C1593	#cons1[1594]
n0
C1594	#cons1[1595]
n0
C1595	#cons1[1596]
n0
C1596	#cons1[1597]
n0
C1597	#cons1[1598]
n0
C1598	#cons1[1599]
n0
C1599	#cons1[1600]
n0
C1600	#cons1[1601]
n0
C1601	#cons1[1602]
n0
C1602	#cons1[1603]
n0
C1603	#cons1[1604]
n0
C1604	#cons1[1605]
n0
C1605	#cons1[1606]
n0
C1606	#cons1[1607]
n0
C1607	#cons1[1608]
n0
C1608	#cons1[1609]
n0
C1609	#cons1[1610]
n0
C1610	#cons1[1611]
n0
C1611	#cons1[1612]
n0
C1612	#cons1[1613]
n0
C1613	#cons1[1614]
n0
C1614	#cons1[1615]
n0
C1615	#cons1[1616]
n0
C1616	#cons1[1617]
n0
C1617	#cons1[1618]
n0
C1618	#cons1[1619]
n0
C1619	#cons1[1620]
n0
C1620	#cons1[1621]
n0
C1621	#cons1[1622]
n0
C1622	#cons1[1623]
n0
C1623	#cons1[1624]
n0
C1624	#cons1[1625]
n0
C1625	#cons1[1626]
n0
C1626	#cons1[1627]
n0
C1627	#cons1[1628]
n0
C1628	#cons1[1629]
n0
C1629	#cons1[1630]
n0
C1630	#cons1[1631]
n0
C1631	#cons1[1632]
n0
C1632	#cons1[1633]
n0
C1633	#cons1[1634]
n0
C1634	#cons1[1635]
n0
C1635	#cons1[1636]
n0
C1636	#cons1[1637]
n0
C1637	#cons1[1638]
n0
C1638	#cons1[1639]
n0
C1639	#cons1[1640]
n0
C1640	#cons1[1641]
n0
C1641	#cons1[1642]
n0
C1642	#cons1[1643]
n0
C1643	#cons1[1644]
n0
C1644	#cons1[1645]
n0
C1645	#cons1[1646]
n0
C1646	#cons1[1647]
n0
C1647	#cons1[1648]
n0
C1648	#cons1[1649]
n0
C1649	#cons1[1650]
n0
C1650	#cons1[1651]
n0
C1651	#cons1[1652]
n0
C1652	#cons1[1653]
n0
C1653	#cons1[1654]
n0
C1654	#cons1[1655]
n0
C1655	#cons1[1656]
n0
C1656	#cons1[1657]
n0
C1657	#cons1[1658]
n0
C1658	#cons1[1659]
n0
C1659	#cons1[1660]
n0
C1660	#cons1[1661]
n0
C1661	#cons1[1662]
n0
C1662	#cons1[1663]
n0
C1663	#cons1[1664]
n0
C1664	#cons1[1665]
n0
C1665	#cons1[1666]
n0
C1666	#cons1[1667]
n0
C1667	#cons1[1668]
n0
C1668	#cons1[1669]
n0
C1669	#cons1[1670]
n0
C1670	#cons1[1671]
n0
C1671	#cons1[1672]
n0
C1672	#cons1[1673]
n0
C1673	#cons1[1674]
n0
C1674	#cons1[1675]
n0
C1675	#cons1[1676]
n0
C1676	#cons1[1677]
n0
C1677	#cons1[1678]
n0
C1678	#cons1[1679]
n0
C1679	#cons1[1680]
n0
C1680	#cons1[1681]
n0
C1681	#cons1[1682]
n0
C1682	#cons1[1683]
n0
C1683	#cons1[1684]
n0
C1684	#cons1[1685]
n0
C1685	#cons1[1686]
n0
C1686	#cons1[1687]
n0
C1687	#cons1[1688]
n0
C1688	#cons1[1689]
n0
C1689	#cons1[1690]
n0
C1690	#cons1[1691]
n0
C1691	#cons1[1692]
n0
C1692	#cons1[1693]
n0
C1693	#cons1[1694]
n0
C1694	#cons1[1695]
n0
C1695	#cons1[1696]
n0
C1696	#cons1[1697]
n0
C1697	#cons1[1698]
n0
C1698	#cons1[1699]
n0
C1699	#cons1[1700]
n0
C1700	#cons1[1701]
n0
C1701	#cons1[1702]
n0
C1702	#cons1[1703]
n0
C1703	#cons1[1704]
n0
C1704	#cons1[1705]
n0
C1705	#cons1[1706]
n0
C1706	#cons1[1707]
n0
C1707	#cons1[1708]
n0
C1708	#cons1[1709]
n0
C1709	#cons1[1710]
n0
C1710	#cons1[1711]
n0
C1711	#cons1[1712]
n0
C1712	#cons1[1713]
n0
C1713	#cons1[1714]
n0
C1714	#cons1[1715]
n0
C1715	#cons1[1716]
n0
C1716	#cons1[1717]
n0
C1717	#cons1[1718]
n0
C1718	#cons1[1719]
n0
C1719	#cons1[1720]
n0
C1720	#cons1[1721]
n0
C1721	#cons1[1722]
n0
C1722	#cons1[1723]
n0
C1723	#cons1[1724]
n0
C1724	#cons1[1725]
n0
C1725	#cons1[1726]
n0
C1726	#cons1[1727]
n0
C1727	#cons1[1728]
n0
C1728	#cons1[1729]
n0
C1729	#cons1[1730]
n0
C1730	#cons1[1731]
n0
C1731	#cons1[1732]
n0
C1732	#cons1[1733]
n0
C1733	#cons1[1734]
n0
C1734	#cons1[1735]
n0
C1735	#cons1[1736]
n0
C1736	#cons1[1737]
n0
C1737	#cons1[1738]
n0
C1738	#cons1[1739]
n0
C1739	#cons1[1740]
n0
C1740	#cons1[1741]
n0
C1741	#cons1[1742]
n0
C1742	#cons1[1743]
n0
C1743	#cons1[1744]
n0
C1744	#cons1[1745]
n0
C1745	#cons1[1746]
n0
C1746	#cons1[1747]
n0
C1747	#cons1[1748]
n0
C1748	#cons1[1749]
n0
C1749	#cons1[1750]
n0
C1750	#cons1[1751]
n0
C1751	#cons1[1752]
n0
C1752	#cons1[1753]
n0
C1753	#cons1[1754]
n0
C1754	#cons1[1755]
n0
C1755	#cons1[1756]
n0
C1756	#cons1[1757]
n0
C1757	#cons1[1758]
n0
C1758	#cons1[1759]
n0
C1759	#cons1[1760]
n0
C1760	#cons1[1761]
n0
C1761	#cons1[1762]
n0
C1762	#cons1[1763]
n0
C1763	#cons1[1764]
n0
C1764	#cons1[1765]
n0
C1765	#cons1[1766]
n0
C1766	#cons1[1767]
n0
C1767	#cons1[1768]
n0
C1768	#cons1[1769]
n0
C1769	#cons1[1770]
n0
C1770	#cons1[1771]
n0
C1771	#cons1[1772]
n0
C1772	#cons1[1773]
n0
C1773	#cons1[1774]
n0
C1774	#cons1[1775]
n0
C1775	#cons1[1776]
n0
C1776	#cons1[1777]
n0
C1777	#cons1[1778]
n0
C1778	#cons1[1779]
n0
C1779	#cons1[1780]
n0
C1780	#cons1[1781]
n0
C1781	#cons1[1782]
n0
C1782	#cons1[1783]
n0
C1783	#cons1[1784]
n0
C1784	#cons1[1785]
n0
C1785	#cons1[1786]
n0
C1786	#cons1[1787]
n0
C1787	#cons1[1788]
n0
C1788	#cons1[1789]
n0
C1789	#cons1[1790]
n0
C1790	#cons1[1791]
n0
C1791	#cons1[1792]
n0
C1792	#cons1[1793]
n0
C1793	#cons1[1794]
n0
C1794	#cons1[1795]
n0
C1795	#cons1[1796]
n0
C1796	#cons1[1797]
n0
C1797	#cons1[1798]
n0
C1798	#cons1[1799]
n0
C1799	#cons1[1800]
n0
C1800	#cons1[1801]
n0
C1801	#cons1[1802]
n0
C1802	#cons1[1803]
n0
C1803	#cons1[1804]
n0
C1804	#cons1[1805]
n0
C1805	#cons1[1806]
n0
C1806	#cons1[1807]
n0
C1807	#cons1[1808]
n0
C1808	#cons1[1809]
n0
C1809	#cons1[1810]
n0
C1810	#cons1[1811]
n0
C1811	#cons1[1812]
n0
C1812	#cons1[1813]
n0
C1813	#cons1[1814]
n0
C1814	#cons1[1815]
n0
C1815	#cons1[1816]
n0
C1816	#cons1[1817]
n0
C1817	#cons1[1818]
n0
C1818	#cons1[1819]
n0
C1819	#cons1[1820]
n0
C1820	#cons1[1821]
n0
C1821	#cons1[1822]
n0
C1822	#cons1[1823]
n0
C1823	#cons1[1824]
n0
C1824	#cons1[1825]
n0
C1825	#cons1[1826]
n0
C1826	#cons1[1827]
n0
C1827	#cons1[1828]
n0
C1828	#cons1[1829]
n0
C1829	#cons1[1830]
n0
C1830	#cons1[1831]
n0
C1831	#cons1[1832]
n0
C1832	#cons1[1833]
n0
C1833	#cons1[1834]
n0
C1834	#cons1[1835]
n0
C1835	#cons1[1836]
n0
C1836	#cons1[1837]
n0
C1837	#cons1[1838]
n0
C1838	#cons1[1839]
n0
C1839	#cons1[1840]
n0
C1840	#cons1[1841]
n0
C1841	#cons1[1842]
n0
C1842	#cons1[1843]
n0
C1843	#cons1[1844]
n0
C1844	#cons1[1845]
n0
C1845	#cons1[1846]
n0
C1846	#cons1[1847]
n0
C1847	#cons1[1848]
n0
C1848	#cons1[1849]
n0
C1849	#cons1[1850]
n0
C1850	#cons1[1851]
n0
C1851	#cons1[1852]
n0
C1852	#cons1[1853]
n0
C1853	#cons1[1854]
n0
C1854	#cons1[1855]
n0
C1855	#cons1[1856]
n0
C1856	#cons1[1857]
n0
C1857	#cons1[1858]
n0
C1858	#cons1[1859]
n0
C1859	#cons1[1860]
n0
C1860	#cons1[1861]
n0
C1861	#cons1[1862]
n0
C1862	#cons1[1863]
n0
C1863	#cons1[1864]
n0
C1864	#cons1[1865]
n0
C1865	#cons1[1866]
n0
C1866	#cons1[1867]
n0
C1867	#cons1[1868]
n0
C1868	#cons1[1869]
n0
C1869	#cons1[1870]
n0
C1870	#cons1[1871]
n0
C1871	#cons1[1872]
n0
C1872	#cons1[1873]
n0
C1873	#cons1[1874]
n0
C1874	#cons1[1875]
n0
C1875	#cons1[1876]
n0
C1876	#cons1[1877]
n0
C1877	#cons1[1878]
n0
C1878	#cons1[1879]
n0
C1879	#cons1[1880]
n0
C1880	#cons1[1881]
n0
C1881	#cons1[1882]
n0
C1882	#cons1[1883]
n0
C1883	#cons1[1884]
n0
C1884	#cons1[1885]
n0
C1885	#cons1[1886]
n0
C1886	#cons1[1887]
n0
C1887	#cons1[1888]
n0
C1888	#cons1[1889]
n0
C1889	#cons1[1890]
n0
C1890	#cons1[1891]
n0
C1891	#cons1[1892]
n0
C1892	#cons1[1893]
n0
C1893	#cons1[1894]
n0
C1894	#cons1[1895]
n0
C1895	#cons1[1896]
n0
C1896	#cons1[1897]
n0
C1897	#cons1[1898]
n0
C1898	#cons1[1899]
n0
C1899	#cons1[1900]
n0
C1900	#cons1[1901]
n0
C1901	#cons1[1902]
n0
C1902	#cons1[1903]
n0
C1903	#cons1[1904]
n0
C1904	#cons1[1905]
n0
C1905	#cons1[1906]
n0
C1906	#cons1[1907]
n0
C1907	#cons1[1908]
n0
C1908	#cons1[1909]
n0
C1909	#cons1[1910]
n0
C1910	#cons1[1911]
n0
C1911	#cons1[1912]
n0
C1912	#cons1[1913]
n0
C1913	#cons1[1914]
n0
C1914	#cons1[1915]
n0
C1915	#cons1[1916]
n0
C1916	#cons1[1917]
n0
C1917	#cons1[1918]
n0
C1918	#cons1[1919]
n0
C1919	#cons1[1920]
n0
C1920	#cons1[1921]
n0
C1921	#cons1[1922]
n0
C1922	#cons1[1923]
n0
C1923	#cons1[1924]
n0
C1924	#cons1[1925]
n0
C1925	#cons1[1926]
n0
C1926	#cons1[1927]
n0
C1927	#cons1[1928]
n0
C1928	#cons1[1929]
n0
C1929	#cons1[1930]
n0
C1930	#cons1[1931]
n0
C1931	#cons1[1932]
n0
C1932	#cons1[1933]
n0
C1933	#cons1[1934]
n0
C1934	#cons1[1935]
n0
C1935	#cons1[1936]
n0
C1936	#cons1[1937]
n0
C1937	#cons1[1938]
n0
C1938	#cons1[1939]
n0
C1939	#cons1[1940]
n0
C1940	#cons1[1941]
n0
C1941	#cons1[1942]
n0
C1942	#cons1[1943]
n0
C1943	#cons1[1944]
n0
C1944	#cons1[1945]
n0
C1945	#cons1[1946]
n0
C1946	#cons1[1947]
n0
C1947	#cons1[1948]
n0
C1948	#cons1[1949]
n0
C1949	#cons1[1950]
n0
C1950	#cons1[1951]
n0
C1951	#cons1[1952]
n0
C1952	#cons1[1953]
n0
C1953	#cons1[1954]
n0
C1954	#cons1[1955]
n0
C1955	#cons1[1956]
n0
C1956	#cons1[1957]
n0
C1957	#cons1[1958]
n0
C1958	#cons1[1959]
n0
C1959	#cons1[1960]
n0
C1960	#cons1[1961]
n0
C1961	#cons1[1962]
n0
C1962	#cons1[1963]
n0
C1963	#cons1[1964]
n0
C1964	#cons1[1965]
n0
C1965	#cons1[1966]
n0
C1966	#cons1[1967]
n0
C1967	#cons1[1968]
n0
C1968	#cons1[1969]
n0
C1969	#cons1[1970]
n0
C1970	#cons1[1971]
n0
C1971	#cons1[1972]
n0
C1972	#cons1[1973]
n0
C1973	#cons1[1974]
n0
C1974	#cons1[1975]
n0
C1975	#cons1[1976]
n0
C1976	#cons1[1977]
n0
C1977	#cons1[1978]
n0
C1978	#cons1[1979]
n0
C1979	#cons1[1980]
n0
C1980	#cons1[1981]
n0
C1981	#cons1[1982]
n0
C1982	#cons1[1983]
n0
C1983	#cons1[1984]
n0
C1984	#cons1[1985]
n0
C1985	#cons1[1986]
n0
C1986	#cons1[1987]
n0
C1987	#cons1[1988]
n0
C1988	#cons1[1989]
n0
C1989	#cons1[1990]
n0
C1990	#cons1[1991]
n0
C1991	#cons1[1992]
n0
C1992	#cons1[1993]
n0
C1993	#cons1[1994]
n0
C1994	#cons1[1995]
n0
C1995	#cons1[1996]
n0
C1996	#cons1[1997]
n0
C1997	#cons1[1998]
n0
C1998	#cons1[1999]
n0
C1999	#cons1[2000]
n0
C2000	#cons1[2001]
n0
C2001	#cons1[2002]
n0
C2002	#cons1[2003]
n0
C2003	#cons1[2004]
n0
C2004	#cons1[2005]
n0
C2005	#cons1[2006]
n0
C2006	#cons1[2007]
n0
C2007	#cons1[2008]
n0
C2008	#cons1[2009]
n0
C2009	#cons1[2010]
n0
C2010	#cons1[2011]
n0
C2011	#cons1[2012]
n0
C2012	#cons1[2013]
n0
C2013	#cons1[2014]
n0
C2014	#cons1[2015]
n0
C2015	#cons1[2016]
n0
C2016	#cons1[2017]
n0
C2017	#cons1[2018]
n0
C2018	#cons1[2019]
n0
C2019	#cons1[2020]
n0
C2020	#cons1[2021]
n0
C2021	#cons1[2022]
n0
C2022	#cons1[2023]
n0
C2023	#cons1[2024]
n0
C2024	#cons1[2025]
n0
C2025	#cons1[2026]
n0
C2026	#cons1[2027]
n0
C2027	#cons1[2028]
n0
C2028	#cons1[2029]
n0
C2029	#cons1[2030]
n0
C2030	#cons1[2031]
n0
C2031	#cons1[2032]
n0
C2032	#cons1[2033]
n0
C2033	#cons1[2034]
n0
C2034	#cons1[2035]
n0
C2035	#cons1[2036]
n0
C2036	#cons1[2037]
n0
C2037	#cons1[2038]
n0
C2038	#cons1[2039]
n0
C2039	#cons1[2040]
n0
C2040	#cons1[2041]
n0
C2041	#cons1[2042]
n0
C2042	#cons1[2043]
n0
C2043	#cons1[2044]
n0
C2044	#cons1[2045]
n0
C2045	#cons1[2046]
n0
C2046	#cons1[2047]
n0
C2047	#cons1[2048]
n0
C2048	#cons1[2049]
n0
C2049	#cons1[2050]
n0
C2050	#cons1[2051]
n0
C2051	#cons1[2052]
n0
C2052	#cons1[2053]
n0
C2053	#cons1[2054]
n0
C2054	#cons1[2055]
n0
C2055	#cons1[2056]
n0
C2056	#cons1[2057]
n0
C2057	#cons1[2058]
n0
C2058	#cons1[2059]
n0
C2059	#cons1[2060]
n0
C2060	#cons1[2061]
n0
C2061	#cons1[2062]
n0
C2062	#cons1[2063]
n0
C2063	#cons1[2064]
n0
C2064	#cons1[2065]
n0
C2065	#cons1[2066]
n0
C2066	#cons1[2067]
n0
C2067	#cons1[2068]
n0
C2068	#cons1[2069]
n0
C2069	#cons1[2070]
n0
C2070	#cons1[2071]
n0
C2071	#cons1[2072]
n0
C2072	#cons1[2073]
n0
C2073	#cons1[2074]
n0
C2074	#cons1[2075]
n0
C2075	#cons1[2076]
n0
C2076	#cons1[2077]
n0
C2077	#cons1[2078]
n0
C2078	#cons1[2079]
n0
C2079	#cons1[2080]
n0
C2080	#cons1[2081]
n0
C2081	#cons1[2082]
n0
C2082	#cons1[2083]
n0
C2083	#cons1[2084]
n0
C2084	#cons1[2085]
n0
C2085	#cons1[2086]
n0
C2086	#cons1[2087]
n0
C2087	#cons1[2088]
n0
C2088	#cons1[2089]
n0
C2089	#cons1[2090]
n0
C2090	#cons1[2091]
n0
C2091	#cons1[2092]
n0
C2092	#cons1[2093]
n0
C2093	#cons1[2094]
n0
C2094	#cons1[2095]
n0
C2095	#cons1[2096]
n0
C2096	#cons1[2097]
n0
C2097	#cons1[2098]
n0
C2098	#cons1[2099]
n0
C2099	#cons1[2100]
n0
C2100	#cons1[2101]
n0
C2101	#cons1[2102]
n0
C2102	#cons1[2103]
n0
C2103	#cons1[2104]
n0
C2104	#cons1[2105]
n0
C2105	#cons1[2106]
n0
C2106	#cons1[2107]
n0
C2107	#cons1[2108]
n0
C2108	#cons1[2109]
n0
C2109	#cons1[2110]
n0
C2110	#cons1[2111]
n0
C2111	#cons1[2112]
n0
C2112	#cons1[2113]
n0
C2113	#cons1[2114]
n0
C2114	#cons1[2115]
n0
C2115	#cons1[2116]
n0
C2116	#cons1[2117]
n0
C2117	#cons1[2118]
n0
C2118	#cons1[2119]
n0
C2119	#cons1[2120]
n0
C2120	#cons1[2121]
n0
C2121	#cons1[2122]
n0
C2122	#cons1[2123]
n0
C2123	#cons1[2124]
n0
C2124	#cons1[2125]
n0
C2125	#cons1[2126]
n0
C2126	#cons1[2127]
n0
C2127	#cons1[2128]
n0
C2128	#cons1[2129]
n0
C2129	#cons1[2130]
n0
C2130	#cons1[2131]
n0
C2131	#cons1[2132]
n0
C2132	#cons1[2133]
n0
C2133	#cons1[2134]
n0
C2134	#cons1[2135]
n0
C2135	#cons1[2136]
n0
C2136	#cons1[2137]
n0
C2137	#cons1[2138]
n0
C2138	#cons1[2139]
n0
C2139	#cons1[2140]
n0
C2140	#cons1[2141]
n0
C2141	#cons1[2142]
n0
C2142	#cons1[2143]
n0
C2143	#cons1[2144]
n0
C2144	#cons1[2145]
n0
C2145	#cons1[2146]
n0
C2146	#cons1[2147]
n0
C2147	#cons1[2148]
n0
C2148	#cons1[2149]
n0
C2149	#cons1[2150]
n0
C2150	#cons1[2151]
n0
C2151	#cons1[2152]
n0
C2152	#cons1[2153]
n0
C2153	#cons1[2154]
n0
C2154	#cons1[2155]
n0
C2155	#cons1[2156]
n0
C2156	#cons1[2157]
n0
C2157	#cons1[2158]
n0
C2158	#cons1[2159]
n0
C2159	#cons1[2160]
n0
C2160	#cons1[2161]
n0
C2161	#cons1[2162]
n0
C2162	#cons1[2163]
n0
C2163	#cons1[2164]
n0
C2164	#cons1[2165]
n0
C2165	#cons1[2166]
n0
C2166	#cons1[2167]
n0
C2167	#cons1[2168]
n0
C2168	#cons1[2169]
n0
C2169	#cons1[2170]
n0
C2170	#cons1[2171]
n0
C2171	#cons1[2172]
n0
C2172	#cons1[2173]
n0
C2173	#cons1[2174]
n0
C2174	#cons1[2175]
n0
C2175	#cons1[2176]
n0
C2176	#cons1[2177]
n0
C2177	#cons1[2178]
n0
C2178	#cons1[2179]
n0
C2179	#cons1[2180]
n0
C2180	#cons1[2181]
n0
C2181	#cons1[2182]
n0
C2182	#cons1[2183]
n0
C2183	#cons1[2184]
n0
C2184	#cons1[2185]
n0
C2185	#cons1[2186]
n0
C2186	#cons1[2187]
n0
C2187	#cons1[2188]
n0
C2188	#cons1[2189]
n0
C2189	#cons1[2190]
n0
C2190	#cons1[2191]
n0
C2191	#cons1[2192]
n0
C2192	#cons1[2193]
n0
C2193	#cons1[2194]
n0
C2194	#cons1[2195]
n0
C2195	#cons1[2196]
n0
C2196	#cons1[2197]
n0
C2197	#cons1[2198]
n0
C2198	#cons1[2199]
n0
C2199	#cons1[2200]
n0
C2200	#cons1[2201]
n0
C2201	#cons1[2202]
n0
C2202	#cons1[2203]
n0
C2203	#cons1[2204]
n0
C2204	#cons1[2205]
n0
C2205	#cons1[2206]
n0
C2206	#cons1[2207]
n0
C2207	#cons1[2208]
n0
C2208	#cons1[2209]
n0
C2209	#cons1[2210]
n0
C2210	#cons1[2211]
n0
C2211	#cons1[2212]
n0
C2212	#cons1[2213]
n0
C2213	#cons1[2214]
n0
C2214	#cons1[2215]
n0
C2215	#cons1[2216]
n0
C2216	#cons1[2217]
n0
C2217	#cons1[2218]
n0
C2218	#cons1[2219]
n0
C2219	#cons1[2220]
n0
C2220	#cons1[2221]
n0
C2221	#cons1[2222]
n0
C2222	#cons1[2223]
n0
C2223	#cons1[2224]
n0
C2224	#cons1[2225]
n0
C2225	#cons1[2226]
n0
C2226	#cons1[2227]
n0
C2227	#cons1[2228]
n0
C2228	#cons1[2229]
n0
C2229	#cons1[2230]
n0
C2230	#cons1[2231]
n0
C2231	#cons1[2232]
n0
C2232	#cons1[2233]
n0
C2233	#cons1[2234]
n0
C2234	#cons1[2235]
n0
C2235	#cons1[2236]
n0
C2236	#cons1[2237]
n0
C2237	#cons1[2238]
n0
C2238	#cons1[2239]
n0
C2239	#cons1[2240]
n0
C2240	#cons1[2241]
n0
C2241	#cons1[2242]
n0
C2242	#cons1[2243]
n0
C2243	#cons1[2244]
n0
C2244	#cons1[2245]
n0
C2245	#cons1[2246]
n0
C2246	#cons1[2247]
n0
C2247	#cons1[2248]
n0
C2248	#cons1[2249]
n0
C2249	#cons1[2250]
n0
C2250	#cons1[2251]
n0
C2251	#cons1[2252]
n0
C2252	#cons1[2253]
n0
C2253	#cons1[2254]
n0
C2254	#cons1[2255]
n0
C2255	#cons1[2256]
n0
C2256	#cons1[2257]
n0
C2257	#cons1[2258]
n0
C2258	#cons1[2259]
n0
C2259	#cons1[2260]
n0
C2260	#cons1[2261]
n0
C2261	#cons1[2262]
n0
C2262	#cons1[2263]
n0
C2263	#cons1[2264]
n0
C2264	#cons1[2265]
n0
C2265	#cons1[2266]
n0
C2266	#cons1[2267]
n0
C2267	#cons1[2268]
n0
C2268	#cons1[2269]
n0
C2269	#cons1[2270]
n0
C2270	#cons1[2271]
n0
C2271	#cons1[2272]
n0
C2272	#cons1[2273]
n0
C2273	#cons1[2274]
n0
C2274	#cons1[2275]
n0
C2275	#cons1[2276]
n0
C2276	#cons1[2277]
n0
C2277	#cons1[2278]
n0
C2278	#cons1[2279]
n0
C2279	#cons1[2280]
n0
C2280	#cons1[2281]
n0
C2281	#cons1[2282]
n0
C2282	#cons1[2283]
n0
C2283	#cons1[2284]
n0
C2284	#cons1[2285]
n0
C2285	#cons1[2286]
n0
C2286	#cons1[2287]
n0
C2287	#cons1[2288]
n0
C2288	#cons1[2289]
n0
C2289	#cons1[2290]
n0
C2290	#cons1[2291]
n0
C2291	#cons1[2292]
n0
C2292	#cons1[2293]
n0
C2293	#cons1[2294]
n0
C2294	#cons1[2295]
n0
C2295	#cons1[2296]
n0
C2296	#cons1[2297]
n0
C2297	#cons1[2298]
n0
C2298	#cons1[2299]
n0
C2299	#cons1[2300]
n0
C2300	#cons1[2301]
n0
C2301	#cons1[2302]
n0
C2302	#cons1[2303]
n0
C2303	#cons1[2304]
n0
C2304	#cons1[2305]
n0
C2305	#cons1[2306]
n0
C2306	#cons1[2307]
n0
C2307	#cons1[2308]
n0
C2308	#cons1[2309]
n0
C2309	#cons1[2310]
n0
C2310	#cons1[2311]
n0
C2311	#cons1[2312]
n0
C2312	#cons1[2313]
n0
C2313	#cons1[2314]
n0
C2314	#cons1[2315]
n0
C2315	#cons1[2316]
n0
C2316	#cons1[2317]
n0
C2317	#cons1[2318]
n0
C2318	#cons1[2319]
n0
C2319	#cons1[2320]
n0
C2320	#cons1[2321]
n0
C2321	#cons1[2322]
n0
C2322	#cons1[2323]
n0
C2323	#cons1[2324]
n0
C2324	#cons1[2325]
n0
C2325	#cons1[2326]
n0
C2326	#cons1[2327]
n0
C2327	#cons1[2328]
n0
C2328	#cons1[2329]
n0
C2329	#cons1[2330]
n0
C2330	#cons1[2331]
n0
C2331	#cons1[2332]
n0
C2332	#cons1[2333]
n0
C2333	#cons1[2334]
n0
C2334	#cons1[2335]
n0
C2335	#cons1[2336]
n0
C2336	#cons1[2337]
n0
C2337	#cons1[2338]
n0
C2338	#cons1[2339]
n0
C2339	#cons1[2340]
n0
C2340	#cons1[2341]
n0
C2341	#cons1[2342]
n0
C2342	#cons1[2343]
n0
C2343	#cons1[2344]
n0
C2344	#cons1[2345]
n0
C2345	#cons1[2346]
n0
C2346	#cons1[2347]
n0
C2347	#cons1[2348]
n0
C2348	#cons1[2349]
n0
C2349	#cons1[2350]
n0
C2350	#cons1[2351]
n0
C2351	#cons1[2352]
n0
C2352	#cons1[2353]
n0
C2353	#cons1[2354]
n0
C2354	#cons1[2355]
n0
C2355	#cons1[2356]
n0
C2356	#cons1[2357]
n0
C2357	#cons1[2358]
n0
C2358	#cons1[2359]
n0
C2359	#cons1[2360]
n0
C2360	#cons1[2361]
n0
C2361	#cons1[2362]
n0
C2362	#cons1[2363]
n0
C2363	#cons1[2364]
n0
C2364	#cons1[2365]
n0
C2365	#cons1[2366]
n0
C2366	#cons1[2367]
n0
C2367	#cons1[2368]
n0
C2368	#cons1[2369]
n0
C2369	#cons1[2370]
n0
C2370	#cons1[2371]
n0
C2371	#cons1[2372]
n0
C2372	#cons1[2373]
n0
C2373	#cons1[2374]
n0
C2374	#cons1[2375]
n0
C2375	#cons1[2376]
n0
C2376	#cons1[2377]
n0
C2377	#cons1[2378]
n0
C2378	#cons1[2379]
n0
C2379	#cons1[2380]
n0
C2380	#cons1[2381]
n0
C2381	#cons1[2382]
n0
C2382	#cons1[2383]
n0
C2383	#cons1[2384]
n0
C2384	#cons1[2385]
n0
C2385	#cons1[2386]
n0
C2386	#cons1[2387]
n0
C2387	#cons1[2388]
n0
C2388	#cons1[2389]
n0
C2389	#cons1[2390]
n0
C2390	#cons1[2391]
n0
C2391	#cons1[2392]
n0
C2392	#cons1[2393]
n0
C2393	#cons1[2394]
n0
C2394	#cons1[2395]
n0
C2395	#cons1[2396]
n0
C2396	#cons1[2397]
n0
C2397	#cons1[2398]
n0
C2398	#cons1[2399]
n0
C2399	#cons1[2400]
n0
C2400	#cons1[2401]
n0
C2401	#cons1[2402]
n0
C2402	#cons1[2403]
n0
C2403	#cons1[2404]
n0
C2404	#cons1[2405]
n0
C2405	#cons1[2406]
n0
C2406	#cons1[2407]
n0
C2407	#cons1[2408]
n0
C2408	#cons1[2409]
n0
C2409	#cons1[2410]
n0
C2410	#cons1[2411]
n0
C2411	#cons1[2412]
n0
C2412	#cons1[2413]
n0
C2413	#cons1[2414]
n0
C2414	#cons1[2415]
n0
C2415	#cons1[2416]
n0
C2416	#cons1[2417]
n0
C2417	#cons1[2418]
n0
C2418	#cons1[2419]
n0
C2419	#cons1[2420]
n0
C2420	#cons1[2421]
n0
C2421	#cons1[2422]
n0
C2422	#cons1[2423]
n0
C2423	#cons1[2424]
n0
C2424	#cons1[2425]
n0
C2425	#cons1[2426]
n0
C2426	#cons1[2427]
n0
C2427	#cons1[2428]
n0
C2428	#cons1[2429]
n0
C2429	#cons1[2430]
n0
C2430	#cons1[2431]
n0
C2431	#cons1[2432]
n0
C2432	#cons1[2433]
n0
C2433	#cons1[2434]
n0
C2434	#cons1[2435]
n0
C2435	#cons1[2436]
n0
C2436	#cons1[2437]
n0
C2437	#cons1[2438]
n0
C2438	#cons1[2439]
n0
C2439	#cons1[2440]
n0
C2440	#cons1[2441]
n0
C2441	#cons1[2442]
n0
C2442	#cons1[2443]
n0
C2443	#cons1[2444]
n0
C2444	#cons1[2445]
n0
C2445	#cons1[2446]
n0
C2446	#cons1[2447]
n0
C2447	#cons1[2448]
n0
C2448	#cons1[2449]
n0
C2449	#cons1[2450]
n0
C2450	#cons1[2451]
n0
C2451	#cons1[2452]
n0
C2452	#cons1[2453]
n0
C2453	#cons1[2454]
n0
C2454	#cons1[2455]
n0
C2455	#cons1[2456]
n0
C2456	#cons1[2457]
n0
C2457	#cons1[2458]
n0
C2458	#cons1[2459]
n0
C2459	#cons1[2460]
n0
C2460	#cons1[2461]
n0
C2461	#cons1[2462]
n0
C2462	#cons1[2463]
n0
C2463	#cons1[2464]
n0
C2464	#cons1[2465]
n0
C2465	#cons1[2466]
n0
C2466	#cons1[2467]
n0
C2467	#cons1[2468]
n0
C2468	#cons1[2469]
n0
C2469	#cons1[2470]
n0
C2470	#cons1[2471]
n0
C2471	#cons1[2472]
n0
C2472	#cons1[2473]
n0
C2473	#cons1[2474]
n0
C2474	#cons1[2475]
n0
C2475	#cons1[2476]
n0
C2476	#cons1[2477]
n0
C2477	#cons1[2478]
n0
C2478	#cons1[2479]
n0
C2479	#cons1[2480]
n0
C2480	#cons1[2481]
n0
C2481	#cons1[2482]
n0
C2482	#cons1[2483]
n0
C2483	#cons1[2484]
n0
C2484	#cons1[2485]
n0
C2485	#cons1[2486]
n0
C2486	#cons1[2487]
n0
C2487	#cons1[2488]
n0
C2488	#cons1[2489]
n0
C2489	#cons1[2490]
n0
C2490	#cons1[2491]
n0
C2491	#cons1[2492]
n0
C2492	#cons1[2493]
n0
C2493	#cons1[2494]
n0
C2494	#cons1[2495]
n0
C2495	#cons1[2496]
n0
C2496	#cons1[2497]
n0
C2497	#cons1[2498]
n0
C2498	#cons1[2499]
n0
C2499	#cons1[2500]
n0
O0 0	#f
o0	#+
o54	# sumlist
5000	# (n)
o2	#*
n6.666666666666667e-05
o5	#^
v0	#x[1]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v0	#x[1]
n2
o2	#*
v0	#x[1]
v1	#x[2]
o5	#^
v1	#x[2]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1	#x[2]
n2
o2	#*
v1	#x[2]
v2	#x[3]
o5	#^
v2	#x[3]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2	#x[3]
n2
o2	#*
v2	#x[3]
v3	#x[4]
o5	#^
v3	#x[4]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v3	#x[4]
n2
o2	#*
v3	#x[4]
v4	#x[5]
o5	#^
v4	#x[5]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v4	#x[5]
n2
o2	#*
v4	#x[5]
v5	#x[6]
o5	#^
v5	#x[6]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v5	#x[6]
n2
o2	#*
v5	#x[6]
v6	#x[7]
o5	#^
v6	#x[7]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v6	#x[7]
n2
o2	#*
v6	#x[7]
v7	#x[8]
o5	#^
v7	#x[8]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v7	#x[8]
n2
o2	#*
v7	#x[8]
v8	#x[9]
o5	#^
v8	#x[9]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v8	#x[9]
n2
o2	#*
v8	#x[9]
v9	#x[10]
o5	#^
v9	#x[10]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v9	#x[10]
n2
o2	#*
v9	#x[10]
v10	#x[11]
o5	#^
v10	#x[11]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v10	#x[11]
n2
o2	#*
v10	#x[11]
v11	#x[12]
o5	#^
v11	#x[12]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v11	#x[12]
n2
o2	#*
v11	#x[12]
v12	#x[13]
o5	#^
v12	#x[13]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v12	#x[13]
n2
o2	#*
v12	#x[13]
v13	#x[14]
o5	#^
v13	#x[14]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v13	#x[14]
n2
o2	#*
v13	#x[14]
v14	#x[15]
o5	#^
v14	#x[15]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v14	#x[15]
n2
o2	#*
v14	#x[15]
v15	#x[16]
o5	#^
v15	#x[16]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v15	#x[16]
n2
o2	#*
v15	#x[16]
v16	#x[17]
o5	#^
v16	#x[17]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v16	#x[17]
n2
o2	#*
v16	#x[17]
v17	#x[18]
o5	#^
v17	#x[18]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v17	#x[18]
n2
o2	#*
v17	#x[18]
v18	#x[19]
o5	#^
v18	#x[19]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v18	#x[19]
n2
o2	#*
v18	#x[19]
v19	#x[20]
o5	#^
v19	#x[20]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v19	#x[20]
n2
o2	#*
v19	#x[20]
v20	#x[21]
o5	#^
v20	#x[21]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v20	#x[21]
n2
o2	#*
v20	#x[21]
v21	#x[22]
o5	#^
v21	#x[22]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v21	#x[22]
n2
o2	#*
v21	#x[22]
v22	#x[23]
o5	#^
v22	#x[23]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v22	#x[23]
n2
o2	#*
v22	#x[23]
v23	#x[24]
o5	#^
v23	#x[24]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v23	#x[24]
n2
o2	#*
v23	#x[24]
v24	#x[25]
o5	#^
v24	#x[25]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v24	#x[25]
n2
o2	#*
v24	#x[25]
v25	#x[26]
o5	#^
v25	#x[26]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v25	#x[26]
n2
o2	#*
v25	#x[26]
v26	#x[27]
o5	#^
v26	#x[27]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v26	#x[27]
n2
o2	#*
v26	#x[27]
v27	#x[28]
o5	#^
v27	#x[28]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v27	#x[28]
n2
o2	#*
v27	#x[28]
v28	#x[29]
o5	#^
v28	#x[29]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v28	#x[29]
n2
o2	#*
v28	#x[29]
v29	#x[30]
o5	#^
v29	#x[30]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v29	#x[30]
n2
o2	#*
v29	#x[30]
v30	#x[31]
o5	#^
v30	#x[31]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v30	#x[31]
n2
o2	#*
v30	#x[31]
v31	#x[32]
o5	#^
v31	#x[32]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v31	#x[32]
n2
o2	#*
v31	#x[32]
v32	#x[33]
o5	#^
v32	#x[33]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v32	#x[33]
n2
o2	#*
v32	#x[33]
v33	#x[34]
o5	#^
v33	#x[34]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v33	#x[34]
n2
o2	#*
v33	#x[34]
v34	#x[35]
o5	#^
v34	#x[35]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v34	#x[35]
n2
o2	#*
v34	#x[35]
v35	#x[36]
o5	#^
v35	#x[36]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v35	#x[36]
n2
o2	#*
v35	#x[36]
v36	#x[37]
o5	#^
v36	#x[37]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v36	#x[37]
n2
o2	#*
v36	#x[37]
v37	#x[38]
o5	#^
v37	#x[38]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v37	#x[38]
n2
o2	#*
v37	#x[38]
v38	#x[39]
o5	#^
v38	#x[39]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v38	#x[39]
n2
o2	#*
v38	#x[39]
v39	#x[40]
o5	#^
v39	#x[40]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v39	#x[40]
n2
o2	#*
v39	#x[40]
v40	#x[41]
o5	#^
v40	#x[41]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v40	#x[41]
n2
o2	#*
v40	#x[41]
v41	#x[42]
o5	#^
v41	#x[42]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v41	#x[42]
n2
o2	#*
v41	#x[42]
v42	#x[43]
o5	#^
v42	#x[43]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v42	#x[43]
n2
o2	#*
v42	#x[43]
v43	#x[44]
o5	#^
v43	#x[44]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v43	#x[44]
n2
o2	#*
v43	#x[44]
v44	#x[45]
o5	#^
v44	#x[45]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v44	#x[45]
n2
o2	#*
v44	#x[45]
v45	#x[46]
o5	#^
v45	#x[46]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v45	#x[46]
n2
o2	#*
v45	#x[46]
v46	#x[47]
o5	#^
v46	#x[47]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v46	#x[47]
n2
o2	#*
v46	#x[47]
v47	#x[48]
o5	#^
v47	#x[48]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v47	#x[48]
n2
o2	#*
v47	#x[48]
v48	#x[49]
o5	#^
v48	#x[49]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v48	#x[49]
n2
o2	#*
v48	#x[49]
v49	#x[50]
o5	#^
v49	#x[50]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v49	#x[50]
n2
o2	#*
v49	#x[50]
v50	#x[51]
o5	#^
v50	#x[51]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v50	#x[51]
n2
o2	#*
v50	#x[51]
v51	#x[52]
o5	#^
v51	#x[52]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v51	#x[52]
n2
o2	#*
v51	#x[52]
v52	#x[53]
o5	#^
v52	#x[53]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v52	#x[53]
n2
o2	#*
v52	#x[53]
v53	#x[54]
o5	#^
v53	#x[54]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v53	#x[54]
n2
o2	#*
v53	#x[54]
v54	#x[55]
o5	#^
v54	#x[55]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v54	#x[55]
n2
o2	#*
v54	#x[55]
v55	#x[56]
o5	#^
v55	#x[56]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v55	#x[56]
n2
o2	#*
v55	#x[56]
v56	#x[57]
o5	#^
v56	#x[57]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v56	#x[57]
n2
o2	#*
v56	#x[57]
v57	#x[58]
o5	#^
v57	#x[58]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v57	#x[58]
n2
o2	#*
v57	#x[58]
v58	#x[59]
o5	#^
v58	#x[59]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v58	#x[59]
n2
o2	#*
v58	#x[59]
v59	#x[60]
o5	#^
v59	#x[60]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v59	#x[60]
n2
o2	#*
v59	#x[60]
v60	#x[61]
o5	#^
v60	#x[61]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v60	#x[61]
n2
o2	#*
v60	#x[61]
v61	#x[62]
o5	#^
v61	#x[62]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v61	#x[62]
n2
o2	#*
v61	#x[62]
v62	#x[63]
o5	#^
v62	#x[63]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v62	#x[63]
n2
o2	#*
v62	#x[63]
v63	#x[64]
o5	#^
v63	#x[64]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v63	#x[64]
n2
o2	#*
v63	#x[64]
v64	#x[65]
o5	#^
v64	#x[65]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v64	#x[65]
n2
o2	#*
v64	#x[65]
v65	#x[66]
o5	#^
v65	#x[66]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v65	#x[66]
n2
o2	#*
v65	#x[66]
v66	#x[67]
o5	#^
v66	#x[67]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v66	#x[67]
n2
o2	#*
v66	#x[67]
v67	#x[68]
o5	#^
v67	#x[68]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v67	#x[68]
n2
o2	#*
v67	#x[68]
v68	#x[69]
o5	#^
v68	#x[69]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v68	#x[69]
n2
o2	#*
v68	#x[69]
v69	#x[70]
o5	#^
v69	#x[70]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v69	#x[70]
n2
o2	#*
v69	#x[70]
v70	#x[71]
o5	#^
v70	#x[71]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v70	#x[71]
n2
o2	#*
v70	#x[71]
v71	#x[72]
o5	#^
v71	#x[72]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v71	#x[72]
n2
o2	#*
v71	#x[72]
v72	#x[73]
o5	#^
v72	#x[73]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v72	#x[73]
n2
o2	#*
v72	#x[73]
v73	#x[74]
o5	#^
v73	#x[74]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v73	#x[74]
n2
o2	#*
v73	#x[74]
v74	#x[75]
o5	#^
v74	#x[75]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v74	#x[75]
n2
o2	#*
v74	#x[75]
v75	#x[76]
o5	#^
v75	#x[76]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v75	#x[76]
n2
o2	#*
v75	#x[76]
v76	#x[77]
o5	#^
v76	#x[77]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v76	#x[77]
n2
o2	#*
v76	#x[77]
v77	#x[78]
o5	#^
v77	#x[78]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v77	#x[78]
n2
o2	#*
v77	#x[78]
v78	#x[79]
o5	#^
v78	#x[79]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v78	#x[79]
n2
o2	#*
v78	#x[79]
v79	#x[80]
o5	#^
v79	#x[80]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v79	#x[80]
n2
o2	#*
v79	#x[80]
v80	#x[81]
o5	#^
v80	#x[81]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v80	#x[81]
n2
o2	#*
v80	#x[81]
v81	#x[82]
o5	#^
v81	#x[82]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v81	#x[82]
n2
o2	#*
v81	#x[82]
v82	#x[83]
o5	#^
v82	#x[83]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v82	#x[83]
n2
o2	#*
v82	#x[83]
v83	#x[84]
o5	#^
v83	#x[84]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v83	#x[84]
n2
o2	#*
v83	#x[84]
v84	#x[85]
o5	#^
v84	#x[85]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v84	#x[85]
n2
o2	#*
v84	#x[85]
v85	#x[86]
o5	#^
v85	#x[86]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v85	#x[86]
n2
o2	#*
v85	#x[86]
v86	#x[87]
o5	#^
v86	#x[87]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v86	#x[87]
n2
o2	#*
v86	#x[87]
v87	#x[88]
o5	#^
v87	#x[88]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v87	#x[88]
n2
o2	#*
v87	#x[88]
v88	#x[89]
o5	#^
v88	#x[89]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v88	#x[89]
n2
o2	#*
v88	#x[89]
v89	#x[90]
o5	#^
v89	#x[90]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v89	#x[90]
n2
o2	#*
v89	#x[90]
v90	#x[91]
o5	#^
v90	#x[91]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v90	#x[91]
n2
o2	#*
v90	#x[91]
v91	#x[92]
o5	#^
v91	#x[92]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v91	#x[92]
n2
o2	#*
v91	#x[92]
v92	#x[93]
o5	#^
v92	#x[93]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v92	#x[93]
n2
o2	#*
v92	#x[93]
v93	#x[94]
o5	#^
v93	#x[94]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v93	#x[94]
n2
o2	#*
v93	#x[94]
v94	#x[95]
o5	#^
v94	#x[95]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v94	#x[95]
n2
o2	#*
v94	#x[95]
v95	#x[96]
o5	#^
v95	#x[96]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v95	#x[96]
n2
o2	#*
v95	#x[96]
v96	#x[97]
o5	#^
v96	#x[97]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v96	#x[97]
n2
o2	#*
v96	#x[97]
v97	#x[98]
o5	#^
v97	#x[98]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v97	#x[98]
n2
o2	#*
v97	#x[98]
v98	#x[99]
o5	#^
v98	#x[99]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v98	#x[99]
n2
o2	#*
v98	#x[99]
v99	#x[100]
o5	#^
v99	#x[100]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v99	#x[100]
n2
o2	#*
v99	#x[100]
v100	#x[101]
o5	#^
v100	#x[101]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v100	#x[101]
n2
o2	#*
v100	#x[101]
v101	#x[102]
o5	#^
v101	#x[102]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v101	#x[102]
n2
o2	#*
v101	#x[102]
v102	#x[103]
o5	#^
v102	#x[103]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v102	#x[103]
n2
o2	#*
v102	#x[103]
v103	#x[104]
o5	#^
v103	#x[104]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v103	#x[104]
n2
o2	#*
v103	#x[104]
v104	#x[105]
o5	#^
v104	#x[105]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v104	#x[105]
n2
o2	#*
v104	#x[105]
v105	#x[106]
o5	#^
v105	#x[106]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v105	#x[106]
n2
o2	#*
v105	#x[106]
v106	#x[107]
o5	#^
v106	#x[107]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v106	#x[107]
n2
o2	#*
v106	#x[107]
v107	#x[108]
o5	#^
v107	#x[108]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v107	#x[108]
n2
o2	#*
v107	#x[108]
v108	#x[109]
o5	#^
v108	#x[109]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v108	#x[109]
n2
o2	#*
v108	#x[109]
v109	#x[110]
o5	#^
v109	#x[110]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v109	#x[110]
n2
o2	#*
v109	#x[110]
v110	#x[111]
o5	#^
v110	#x[111]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v110	#x[111]
n2
o2	#*
v110	#x[111]
v111	#x[112]
o5	#^
v111	#x[112]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v111	#x[112]
n2
o2	#*
v111	#x[112]
v112	#x[113]
o5	#^
v112	#x[113]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v112	#x[113]
n2
o2	#*
v112	#x[113]
v113	#x[114]
o5	#^
v113	#x[114]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v113	#x[114]
n2
o2	#*
v113	#x[114]
v114	#x[115]
o5	#^
v114	#x[115]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v114	#x[115]
n2
o2	#*
v114	#x[115]
v115	#x[116]
o5	#^
v115	#x[116]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v115	#x[116]
n2
o2	#*
v115	#x[116]
v116	#x[117]
o5	#^
v116	#x[117]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v116	#x[117]
n2
o2	#*
v116	#x[117]
v117	#x[118]
o5	#^
v117	#x[118]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v117	#x[118]
n2
o2	#*
v117	#x[118]
v118	#x[119]
o5	#^
v118	#x[119]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v118	#x[119]
n2
o2	#*
v118	#x[119]
v119	#x[120]
o5	#^
v119	#x[120]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v119	#x[120]
n2
o2	#*
v119	#x[120]
v120	#x[121]
o5	#^
v120	#x[121]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v120	#x[121]
n2
o2	#*
v120	#x[121]
v121	#x[122]
o5	#^
v121	#x[122]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v121	#x[122]
n2
o2	#*
v121	#x[122]
v122	#x[123]
o5	#^
v122	#x[123]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v122	#x[123]
n2
o2	#*
v122	#x[123]
v123	#x[124]
o5	#^
v123	#x[124]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v123	#x[124]
n2
o2	#*
v123	#x[124]
v124	#x[125]
o5	#^
v124	#x[125]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v124	#x[125]
n2
o2	#*
v124	#x[125]
v125	#x[126]
o5	#^
v125	#x[126]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v125	#x[126]
n2
o2	#*
v125	#x[126]
v126	#x[127]
o5	#^
v126	#x[127]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v126	#x[127]
n2
o2	#*
v126	#x[127]
v127	#x[128]
o5	#^
v127	#x[128]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v127	#x[128]
n2
o2	#*
v127	#x[128]
v128	#x[129]
o5	#^
v128	#x[129]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v128	#x[129]
n2
o2	#*
v128	#x[129]
v129	#x[130]
o5	#^
v129	#x[130]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v129	#x[130]
n2
o2	#*
v129	#x[130]
v130	#x[131]
o5	#^
v130	#x[131]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v130	#x[131]
n2
o2	#*
v130	#x[131]
v131	#x[132]
o5	#^
v131	#x[132]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v131	#x[132]
n2
o2	#*
v131	#x[132]
v132	#x[133]
o5	#^
v132	#x[133]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v132	#x[133]
n2
o2	#*
v132	#x[133]
v133	#x[134]
o5	#^
v133	#x[134]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v133	#x[134]
n2
o2	#*
v133	#x[134]
v134	#x[135]
o5	#^
v134	#x[135]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v134	#x[135]
n2
o2	#*
v134	#x[135]
v135	#x[136]
o5	#^
v135	#x[136]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v135	#x[136]
n2
o2	#*
v135	#x[136]
v136	#x[137]
o5	#^
v136	#x[137]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v136	#x[137]
n2
o2	#*
v136	#x[137]
v137	#x[138]
o5	#^
v137	#x[138]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v137	#x[138]
n2
o2	#*
v137	#x[138]
v138	#x[139]
o5	#^
v138	#x[139]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v138	#x[139]
n2
o2	#*
v138	#x[139]
v139	#x[140]
o5	#^
v139	#x[140]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v139	#x[140]
n2
o2	#*
v139	#x[140]
v140	#x[141]
o5	#^
v140	#x[141]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v140	#x[141]
n2
o2	#*
v140	#x[141]
v141	#x[142]
o5	#^
v141	#x[142]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v141	#x[142]
n2
o2	#*
v141	#x[142]
v142	#x[143]
o5	#^
v142	#x[143]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v142	#x[143]
n2
o2	#*
v142	#x[143]
v143	#x[144]
o5	#^
v143	#x[144]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v143	#x[144]
n2
o2	#*
v143	#x[144]
v144	#x[145]
o5	#^
v144	#x[145]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v144	#x[145]
n2
o2	#*
v144	#x[145]
v145	#x[146]
o5	#^
v145	#x[146]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v145	#x[146]
n2
o2	#*
v145	#x[146]
v146	#x[147]
o5	#^
v146	#x[147]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v146	#x[147]
n2
o2	#*
v146	#x[147]
v147	#x[148]
o5	#^
v147	#x[148]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v147	#x[148]
n2
o2	#*
v147	#x[148]
v148	#x[149]
o5	#^
v148	#x[149]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v148	#x[149]
n2
o2	#*
v148	#x[149]
v149	#x[150]
o5	#^
v149	#x[150]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v149	#x[150]
n2
o2	#*
v149	#x[150]
v150	#x[151]
o5	#^
v150	#x[151]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v150	#x[151]
n2
o2	#*
v150	#x[151]
v151	#x[152]
o5	#^
v151	#x[152]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v151	#x[152]
n2
o2	#*
v151	#x[152]
v152	#x[153]
o5	#^
v152	#x[153]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v152	#x[153]
n2
o2	#*
v152	#x[153]
v153	#x[154]
o5	#^
v153	#x[154]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v153	#x[154]
n2
o2	#*
v153	#x[154]
v154	#x[155]
o5	#^
v154	#x[155]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v154	#x[155]
n2
o2	#*
v154	#x[155]
v155	#x[156]
o5	#^
v155	#x[156]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v155	#x[156]
n2
o2	#*
v155	#x[156]
v156	#x[157]
o5	#^
v156	#x[157]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v156	#x[157]
n2
o2	#*
v156	#x[157]
v157	#x[158]
o5	#^
v157	#x[158]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v157	#x[158]
n2
o2	#*
v157	#x[158]
v158	#x[159]
o5	#^
v158	#x[159]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v158	#x[159]
n2
o2	#*
v158	#x[159]
v159	#x[160]
o5	#^
v159	#x[160]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v159	#x[160]
n2
o2	#*
v159	#x[160]
v160	#x[161]
o5	#^
v160	#x[161]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v160	#x[161]
n2
o2	#*
v160	#x[161]
v161	#x[162]
o5	#^
v161	#x[162]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v161	#x[162]
n2
o2	#*
v161	#x[162]
v162	#x[163]
o5	#^
v162	#x[163]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v162	#x[163]
n2
o2	#*
v162	#x[163]
v163	#x[164]
o5	#^
v163	#x[164]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v163	#x[164]
n2
o2	#*
v163	#x[164]
v164	#x[165]
o5	#^
v164	#x[165]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v164	#x[165]
n2
o2	#*
v164	#x[165]
v165	#x[166]
o5	#^
v165	#x[166]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v165	#x[166]
n2
o2	#*
v165	#x[166]
v166	#x[167]
o5	#^
v166	#x[167]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v166	#x[167]
n2
o2	#*
v166	#x[167]
v167	#x[168]
o5	#^
v167	#x[168]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v167	#x[168]
n2
o2	#*
v167	#x[168]
v168	#x[169]
o5	#^
v168	#x[169]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v168	#x[169]
n2
o2	#*
v168	#x[169]
v169	#x[170]
o5	#^
v169	#x[170]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v169	#x[170]
n2
o2	#*
v169	#x[170]
v170	#x[171]
o5	#^
v170	#x[171]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v170	#x[171]
n2
o2	#*
v170	#x[171]
v171	#x[172]
o5	#^
v171	#x[172]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v171	#x[172]
n2
o2	#*
v171	#x[172]
v172	#x[173]
o5	#^
v172	#x[173]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v172	#x[173]
n2
o2	#*
v172	#x[173]
v173	#x[174]
o5	#^
v173	#x[174]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v173	#x[174]
n2
o2	#*
v173	#x[174]
v174	#x[175]
o5	#^
v174	#x[175]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v174	#x[175]
n2
o2	#*
v174	#x[175]
v175	#x[176]
o5	#^
v175	#x[176]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v175	#x[176]
n2
o2	#*
v175	#x[176]
v176	#x[177]
o5	#^
v176	#x[177]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v176	#x[177]
n2
o2	#*
v176	#x[177]
v177	#x[178]
o5	#^
v177	#x[178]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v177	#x[178]
n2
o2	#*
v177	#x[178]
v178	#x[179]
o5	#^
v178	#x[179]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v178	#x[179]
n2
o2	#*
v178	#x[179]
v179	#x[180]
o5	#^
v179	#x[180]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v179	#x[180]
n2
o2	#*
v179	#x[180]
v180	#x[181]
o5	#^
v180	#x[181]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v180	#x[181]
n2
o2	#*
v180	#x[181]
v181	#x[182]
o5	#^
v181	#x[182]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v181	#x[182]
n2
o2	#*
v181	#x[182]
v182	#x[183]
o5	#^
v182	#x[183]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v182	#x[183]
n2
o2	#*
v182	#x[183]
v183	#x[184]
o5	#^
v183	#x[184]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v183	#x[184]
n2
o2	#*
v183	#x[184]
v184	#x[185]
o5	#^
v184	#x[185]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v184	#x[185]
n2
o2	#*
v184	#x[185]
v185	#x[186]
o5	#^
v185	#x[186]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v185	#x[186]
n2
o2	#*
v185	#x[186]
v186	#x[187]
o5	#^
v186	#x[187]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v186	#x[187]
n2
o2	#*
v186	#x[187]
v187	#x[188]
o5	#^
v187	#x[188]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v187	#x[188]
n2
o2	#*
v187	#x[188]
v188	#x[189]
o5	#^
v188	#x[189]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v188	#x[189]
n2
o2	#*
v188	#x[189]
v189	#x[190]
o5	#^
v189	#x[190]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v189	#x[190]
n2
o2	#*
v189	#x[190]
v190	#x[191]
o5	#^
v190	#x[191]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v190	#x[191]
n2
o2	#*
v190	#x[191]
v191	#x[192]
o5	#^
v191	#x[192]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v191	#x[192]
n2
o2	#*
v191	#x[192]
v192	#x[193]
o5	#^
v192	#x[193]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v192	#x[193]
n2
o2	#*
v192	#x[193]
v193	#x[194]
o5	#^
v193	#x[194]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v193	#x[194]
n2
o2	#*
v193	#x[194]
v194	#x[195]
o5	#^
v194	#x[195]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v194	#x[195]
n2
o2	#*
v194	#x[195]
v195	#x[196]
o5	#^
v195	#x[196]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v195	#x[196]
n2
o2	#*
v195	#x[196]
v196	#x[197]
o5	#^
v196	#x[197]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v196	#x[197]
n2
o2	#*
v196	#x[197]
v197	#x[198]
o5	#^
v197	#x[198]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v197	#x[198]
n2
o2	#*
v197	#x[198]
v198	#x[199]
o5	#^
v198	#x[199]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v198	#x[199]
n2
o2	#*
v198	#x[199]
v199	#x[200]
o5	#^
v199	#x[200]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v199	#x[200]
n2
o2	#*
v199	#x[200]
v200	#x[201]
o5	#^
v200	#x[201]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v200	#x[201]
n2
o2	#*
v200	#x[201]
v201	#x[202]
o5	#^
v201	#x[202]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v201	#x[202]
n2
o2	#*
v201	#x[202]
v202	#x[203]
o5	#^
v202	#x[203]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v202	#x[203]
n2
o2	#*
v202	#x[203]
v203	#x[204]
o5	#^
v203	#x[204]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v203	#x[204]
n2
o2	#*
v203	#x[204]
v204	#x[205]
o5	#^
v204	#x[205]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v204	#x[205]
n2
o2	#*
v204	#x[205]
v205	#x[206]
o5	#^
v205	#x[206]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v205	#x[206]
n2
o2	#*
v205	#x[206]
v206	#x[207]
o5	#^
v206	#x[207]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v206	#x[207]
n2
o2	#*
v206	#x[207]
v207	#x[208]
o5	#^
v207	#x[208]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v207	#x[208]
n2
o2	#*
v207	#x[208]
v208	#x[209]
o5	#^
v208	#x[209]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v208	#x[209]
n2
o2	#*
v208	#x[209]
v209	#x[210]
o5	#^
v209	#x[210]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v209	#x[210]
n2
o2	#*
v209	#x[210]
v210	#x[211]
o5	#^
v210	#x[211]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v210	#x[211]
n2
o2	#*
v210	#x[211]
v211	#x[212]
o5	#^
v211	#x[212]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v211	#x[212]
n2
o2	#*
v211	#x[212]
v212	#x[213]
o5	#^
v212	#x[213]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v212	#x[213]
n2
o2	#*
v212	#x[213]
v213	#x[214]
o5	#^
v213	#x[214]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v213	#x[214]
n2
o2	#*
v213	#x[214]
v214	#x[215]
o5	#^
v214	#x[215]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v214	#x[215]
n2
o2	#*
v214	#x[215]
v215	#x[216]
o5	#^
v215	#x[216]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v215	#x[216]
n2
o2	#*
v215	#x[216]
v216	#x[217]
o5	#^
v216	#x[217]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v216	#x[217]
n2
o2	#*
v216	#x[217]
v217	#x[218]
o5	#^
v217	#x[218]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v217	#x[218]
n2
o2	#*
v217	#x[218]
v218	#x[219]
o5	#^
v218	#x[219]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v218	#x[219]
n2
o2	#*
v218	#x[219]
v219	#x[220]
o5	#^
v219	#x[220]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v219	#x[220]
n2
o2	#*
v219	#x[220]
v220	#x[221]
o5	#^
v220	#x[221]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v220	#x[221]
n2
o2	#*
v220	#x[221]
v221	#x[222]
o5	#^
v221	#x[222]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v221	#x[222]
n2
o2	#*
v221	#x[222]
v222	#x[223]
o5	#^
v222	#x[223]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v222	#x[223]
n2
o2	#*
v222	#x[223]
v223	#x[224]
o5	#^
v223	#x[224]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v223	#x[224]
n2
o2	#*
v223	#x[224]
v224	#x[225]
o5	#^
v224	#x[225]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v224	#x[225]
n2
o2	#*
v224	#x[225]
v225	#x[226]
o5	#^
v225	#x[226]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v225	#x[226]
n2
o2	#*
v225	#x[226]
v226	#x[227]
o5	#^
v226	#x[227]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v226	#x[227]
n2
o2	#*
v226	#x[227]
v227	#x[228]
o5	#^
v227	#x[228]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v227	#x[228]
n2
o2	#*
v227	#x[228]
v228	#x[229]
o5	#^
v228	#x[229]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v228	#x[229]
n2
o2	#*
v228	#x[229]
v229	#x[230]
o5	#^
v229	#x[230]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v229	#x[230]
n2
o2	#*
v229	#x[230]
v230	#x[231]
o5	#^
v230	#x[231]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v230	#x[231]
n2
o2	#*
v230	#x[231]
v231	#x[232]
o5	#^
v231	#x[232]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v231	#x[232]
n2
o2	#*
v231	#x[232]
v232	#x[233]
o5	#^
v232	#x[233]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v232	#x[233]
n2
o2	#*
v232	#x[233]
v233	#x[234]
o5	#^
v233	#x[234]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v233	#x[234]
n2
o2	#*
v233	#x[234]
v234	#x[235]
o5	#^
v234	#x[235]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v234	#x[235]
n2
o2	#*
v234	#x[235]
v235	#x[236]
o5	#^
v235	#x[236]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v235	#x[236]
n2
o2	#*
v235	#x[236]
v236	#x[237]
o5	#^
v236	#x[237]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v236	#x[237]
n2
o2	#*
v236	#x[237]
v237	#x[238]
o5	#^
v237	#x[238]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v237	#x[238]
n2
o2	#*
v237	#x[238]
v238	#x[239]
o5	#^
v238	#x[239]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v238	#x[239]
n2
o2	#*
v238	#x[239]
v239	#x[240]
o5	#^
v239	#x[240]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v239	#x[240]
n2
o2	#*
v239	#x[240]
v240	#x[241]
o5	#^
v240	#x[241]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v240	#x[241]
n2
o2	#*
v240	#x[241]
v241	#x[242]
o5	#^
v241	#x[242]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v241	#x[242]
n2
o2	#*
v241	#x[242]
v242	#x[243]
o5	#^
v242	#x[243]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v242	#x[243]
n2
o2	#*
v242	#x[243]
v243	#x[244]
o5	#^
v243	#x[244]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v243	#x[244]
n2
o2	#*
v243	#x[244]
v244	#x[245]
o5	#^
v244	#x[245]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v244	#x[245]
n2
o2	#*
v244	#x[245]
v245	#x[246]
o5	#^
v245	#x[246]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v245	#x[246]
n2
o2	#*
v245	#x[246]
v246	#x[247]
o5	#^
v246	#x[247]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v246	#x[247]
n2
o2	#*
v246	#x[247]
v247	#x[248]
o5	#^
v247	#x[248]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v247	#x[248]
n2
o2	#*
v247	#x[248]
v248	#x[249]
o5	#^
v248	#x[249]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v248	#x[249]
n2
o2	#*
v248	#x[249]
v249	#x[250]
o5	#^
v249	#x[250]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v249	#x[250]
n2
o2	#*
v249	#x[250]
v250	#x[251]
o5	#^
v250	#x[251]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v250	#x[251]
n2
o2	#*
v250	#x[251]
v251	#x[252]
o5	#^
v251	#x[252]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v251	#x[252]
n2
o2	#*
v251	#x[252]
v252	#x[253]
o5	#^
v252	#x[253]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v252	#x[253]
n2
o2	#*
v252	#x[253]
v253	#x[254]
o5	#^
v253	#x[254]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v253	#x[254]
n2
o2	#*
v253	#x[254]
v254	#x[255]
o5	#^
v254	#x[255]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v254	#x[255]
n2
o2	#*
v254	#x[255]
v255	#x[256]
o5	#^
v255	#x[256]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v255	#x[256]
n2
o2	#*
v255	#x[256]
v256	#x[257]
o5	#^
v256	#x[257]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v256	#x[257]
n2
o2	#*
v256	#x[257]
v257	#x[258]
o5	#^
v257	#x[258]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v257	#x[258]
n2
o2	#*
v257	#x[258]
v258	#x[259]
o5	#^
v258	#x[259]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v258	#x[259]
n2
o2	#*
v258	#x[259]
v259	#x[260]
o5	#^
v259	#x[260]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v259	#x[260]
n2
o2	#*
v259	#x[260]
v260	#x[261]
o5	#^
v260	#x[261]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v260	#x[261]
n2
o2	#*
v260	#x[261]
v261	#x[262]
o5	#^
v261	#x[262]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v261	#x[262]
n2
o2	#*
v261	#x[262]
v262	#x[263]
o5	#^
v262	#x[263]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v262	#x[263]
n2
o2	#*
v262	#x[263]
v263	#x[264]
o5	#^
v263	#x[264]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v263	#x[264]
n2
o2	#*
v263	#x[264]
v264	#x[265]
o5	#^
v264	#x[265]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v264	#x[265]
n2
o2	#*
v264	#x[265]
v265	#x[266]
o5	#^
v265	#x[266]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v265	#x[266]
n2
o2	#*
v265	#x[266]
v266	#x[267]
o5	#^
v266	#x[267]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v266	#x[267]
n2
o2	#*
v266	#x[267]
v267	#x[268]
o5	#^
v267	#x[268]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v267	#x[268]
n2
o2	#*
v267	#x[268]
v268	#x[269]
o5	#^
v268	#x[269]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v268	#x[269]
n2
o2	#*
v268	#x[269]
v269	#x[270]
o5	#^
v269	#x[270]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v269	#x[270]
n2
o2	#*
v269	#x[270]
v270	#x[271]
o5	#^
v270	#x[271]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v270	#x[271]
n2
o2	#*
v270	#x[271]
v271	#x[272]
o5	#^
v271	#x[272]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v271	#x[272]
n2
o2	#*
v271	#x[272]
v272	#x[273]
o5	#^
v272	#x[273]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v272	#x[273]
n2
o2	#*
v272	#x[273]
v273	#x[274]
o5	#^
v273	#x[274]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v273	#x[274]
n2
o2	#*
v273	#x[274]
v274	#x[275]
o5	#^
v274	#x[275]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v274	#x[275]
n2
o2	#*
v274	#x[275]
v275	#x[276]
o5	#^
v275	#x[276]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v275	#x[276]
n2
o2	#*
v275	#x[276]
v276	#x[277]
o5	#^
v276	#x[277]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v276	#x[277]
n2
o2	#*
v276	#x[277]
v277	#x[278]
o5	#^
v277	#x[278]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v277	#x[278]
n2
o2	#*
v277	#x[278]
v278	#x[279]
o5	#^
v278	#x[279]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v278	#x[279]
n2
o2	#*
v278	#x[279]
v279	#x[280]
o5	#^
v279	#x[280]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v279	#x[280]
n2
o2	#*
v279	#x[280]
v280	#x[281]
o5	#^
v280	#x[281]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v280	#x[281]
n2
o2	#*
v280	#x[281]
v281	#x[282]
o5	#^
v281	#x[282]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v281	#x[282]
n2
o2	#*
v281	#x[282]
v282	#x[283]
o5	#^
v282	#x[283]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v282	#x[283]
n2
o2	#*
v282	#x[283]
v283	#x[284]
o5	#^
v283	#x[284]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v283	#x[284]
n2
o2	#*
v283	#x[284]
v284	#x[285]
o5	#^
v284	#x[285]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v284	#x[285]
n2
o2	#*
v284	#x[285]
v285	#x[286]
o5	#^
v285	#x[286]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v285	#x[286]
n2
o2	#*
v285	#x[286]
v286	#x[287]
o5	#^
v286	#x[287]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v286	#x[287]
n2
o2	#*
v286	#x[287]
v287	#x[288]
o5	#^
v287	#x[288]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v287	#x[288]
n2
o2	#*
v287	#x[288]
v288	#x[289]
o5	#^
v288	#x[289]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v288	#x[289]
n2
o2	#*
v288	#x[289]
v289	#x[290]
o5	#^
v289	#x[290]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v289	#x[290]
n2
o2	#*
v289	#x[290]
v290	#x[291]
o5	#^
v290	#x[291]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v290	#x[291]
n2
o2	#*
v290	#x[291]
v291	#x[292]
o5	#^
v291	#x[292]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v291	#x[292]
n2
o2	#*
v291	#x[292]
v292	#x[293]
o5	#^
v292	#x[293]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v292	#x[293]
n2
o2	#*
v292	#x[293]
v293	#x[294]
o5	#^
v293	#x[294]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v293	#x[294]
n2
o2	#*
v293	#x[294]
v294	#x[295]
o5	#^
v294	#x[295]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v294	#x[295]
n2
o2	#*
v294	#x[295]
v295	#x[296]
o5	#^
v295	#x[296]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v295	#x[296]
n2
o2	#*
v295	#x[296]
v296	#x[297]
o5	#^
v296	#x[297]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v296	#x[297]
n2
o2	#*
v296	#x[297]
v297	#x[298]
o5	#^
v297	#x[298]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v297	#x[298]
n2
o2	#*
v297	#x[298]
v298	#x[299]
o5	#^
v298	#x[299]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v298	#x[299]
n2
o2	#*
v298	#x[299]
v299	#x[300]
o5	#^
v299	#x[300]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v299	#x[300]
n2
o2	#*
v299	#x[300]
v300	#x[301]
o5	#^
v300	#x[301]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v300	#x[301]
n2
o2	#*
v300	#x[301]
v301	#x[302]
o5	#^
v301	#x[302]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v301	#x[302]
n2
o2	#*
v301	#x[302]
v302	#x[303]
o5	#^
v302	#x[303]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v302	#x[303]
n2
o2	#*
v302	#x[303]
v303	#x[304]
o5	#^
v303	#x[304]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v303	#x[304]
n2
o2	#*
v303	#x[304]
v304	#x[305]
o5	#^
v304	#x[305]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v304	#x[305]
n2
o2	#*
v304	#x[305]
v305	#x[306]
o5	#^
v305	#x[306]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v305	#x[306]
n2
o2	#*
v305	#x[306]
v306	#x[307]
o5	#^
v306	#x[307]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v306	#x[307]
n2
o2	#*
v306	#x[307]
v307	#x[308]
o5	#^
v307	#x[308]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v307	#x[308]
n2
o2	#*
v307	#x[308]
v308	#x[309]
o5	#^
v308	#x[309]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v308	#x[309]
n2
o2	#*
v308	#x[309]
v309	#x[310]
o5	#^
v309	#x[310]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v309	#x[310]
n2
o2	#*
v309	#x[310]
v310	#x[311]
o5	#^
v310	#x[311]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v310	#x[311]
n2
o2	#*
v310	#x[311]
v311	#x[312]
o5	#^
v311	#x[312]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v311	#x[312]
n2
o2	#*
v311	#x[312]
v312	#x[313]
o5	#^
v312	#x[313]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v312	#x[313]
n2
o2	#*
v312	#x[313]
v313	#x[314]
o5	#^
v313	#x[314]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v313	#x[314]
n2
o2	#*
v313	#x[314]
v314	#x[315]
o5	#^
v314	#x[315]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v314	#x[315]
n2
o2	#*
v314	#x[315]
v315	#x[316]
o5	#^
v315	#x[316]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v315	#x[316]
n2
o2	#*
v315	#x[316]
v316	#x[317]
o5	#^
v316	#x[317]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v316	#x[317]
n2
o2	#*
v316	#x[317]
v317	#x[318]
o5	#^
v317	#x[318]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v317	#x[318]
n2
o2	#*
v317	#x[318]
v318	#x[319]
o5	#^
v318	#x[319]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v318	#x[319]
n2
o2	#*
v318	#x[319]
v319	#x[320]
o5	#^
v319	#x[320]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v319	#x[320]
n2
o2	#*
v319	#x[320]
v320	#x[321]
o5	#^
v320	#x[321]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v320	#x[321]
n2
o2	#*
v320	#x[321]
v321	#x[322]
o5	#^
v321	#x[322]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v321	#x[322]
n2
o2	#*
v321	#x[322]
v322	#x[323]
o5	#^
v322	#x[323]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v322	#x[323]
n2
o2	#*
v322	#x[323]
v323	#x[324]
o5	#^
v323	#x[324]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v323	#x[324]
n2
o2	#*
v323	#x[324]
v324	#x[325]
o5	#^
v324	#x[325]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v324	#x[325]
n2
o2	#*
v324	#x[325]
v325	#x[326]
o5	#^
v325	#x[326]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v325	#x[326]
n2
o2	#*
v325	#x[326]
v326	#x[327]
o5	#^
v326	#x[327]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v326	#x[327]
n2
o2	#*
v326	#x[327]
v327	#x[328]
o5	#^
v327	#x[328]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v327	#x[328]
n2
o2	#*
v327	#x[328]
v328	#x[329]
o5	#^
v328	#x[329]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v328	#x[329]
n2
o2	#*
v328	#x[329]
v329	#x[330]
o5	#^
v329	#x[330]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v329	#x[330]
n2
o2	#*
v329	#x[330]
v330	#x[331]
o5	#^
v330	#x[331]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v330	#x[331]
n2
o2	#*
v330	#x[331]
v331	#x[332]
o5	#^
v331	#x[332]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v331	#x[332]
n2
o2	#*
v331	#x[332]
v332	#x[333]
o5	#^
v332	#x[333]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v332	#x[333]
n2
o2	#*
v332	#x[333]
v333	#x[334]
o5	#^
v333	#x[334]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v333	#x[334]
n2
o2	#*
v333	#x[334]
v334	#x[335]
o5	#^
v334	#x[335]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v334	#x[335]
n2
o2	#*
v334	#x[335]
v335	#x[336]
o5	#^
v335	#x[336]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v335	#x[336]
n2
o2	#*
v335	#x[336]
v336	#x[337]
o5	#^
v336	#x[337]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v336	#x[337]
n2
o2	#*
v336	#x[337]
v337	#x[338]
o5	#^
v337	#x[338]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v337	#x[338]
n2
o2	#*
v337	#x[338]
v338	#x[339]
o5	#^
v338	#x[339]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v338	#x[339]
n2
o2	#*
v338	#x[339]
v339	#x[340]
o5	#^
v339	#x[340]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v339	#x[340]
n2
o2	#*
v339	#x[340]
v340	#x[341]
o5	#^
v340	#x[341]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v340	#x[341]
n2
o2	#*
v340	#x[341]
v341	#x[342]
o5	#^
v341	#x[342]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v341	#x[342]
n2
o2	#*
v341	#x[342]
v342	#x[343]
o5	#^
v342	#x[343]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v342	#x[343]
n2
o2	#*
v342	#x[343]
v343	#x[344]
o5	#^
v343	#x[344]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v343	#x[344]
n2
o2	#*
v343	#x[344]
v344	#x[345]
o5	#^
v344	#x[345]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v344	#x[345]
n2
o2	#*
v344	#x[345]
v345	#x[346]
o5	#^
v345	#x[346]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v345	#x[346]
n2
o2	#*
v345	#x[346]
v346	#x[347]
o5	#^
v346	#x[347]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v346	#x[347]
n2
o2	#*
v346	#x[347]
v347	#x[348]
o5	#^
v347	#x[348]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v347	#x[348]
n2
o2	#*
v347	#x[348]
v348	#x[349]
o5	#^
v348	#x[349]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v348	#x[349]
n2
o2	#*
v348	#x[349]
v349	#x[350]
o5	#^
v349	#x[350]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v349	#x[350]
n2
o2	#*
v349	#x[350]
v350	#x[351]
o5	#^
v350	#x[351]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v350	#x[351]
n2
o2	#*
v350	#x[351]
v351	#x[352]
o5	#^
v351	#x[352]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v351	#x[352]
n2
o2	#*
v351	#x[352]
v352	#x[353]
o5	#^
v352	#x[353]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v352	#x[353]
n2
o2	#*
v352	#x[353]
v353	#x[354]
o5	#^
v353	#x[354]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v353	#x[354]
n2
o2	#*
v353	#x[354]
v354	#x[355]
o5	#^
v354	#x[355]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v354	#x[355]
n2
o2	#*
v354	#x[355]
v355	#x[356]
o5	#^
v355	#x[356]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v355	#x[356]
n2
o2	#*
v355	#x[356]
v356	#x[357]
o5	#^
v356	#x[357]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v356	#x[357]
n2
o2	#*
v356	#x[357]
v357	#x[358]
o5	#^
v357	#x[358]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v357	#x[358]
n2
o2	#*
v357	#x[358]
v358	#x[359]
o5	#^
v358	#x[359]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v358	#x[359]
n2
o2	#*
v358	#x[359]
v359	#x[360]
o5	#^
v359	#x[360]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v359	#x[360]
n2
o2	#*
v359	#x[360]
v360	#x[361]
o5	#^
v360	#x[361]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v360	#x[361]
n2
o2	#*
v360	#x[361]
v361	#x[362]
o5	#^
v361	#x[362]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v361	#x[362]
n2
o2	#*
v361	#x[362]
v362	#x[363]
o5	#^
v362	#x[363]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v362	#x[363]
n2
o2	#*
v362	#x[363]
v363	#x[364]
o5	#^
v363	#x[364]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v363	#x[364]
n2
o2	#*
v363	#x[364]
v364	#x[365]
o5	#^
v364	#x[365]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v364	#x[365]
n2
o2	#*
v364	#x[365]
v365	#x[366]
o5	#^
v365	#x[366]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v365	#x[366]
n2
o2	#*
v365	#x[366]
v366	#x[367]
o5	#^
v366	#x[367]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v366	#x[367]
n2
o2	#*
v366	#x[367]
v367	#x[368]
o5	#^
v367	#x[368]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v367	#x[368]
n2
o2	#*
v367	#x[368]
v368	#x[369]
o5	#^
v368	#x[369]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v368	#x[369]
n2
o2	#*
v368	#x[369]
v369	#x[370]
o5	#^
v369	#x[370]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v369	#x[370]
n2
o2	#*
v369	#x[370]
v370	#x[371]
o5	#^
v370	#x[371]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v370	#x[371]
n2
o2	#*
v370	#x[371]
v371	#x[372]
o5	#^
v371	#x[372]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v371	#x[372]
n2
o2	#*
v371	#x[372]
v372	#x[373]
o5	#^
v372	#x[373]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v372	#x[373]
n2
o2	#*
v372	#x[373]
v373	#x[374]
o5	#^
v373	#x[374]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v373	#x[374]
n2
o2	#*
v373	#x[374]
v374	#x[375]
o5	#^
v374	#x[375]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v374	#x[375]
n2
o2	#*
v374	#x[375]
v375	#x[376]
o5	#^
v375	#x[376]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v375	#x[376]
n2
o2	#*
v375	#x[376]
v376	#x[377]
o5	#^
v376	#x[377]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v376	#x[377]
n2
o2	#*
v376	#x[377]
v377	#x[378]
o5	#^
v377	#x[378]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v377	#x[378]
n2
o2	#*
v377	#x[378]
v378	#x[379]
o5	#^
v378	#x[379]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v378	#x[379]
n2
o2	#*
v378	#x[379]
v379	#x[380]
o5	#^
v379	#x[380]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v379	#x[380]
n2
o2	#*
v379	#x[380]
v380	#x[381]
o5	#^
v380	#x[381]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v380	#x[381]
n2
o2	#*
v380	#x[381]
v381	#x[382]
o5	#^
v381	#x[382]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v381	#x[382]
n2
o2	#*
v381	#x[382]
v382	#x[383]
o5	#^
v382	#x[383]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v382	#x[383]
n2
o2	#*
v382	#x[383]
v383	#x[384]
o5	#^
v383	#x[384]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v383	#x[384]
n2
o2	#*
v383	#x[384]
v384	#x[385]
o5	#^
v384	#x[385]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v384	#x[385]
n2
o2	#*
v384	#x[385]
v385	#x[386]
o5	#^
v385	#x[386]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v385	#x[386]
n2
o2	#*
v385	#x[386]
v386	#x[387]
o5	#^
v386	#x[387]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v386	#x[387]
n2
o2	#*
v386	#x[387]
v387	#x[388]
o5	#^
v387	#x[388]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v387	#x[388]
n2
o2	#*
v387	#x[388]
v388	#x[389]
o5	#^
v388	#x[389]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v388	#x[389]
n2
o2	#*
v388	#x[389]
v389	#x[390]
o5	#^
v389	#x[390]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v389	#x[390]
n2
o2	#*
v389	#x[390]
v390	#x[391]
o5	#^
v390	#x[391]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v390	#x[391]
n2
o2	#*
v390	#x[391]
v391	#x[392]
o5	#^
v391	#x[392]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v391	#x[392]
n2
o2	#*
v391	#x[392]
v392	#x[393]
o5	#^
v392	#x[393]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v392	#x[393]
n2
o2	#*
v392	#x[393]
v393	#x[394]
o5	#^
v393	#x[394]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v393	#x[394]
n2
o2	#*
v393	#x[394]
v394	#x[395]
o5	#^
v394	#x[395]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v394	#x[395]
n2
o2	#*
v394	#x[395]
v395	#x[396]
o5	#^
v395	#x[396]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v395	#x[396]
n2
o2	#*
v395	#x[396]
v396	#x[397]
o5	#^
v396	#x[397]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v396	#x[397]
n2
o2	#*
v396	#x[397]
v397	#x[398]
o5	#^
v397	#x[398]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v397	#x[398]
n2
o2	#*
v397	#x[398]
v398	#x[399]
o5	#^
v398	#x[399]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v398	#x[399]
n2
o2	#*
v398	#x[399]
v399	#x[400]
o5	#^
v399	#x[400]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v399	#x[400]
n2
o2	#*
v399	#x[400]
v400	#x[401]
o5	#^
v400	#x[401]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v400	#x[401]
n2
o2	#*
v400	#x[401]
v401	#x[402]
o5	#^
v401	#x[402]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v401	#x[402]
n2
o2	#*
v401	#x[402]
v402	#x[403]
o5	#^
v402	#x[403]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v402	#x[403]
n2
o2	#*
v402	#x[403]
v403	#x[404]
o5	#^
v403	#x[404]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v403	#x[404]
n2
o2	#*
v403	#x[404]
v404	#x[405]
o5	#^
v404	#x[405]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v404	#x[405]
n2
o2	#*
v404	#x[405]
v405	#x[406]
o5	#^
v405	#x[406]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v405	#x[406]
n2
o2	#*
v405	#x[406]
v406	#x[407]
o5	#^
v406	#x[407]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v406	#x[407]
n2
o2	#*
v406	#x[407]
v407	#x[408]
o5	#^
v407	#x[408]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v407	#x[408]
n2
o2	#*
v407	#x[408]
v408	#x[409]
o5	#^
v408	#x[409]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v408	#x[409]
n2
o2	#*
v408	#x[409]
v409	#x[410]
o5	#^
v409	#x[410]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v409	#x[410]
n2
o2	#*
v409	#x[410]
v410	#x[411]
o5	#^
v410	#x[411]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v410	#x[411]
n2
o2	#*
v410	#x[411]
v411	#x[412]
o5	#^
v411	#x[412]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v411	#x[412]
n2
o2	#*
v411	#x[412]
v412	#x[413]
o5	#^
v412	#x[413]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v412	#x[413]
n2
o2	#*
v412	#x[413]
v413	#x[414]
o5	#^
v413	#x[414]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v413	#x[414]
n2
o2	#*
v413	#x[414]
v414	#x[415]
o5	#^
v414	#x[415]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v414	#x[415]
n2
o2	#*
v414	#x[415]
v415	#x[416]
o5	#^
v415	#x[416]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v415	#x[416]
n2
o2	#*
v415	#x[416]
v416	#x[417]
o5	#^
v416	#x[417]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v416	#x[417]
n2
o2	#*
v416	#x[417]
v417	#x[418]
o5	#^
v417	#x[418]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v417	#x[418]
n2
o2	#*
v417	#x[418]
v418	#x[419]
o5	#^
v418	#x[419]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v418	#x[419]
n2
o2	#*
v418	#x[419]
v419	#x[420]
o5	#^
v419	#x[420]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v419	#x[420]
n2
o2	#*
v419	#x[420]
v420	#x[421]
o5	#^
v420	#x[421]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v420	#x[421]
n2
o2	#*
v420	#x[421]
v421	#x[422]
o5	#^
v421	#x[422]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v421	#x[422]
n2
o2	#*
v421	#x[422]
v422	#x[423]
o5	#^
v422	#x[423]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v422	#x[423]
n2
o2	#*
v422	#x[423]
v423	#x[424]
o5	#^
v423	#x[424]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v423	#x[424]
n2
o2	#*
v423	#x[424]
v424	#x[425]
o5	#^
v424	#x[425]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v424	#x[425]
n2
o2	#*
v424	#x[425]
v425	#x[426]
o5	#^
v425	#x[426]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v425	#x[426]
n2
o2	#*
v425	#x[426]
v426	#x[427]
o5	#^
v426	#x[427]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v426	#x[427]
n2
o2	#*
v426	#x[427]
v427	#x[428]
o5	#^
v427	#x[428]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v427	#x[428]
n2
o2	#*
v427	#x[428]
v428	#x[429]
o5	#^
v428	#x[429]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v428	#x[429]
n2
o2	#*
v428	#x[429]
v429	#x[430]
o5	#^
v429	#x[430]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v429	#x[430]
n2
o2	#*
v429	#x[430]
v430	#x[431]
o5	#^
v430	#x[431]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v430	#x[431]
n2
o2	#*
v430	#x[431]
v431	#x[432]
o5	#^
v431	#x[432]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v431	#x[432]
n2
o2	#*
v431	#x[432]
v432	#x[433]
o5	#^
v432	#x[433]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v432	#x[433]
n2
o2	#*
v432	#x[433]
v433	#x[434]
o5	#^
v433	#x[434]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v433	#x[434]
n2
o2	#*
v433	#x[434]
v434	#x[435]
o5	#^
v434	#x[435]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v434	#x[435]
n2
o2	#*
v434	#x[435]
v435	#x[436]
o5	#^
v435	#x[436]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v435	#x[436]
n2
o2	#*
v435	#x[436]
v436	#x[437]
o5	#^
v436	#x[437]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v436	#x[437]
n2
o2	#*
v436	#x[437]
v437	#x[438]
o5	#^
v437	#x[438]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v437	#x[438]
n2
o2	#*
v437	#x[438]
v438	#x[439]
o5	#^
v438	#x[439]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v438	#x[439]
n2
o2	#*
v438	#x[439]
v439	#x[440]
o5	#^
v439	#x[440]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v439	#x[440]
n2
o2	#*
v439	#x[440]
v440	#x[441]
o5	#^
v440	#x[441]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v440	#x[441]
n2
o2	#*
v440	#x[441]
v441	#x[442]
o5	#^
v441	#x[442]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v441	#x[442]
n2
o2	#*
v441	#x[442]
v442	#x[443]
o5	#^
v442	#x[443]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v442	#x[443]
n2
o2	#*
v442	#x[443]
v443	#x[444]
o5	#^
v443	#x[444]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v443	#x[444]
n2
o2	#*
v443	#x[444]
v444	#x[445]
o5	#^
v444	#x[445]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v444	#x[445]
n2
o2	#*
v444	#x[445]
v445	#x[446]
o5	#^
v445	#x[446]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v445	#x[446]
n2
o2	#*
v445	#x[446]
v446	#x[447]
o5	#^
v446	#x[447]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v446	#x[447]
n2
o2	#*
v446	#x[447]
v447	#x[448]
o5	#^
v447	#x[448]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v447	#x[448]
n2
o2	#*
v447	#x[448]
v448	#x[449]
o5	#^
v448	#x[449]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v448	#x[449]
n2
o2	#*
v448	#x[449]
v449	#x[450]
o5	#^
v449	#x[450]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v449	#x[450]
n2
o2	#*
v449	#x[450]
v450	#x[451]
o5	#^
v450	#x[451]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v450	#x[451]
n2
o2	#*
v450	#x[451]
v451	#x[452]
o5	#^
v451	#x[452]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v451	#x[452]
n2
o2	#*
v451	#x[452]
v452	#x[453]
o5	#^
v452	#x[453]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v452	#x[453]
n2
o2	#*
v452	#x[453]
v453	#x[454]
o5	#^
v453	#x[454]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v453	#x[454]
n2
o2	#*
v453	#x[454]
v454	#x[455]
o5	#^
v454	#x[455]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v454	#x[455]
n2
o2	#*
v454	#x[455]
v455	#x[456]
o5	#^
v455	#x[456]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v455	#x[456]
n2
o2	#*
v455	#x[456]
v456	#x[457]
o5	#^
v456	#x[457]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v456	#x[457]
n2
o2	#*
v456	#x[457]
v457	#x[458]
o5	#^
v457	#x[458]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v457	#x[458]
n2
o2	#*
v457	#x[458]
v458	#x[459]
o5	#^
v458	#x[459]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v458	#x[459]
n2
o2	#*
v458	#x[459]
v459	#x[460]
o5	#^
v459	#x[460]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v459	#x[460]
n2
o2	#*
v459	#x[460]
v460	#x[461]
o5	#^
v460	#x[461]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v460	#x[461]
n2
o2	#*
v460	#x[461]
v461	#x[462]
o5	#^
v461	#x[462]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v461	#x[462]
n2
o2	#*
v461	#x[462]
v462	#x[463]
o5	#^
v462	#x[463]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v462	#x[463]
n2
o2	#*
v462	#x[463]
v463	#x[464]
o5	#^
v463	#x[464]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v463	#x[464]
n2
o2	#*
v463	#x[464]
v464	#x[465]
o5	#^
v464	#x[465]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v464	#x[465]
n2
o2	#*
v464	#x[465]
v465	#x[466]
o5	#^
v465	#x[466]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v465	#x[466]
n2
o2	#*
v465	#x[466]
v466	#x[467]
o5	#^
v466	#x[467]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v466	#x[467]
n2
o2	#*
v466	#x[467]
v467	#x[468]
o5	#^
v467	#x[468]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v467	#x[468]
n2
o2	#*
v467	#x[468]
v468	#x[469]
o5	#^
v468	#x[469]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v468	#x[469]
n2
o2	#*
v468	#x[469]
v469	#x[470]
o5	#^
v469	#x[470]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v469	#x[470]
n2
o2	#*
v469	#x[470]
v470	#x[471]
o5	#^
v470	#x[471]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v470	#x[471]
n2
o2	#*
v470	#x[471]
v471	#x[472]
o5	#^
v471	#x[472]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v471	#x[472]
n2
o2	#*
v471	#x[472]
v472	#x[473]
o5	#^
v472	#x[473]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v472	#x[473]
n2
o2	#*
v472	#x[473]
v473	#x[474]
o5	#^
v473	#x[474]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v473	#x[474]
n2
o2	#*
v473	#x[474]
v474	#x[475]
o5	#^
v474	#x[475]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v474	#x[475]
n2
o2	#*
v474	#x[475]
v475	#x[476]
o5	#^
v475	#x[476]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v475	#x[476]
n2
o2	#*
v475	#x[476]
v476	#x[477]
o5	#^
v476	#x[477]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v476	#x[477]
n2
o2	#*
v476	#x[477]
v477	#x[478]
o5	#^
v477	#x[478]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v477	#x[478]
n2
o2	#*
v477	#x[478]
v478	#x[479]
o5	#^
v478	#x[479]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v478	#x[479]
n2
o2	#*
v478	#x[479]
v479	#x[480]
o5	#^
v479	#x[480]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v479	#x[480]
n2
o2	#*
v479	#x[480]
v480	#x[481]
o5	#^
v480	#x[481]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v480	#x[481]
n2
o2	#*
v480	#x[481]
v481	#x[482]
o5	#^
v481	#x[482]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v481	#x[482]
n2
o2	#*
v481	#x[482]
v482	#x[483]
o5	#^
v482	#x[483]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v482	#x[483]
n2
o2	#*
v482	#x[483]
v483	#x[484]
o5	#^
v483	#x[484]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v483	#x[484]
n2
o2	#*
v483	#x[484]
v484	#x[485]
o5	#^
v484	#x[485]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v484	#x[485]
n2
o2	#*
v484	#x[485]
v485	#x[486]
o5	#^
v485	#x[486]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v485	#x[486]
n2
o2	#*
v485	#x[486]
v486	#x[487]
o5	#^
v486	#x[487]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v486	#x[487]
n2
o2	#*
v486	#x[487]
v487	#x[488]
o5	#^
v487	#x[488]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v487	#x[488]
n2
o2	#*
v487	#x[488]
v488	#x[489]
o5	#^
v488	#x[489]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v488	#x[489]
n2
o2	#*
v488	#x[489]
v489	#x[490]
o5	#^
v489	#x[490]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v489	#x[490]
n2
o2	#*
v489	#x[490]
v490	#x[491]
o5	#^
v490	#x[491]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v490	#x[491]
n2
o2	#*
v490	#x[491]
v491	#x[492]
o5	#^
v491	#x[492]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v491	#x[492]
n2
o2	#*
v491	#x[492]
v492	#x[493]
o5	#^
v492	#x[493]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v492	#x[493]
n2
o2	#*
v492	#x[493]
v493	#x[494]
o5	#^
v493	#x[494]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v493	#x[494]
n2
o2	#*
v493	#x[494]
v494	#x[495]
o5	#^
v494	#x[495]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v494	#x[495]
n2
o2	#*
v494	#x[495]
v495	#x[496]
o5	#^
v495	#x[496]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v495	#x[496]
n2
o2	#*
v495	#x[496]
v496	#x[497]
o5	#^
v496	#x[497]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v496	#x[497]
n2
o2	#*
v496	#x[497]
v497	#x[498]
o5	#^
v497	#x[498]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v497	#x[498]
n2
o2	#*
v497	#x[498]
v498	#x[499]
o5	#^
v498	#x[499]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v498	#x[499]
n2
o2	#*
v498	#x[499]
v499	#x[500]
o5	#^
v499	#x[500]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v499	#x[500]
n2
o2	#*
v499	#x[500]
v500	#x[501]
o5	#^
v500	#x[501]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v500	#x[501]
n2
o2	#*
v500	#x[501]
v501	#x[502]
o5	#^
v501	#x[502]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v501	#x[502]
n2
o2	#*
v501	#x[502]
v502	#x[503]
o5	#^
v502	#x[503]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v502	#x[503]
n2
o2	#*
v502	#x[503]
v503	#x[504]
o5	#^
v503	#x[504]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v503	#x[504]
n2
o2	#*
v503	#x[504]
v504	#x[505]
o5	#^
v504	#x[505]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v504	#x[505]
n2
o2	#*
v504	#x[505]
v505	#x[506]
o5	#^
v505	#x[506]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v505	#x[506]
n2
o2	#*
v505	#x[506]
v506	#x[507]
o5	#^
v506	#x[507]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v506	#x[507]
n2
o2	#*
v506	#x[507]
v507	#x[508]
o5	#^
v507	#x[508]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v507	#x[508]
n2
o2	#*
v507	#x[508]
v508	#x[509]
o5	#^
v508	#x[509]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v508	#x[509]
n2
o2	#*
v508	#x[509]
v509	#x[510]
o5	#^
v509	#x[510]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v509	#x[510]
n2
o2	#*
v509	#x[510]
v510	#x[511]
o5	#^
v510	#x[511]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v510	#x[511]
n2
o2	#*
v510	#x[511]
v511	#x[512]
o5	#^
v511	#x[512]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v511	#x[512]
n2
o2	#*
v511	#x[512]
v512	#x[513]
o5	#^
v512	#x[513]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v512	#x[513]
n2
o2	#*
v512	#x[513]
v513	#x[514]
o5	#^
v513	#x[514]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v513	#x[514]
n2
o2	#*
v513	#x[514]
v514	#x[515]
o5	#^
v514	#x[515]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v514	#x[515]
n2
o2	#*
v514	#x[515]
v515	#x[516]
o5	#^
v515	#x[516]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v515	#x[516]
n2
o2	#*
v515	#x[516]
v516	#x[517]
o5	#^
v516	#x[517]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v516	#x[517]
n2
o2	#*
v516	#x[517]
v517	#x[518]
o5	#^
v517	#x[518]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v517	#x[518]
n2
o2	#*
v517	#x[518]
v518	#x[519]
o5	#^
v518	#x[519]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v518	#x[519]
n2
o2	#*
v518	#x[519]
v519	#x[520]
o5	#^
v519	#x[520]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v519	#x[520]
n2
o2	#*
v519	#x[520]
v520	#x[521]
o5	#^
v520	#x[521]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v520	#x[521]
n2
o2	#*
v520	#x[521]
v521	#x[522]
o5	#^
v521	#x[522]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v521	#x[522]
n2
o2	#*
v521	#x[522]
v522	#x[523]
o5	#^
v522	#x[523]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v522	#x[523]
n2
o2	#*
v522	#x[523]
v523	#x[524]
o5	#^
v523	#x[524]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v523	#x[524]
n2
o2	#*
v523	#x[524]
v524	#x[525]
o5	#^
v524	#x[525]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v524	#x[525]
n2
o2	#*
v524	#x[525]
v525	#x[526]
o5	#^
v525	#x[526]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v525	#x[526]
n2
o2	#*
v525	#x[526]
v526	#x[527]
o5	#^
v526	#x[527]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v526	#x[527]
n2
o2	#*
v526	#x[527]
v527	#x[528]
o5	#^
v527	#x[528]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v527	#x[528]
n2
o2	#*
v527	#x[528]
v528	#x[529]
o5	#^
v528	#x[529]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v528	#x[529]
n2
o2	#*
v528	#x[529]
v529	#x[530]
o5	#^
v529	#x[530]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v529	#x[530]
n2
o2	#*
v529	#x[530]
v530	#x[531]
o5	#^
v530	#x[531]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v530	#x[531]
n2
o2	#*
v530	#x[531]
v531	#x[532]
o5	#^
v531	#x[532]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v531	#x[532]
n2
o2	#*
v531	#x[532]
v532	#x[533]
o5	#^
v532	#x[533]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v532	#x[533]
n2
o2	#*
v532	#x[533]
v533	#x[534]
o5	#^
v533	#x[534]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v533	#x[534]
n2
o2	#*
v533	#x[534]
v534	#x[535]
o5	#^
v534	#x[535]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v534	#x[535]
n2
o2	#*
v534	#x[535]
v535	#x[536]
o5	#^
v535	#x[536]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v535	#x[536]
n2
o2	#*
v535	#x[536]
v536	#x[537]
o5	#^
v536	#x[537]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v536	#x[537]
n2
o2	#*
v536	#x[537]
v537	#x[538]
o5	#^
v537	#x[538]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v537	#x[538]
n2
o2	#*
v537	#x[538]
v538	#x[539]
o5	#^
v538	#x[539]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v538	#x[539]
n2
o2	#*
v538	#x[539]
v539	#x[540]
o5	#^
v539	#x[540]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v539	#x[540]
n2
o2	#*
v539	#x[540]
v540	#x[541]
o5	#^
v540	#x[541]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v540	#x[541]
n2
o2	#*
v540	#x[541]
v541	#x[542]
o5	#^
v541	#x[542]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v541	#x[542]
n2
o2	#*
v541	#x[542]
v542	#x[543]
o5	#^
v542	#x[543]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v542	#x[543]
n2
o2	#*
v542	#x[543]
v543	#x[544]
o5	#^
v543	#x[544]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v543	#x[544]
n2
o2	#*
v543	#x[544]
v544	#x[545]
o5	#^
v544	#x[545]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v544	#x[545]
n2
o2	#*
v544	#x[545]
v545	#x[546]
o5	#^
v545	#x[546]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v545	#x[546]
n2
o2	#*
v545	#x[546]
v546	#x[547]
o5	#^
v546	#x[547]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v546	#x[547]
n2
o2	#*
v546	#x[547]
v547	#x[548]
o5	#^
v547	#x[548]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v547	#x[548]
n2
o2	#*
v547	#x[548]
v548	#x[549]
o5	#^
v548	#x[549]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v548	#x[549]
n2
o2	#*
v548	#x[549]
v549	#x[550]
o5	#^
v549	#x[550]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v549	#x[550]
n2
o2	#*
v549	#x[550]
v550	#x[551]
o5	#^
v550	#x[551]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v550	#x[551]
n2
o2	#*
v550	#x[551]
v551	#x[552]
o5	#^
v551	#x[552]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v551	#x[552]
n2
o2	#*
v551	#x[552]
v552	#x[553]
o5	#^
v552	#x[553]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v552	#x[553]
n2
o2	#*
v552	#x[553]
v553	#x[554]
o5	#^
v553	#x[554]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v553	#x[554]
n2
o2	#*
v553	#x[554]
v554	#x[555]
o5	#^
v554	#x[555]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v554	#x[555]
n2
o2	#*
v554	#x[555]
v555	#x[556]
o5	#^
v555	#x[556]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v555	#x[556]
n2
o2	#*
v555	#x[556]
v556	#x[557]
o5	#^
v556	#x[557]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v556	#x[557]
n2
o2	#*
v556	#x[557]
v557	#x[558]
o5	#^
v557	#x[558]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v557	#x[558]
n2
o2	#*
v557	#x[558]
v558	#x[559]
o5	#^
v558	#x[559]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v558	#x[559]
n2
o2	#*
v558	#x[559]
v559	#x[560]
o5	#^
v559	#x[560]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v559	#x[560]
n2
o2	#*
v559	#x[560]
v560	#x[561]
o5	#^
v560	#x[561]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v560	#x[561]
n2
o2	#*
v560	#x[561]
v561	#x[562]
o5	#^
v561	#x[562]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v561	#x[562]
n2
o2	#*
v561	#x[562]
v562	#x[563]
o5	#^
v562	#x[563]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v562	#x[563]
n2
o2	#*
v562	#x[563]
v563	#x[564]
o5	#^
v563	#x[564]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v563	#x[564]
n2
o2	#*
v563	#x[564]
v564	#x[565]
o5	#^
v564	#x[565]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v564	#x[565]
n2
o2	#*
v564	#x[565]
v565	#x[566]
o5	#^
v565	#x[566]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v565	#x[566]
n2
o2	#*
v565	#x[566]
v566	#x[567]
o5	#^
v566	#x[567]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v566	#x[567]
n2
o2	#*
v566	#x[567]
v567	#x[568]
o5	#^
v567	#x[568]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v567	#x[568]
n2
o2	#*
v567	#x[568]
v568	#x[569]
o5	#^
v568	#x[569]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v568	#x[569]
n2
o2	#*
v568	#x[569]
v569	#x[570]
o5	#^
v569	#x[570]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v569	#x[570]
n2
o2	#*
v569	#x[570]
v570	#x[571]
o5	#^
v570	#x[571]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v570	#x[571]
n2
o2	#*
v570	#x[571]
v571	#x[572]
o5	#^
v571	#x[572]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v571	#x[572]
n2
o2	#*
v571	#x[572]
v572	#x[573]
o5	#^
v572	#x[573]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v572	#x[573]
n2
o2	#*
v572	#x[573]
v573	#x[574]
o5	#^
v573	#x[574]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v573	#x[574]
n2
o2	#*
v573	#x[574]
v574	#x[575]
o5	#^
v574	#x[575]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v574	#x[575]
n2
o2	#*
v574	#x[575]
v575	#x[576]
o5	#^
v575	#x[576]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v575	#x[576]
n2
o2	#*
v575	#x[576]
v576	#x[577]
o5	#^
v576	#x[577]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v576	#x[577]
n2
o2	#*
v576	#x[577]
v577	#x[578]
o5	#^
v577	#x[578]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v577	#x[578]
n2
o2	#*
v577	#x[578]
v578	#x[579]
o5	#^
v578	#x[579]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v578	#x[579]
n2
o2	#*
v578	#x[579]
v579	#x[580]
o5	#^
v579	#x[580]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v579	#x[580]
n2
o2	#*
v579	#x[580]
v580	#x[581]
o5	#^
v580	#x[581]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v580	#x[581]
n2
o2	#*
v580	#x[581]
v581	#x[582]
o5	#^
v581	#x[582]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v581	#x[582]
n2
o2	#*
v581	#x[582]
v582	#x[583]
o5	#^
v582	#x[583]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v582	#x[583]
n2
o2	#*
v582	#x[583]
v583	#x[584]
o5	#^
v583	#x[584]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v583	#x[584]
n2
o2	#*
v583	#x[584]
v584	#x[585]
o5	#^
v584	#x[585]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v584	#x[585]
n2
o2	#*
v584	#x[585]
v585	#x[586]
o5	#^
v585	#x[586]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v585	#x[586]
n2
o2	#*
v585	#x[586]
v586	#x[587]
o5	#^
v586	#x[587]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v586	#x[587]
n2
o2	#*
v586	#x[587]
v587	#x[588]
o5	#^
v587	#x[588]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v587	#x[588]
n2
o2	#*
v587	#x[588]
v588	#x[589]
o5	#^
v588	#x[589]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v588	#x[589]
n2
o2	#*
v588	#x[589]
v589	#x[590]
o5	#^
v589	#x[590]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v589	#x[590]
n2
o2	#*
v589	#x[590]
v590	#x[591]
o5	#^
v590	#x[591]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v590	#x[591]
n2
o2	#*
v590	#x[591]
v591	#x[592]
o5	#^
v591	#x[592]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v591	#x[592]
n2
o2	#*
v591	#x[592]
v592	#x[593]
o5	#^
v592	#x[593]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v592	#x[593]
n2
o2	#*
v592	#x[593]
v593	#x[594]
o5	#^
v593	#x[594]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v593	#x[594]
n2
o2	#*
v593	#x[594]
v594	#x[595]
o5	#^
v594	#x[595]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v594	#x[595]
n2
o2	#*
v594	#x[595]
v595	#x[596]
o5	#^
v595	#x[596]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v595	#x[596]
n2
o2	#*
v595	#x[596]
v596	#x[597]
o5	#^
v596	#x[597]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v596	#x[597]
n2
o2	#*
v596	#x[597]
v597	#x[598]
o5	#^
v597	#x[598]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v597	#x[598]
n2
o2	#*
v597	#x[598]
v598	#x[599]
o5	#^
v598	#x[599]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v598	#x[599]
n2
o2	#*
v598	#x[599]
v599	#x[600]
o5	#^
v599	#x[600]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v599	#x[600]
n2
o2	#*
v599	#x[600]
v600	#x[601]
o5	#^
v600	#x[601]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v600	#x[601]
n2
o2	#*
v600	#x[601]
v601	#x[602]
o5	#^
v601	#x[602]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v601	#x[602]
n2
o2	#*
v601	#x[602]
v602	#x[603]
o5	#^
v602	#x[603]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v602	#x[603]
n2
o2	#*
v602	#x[603]
v603	#x[604]
o5	#^
v603	#x[604]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v603	#x[604]
n2
o2	#*
v603	#x[604]
v604	#x[605]
o5	#^
v604	#x[605]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v604	#x[605]
n2
o2	#*
v604	#x[605]
v605	#x[606]
o5	#^
v605	#x[606]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v605	#x[606]
n2
o2	#*
v605	#x[606]
v606	#x[607]
o5	#^
v606	#x[607]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v606	#x[607]
n2
o2	#*
v606	#x[607]
v607	#x[608]
o5	#^
v607	#x[608]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v607	#x[608]
n2
o2	#*
v607	#x[608]
v608	#x[609]
o5	#^
v608	#x[609]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v608	#x[609]
n2
o2	#*
v608	#x[609]
v609	#x[610]
o5	#^
v609	#x[610]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v609	#x[610]
n2
o2	#*
v609	#x[610]
v610	#x[611]
o5	#^
v610	#x[611]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v610	#x[611]
n2
o2	#*
v610	#x[611]
v611	#x[612]
o5	#^
v611	#x[612]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v611	#x[612]
n2
o2	#*
v611	#x[612]
v612	#x[613]
o5	#^
v612	#x[613]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v612	#x[613]
n2
o2	#*
v612	#x[613]
v613	#x[614]
o5	#^
v613	#x[614]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v613	#x[614]
n2
o2	#*
v613	#x[614]
v614	#x[615]
o5	#^
v614	#x[615]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v614	#x[615]
n2
o2	#*
v614	#x[615]
v615	#x[616]
o5	#^
v615	#x[616]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v615	#x[616]
n2
o2	#*
v615	#x[616]
v616	#x[617]
o5	#^
v616	#x[617]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v616	#x[617]
n2
o2	#*
v616	#x[617]
v617	#x[618]
o5	#^
v617	#x[618]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v617	#x[618]
n2
o2	#*
v617	#x[618]
v618	#x[619]
o5	#^
v618	#x[619]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v618	#x[619]
n2
o2	#*
v618	#x[619]
v619	#x[620]
o5	#^
v619	#x[620]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v619	#x[620]
n2
o2	#*
v619	#x[620]
v620	#x[621]
o5	#^
v620	#x[621]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v620	#x[621]
n2
o2	#*
v620	#x[621]
v621	#x[622]
o5	#^
v621	#x[622]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v621	#x[622]
n2
o2	#*
v621	#x[622]
v622	#x[623]
o5	#^
v622	#x[623]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v622	#x[623]
n2
o2	#*
v622	#x[623]
v623	#x[624]
o5	#^
v623	#x[624]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v623	#x[624]
n2
o2	#*
v623	#x[624]
v624	#x[625]
o5	#^
v624	#x[625]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v624	#x[625]
n2
o2	#*
v624	#x[625]
v625	#x[626]
o5	#^
v625	#x[626]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v625	#x[626]
n2
o2	#*
v625	#x[626]
v626	#x[627]
o5	#^
v626	#x[627]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v626	#x[627]
n2
o2	#*
v626	#x[627]
v627	#x[628]
o5	#^
v627	#x[628]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v627	#x[628]
n2
o2	#*
v627	#x[628]
v628	#x[629]
o5	#^
v628	#x[629]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v628	#x[629]
n2
o2	#*
v628	#x[629]
v629	#x[630]
o5	#^
v629	#x[630]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v629	#x[630]
n2
o2	#*
v629	#x[630]
v630	#x[631]
o5	#^
v630	#x[631]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v630	#x[631]
n2
o2	#*
v630	#x[631]
v631	#x[632]
o5	#^
v631	#x[632]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v631	#x[632]
n2
o2	#*
v631	#x[632]
v632	#x[633]
o5	#^
v632	#x[633]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v632	#x[633]
n2
o2	#*
v632	#x[633]
v633	#x[634]
o5	#^
v633	#x[634]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v633	#x[634]
n2
o2	#*
v633	#x[634]
v634	#x[635]
o5	#^
v634	#x[635]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v634	#x[635]
n2
o2	#*
v634	#x[635]
v635	#x[636]
o5	#^
v635	#x[636]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v635	#x[636]
n2
o2	#*
v635	#x[636]
v636	#x[637]
o5	#^
v636	#x[637]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v636	#x[637]
n2
o2	#*
v636	#x[637]
v637	#x[638]
o5	#^
v637	#x[638]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v637	#x[638]
n2
o2	#*
v637	#x[638]
v638	#x[639]
o5	#^
v638	#x[639]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v638	#x[639]
n2
o2	#*
v638	#x[639]
v639	#x[640]
o5	#^
v639	#x[640]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v639	#x[640]
n2
o2	#*
v639	#x[640]
v640	#x[641]
o5	#^
v640	#x[641]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v640	#x[641]
n2
o2	#*
v640	#x[641]
v641	#x[642]
o5	#^
v641	#x[642]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v641	#x[642]
n2
o2	#*
v641	#x[642]
v642	#x[643]
o5	#^
v642	#x[643]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v642	#x[643]
n2
o2	#*
v642	#x[643]
v643	#x[644]
o5	#^
v643	#x[644]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v643	#x[644]
n2
o2	#*
v643	#x[644]
v644	#x[645]
o5	#^
v644	#x[645]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v644	#x[645]
n2
o2	#*
v644	#x[645]
v645	#x[646]
o5	#^
v645	#x[646]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v645	#x[646]
n2
o2	#*
v645	#x[646]
v646	#x[647]
o5	#^
v646	#x[647]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v646	#x[647]
n2
o2	#*
v646	#x[647]
v647	#x[648]
o5	#^
v647	#x[648]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v647	#x[648]
n2
o2	#*
v647	#x[648]
v648	#x[649]
o5	#^
v648	#x[649]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v648	#x[649]
n2
o2	#*
v648	#x[649]
v649	#x[650]
o5	#^
v649	#x[650]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v649	#x[650]
n2
o2	#*
v649	#x[650]
v650	#x[651]
o5	#^
v650	#x[651]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v650	#x[651]
n2
o2	#*
v650	#x[651]
v651	#x[652]
o5	#^
v651	#x[652]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v651	#x[652]
n2
o2	#*
v651	#x[652]
v652	#x[653]
o5	#^
v652	#x[653]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v652	#x[653]
n2
o2	#*
v652	#x[653]
v653	#x[654]
o5	#^
v653	#x[654]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v653	#x[654]
n2
o2	#*
v653	#x[654]
v654	#x[655]
o5	#^
v654	#x[655]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v654	#x[655]
n2
o2	#*
v654	#x[655]
v655	#x[656]
o5	#^
v655	#x[656]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v655	#x[656]
n2
o2	#*
v655	#x[656]
v656	#x[657]
o5	#^
v656	#x[657]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v656	#x[657]
n2
o2	#*
v656	#x[657]
v657	#x[658]
o5	#^
v657	#x[658]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v657	#x[658]
n2
o2	#*
v657	#x[658]
v658	#x[659]
o5	#^
v658	#x[659]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v658	#x[659]
n2
o2	#*
v658	#x[659]
v659	#x[660]
o5	#^
v659	#x[660]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v659	#x[660]
n2
o2	#*
v659	#x[660]
v660	#x[661]
o5	#^
v660	#x[661]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v660	#x[661]
n2
o2	#*
v660	#x[661]
v661	#x[662]
o5	#^
v661	#x[662]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v661	#x[662]
n2
o2	#*
v661	#x[662]
v662	#x[663]
o5	#^
v662	#x[663]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v662	#x[663]
n2
o2	#*
v662	#x[663]
v663	#x[664]
o5	#^
v663	#x[664]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v663	#x[664]
n2
o2	#*
v663	#x[664]
v664	#x[665]
o5	#^
v664	#x[665]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v664	#x[665]
n2
o2	#*
v664	#x[665]
v665	#x[666]
o5	#^
v665	#x[666]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v665	#x[666]
n2
o2	#*
v665	#x[666]
v666	#x[667]
o5	#^
v666	#x[667]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v666	#x[667]
n2
o2	#*
v666	#x[667]
v667	#x[668]
o5	#^
v667	#x[668]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v667	#x[668]
n2
o2	#*
v667	#x[668]
v668	#x[669]
o5	#^
v668	#x[669]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v668	#x[669]
n2
o2	#*
v668	#x[669]
v669	#x[670]
o5	#^
v669	#x[670]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v669	#x[670]
n2
o2	#*
v669	#x[670]
v670	#x[671]
o5	#^
v670	#x[671]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v670	#x[671]
n2
o2	#*
v670	#x[671]
v671	#x[672]
o5	#^
v671	#x[672]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v671	#x[672]
n2
o2	#*
v671	#x[672]
v672	#x[673]
o5	#^
v672	#x[673]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v672	#x[673]
n2
o2	#*
v672	#x[673]
v673	#x[674]
o5	#^
v673	#x[674]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v673	#x[674]
n2
o2	#*
v673	#x[674]
v674	#x[675]
o5	#^
v674	#x[675]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v674	#x[675]
n2
o2	#*
v674	#x[675]
v675	#x[676]
o5	#^
v675	#x[676]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v675	#x[676]
n2
o2	#*
v675	#x[676]
v676	#x[677]
o5	#^
v676	#x[677]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v676	#x[677]
n2
o2	#*
v676	#x[677]
v677	#x[678]
o5	#^
v677	#x[678]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v677	#x[678]
n2
o2	#*
v677	#x[678]
v678	#x[679]
o5	#^
v678	#x[679]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v678	#x[679]
n2
o2	#*
v678	#x[679]
v679	#x[680]
o5	#^
v679	#x[680]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v679	#x[680]
n2
o2	#*
v679	#x[680]
v680	#x[681]
o5	#^
v680	#x[681]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v680	#x[681]
n2
o2	#*
v680	#x[681]
v681	#x[682]
o5	#^
v681	#x[682]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v681	#x[682]
n2
o2	#*
v681	#x[682]
v682	#x[683]
o5	#^
v682	#x[683]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v682	#x[683]
n2
o2	#*
v682	#x[683]
v683	#x[684]
o5	#^
v683	#x[684]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v683	#x[684]
n2
o2	#*
v683	#x[684]
v684	#x[685]
o5	#^
v684	#x[685]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v684	#x[685]
n2
o2	#*
v684	#x[685]
v685	#x[686]
o5	#^
v685	#x[686]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v685	#x[686]
n2
o2	#*
v685	#x[686]
v686	#x[687]
o5	#^
v686	#x[687]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v686	#x[687]
n2
o2	#*
v686	#x[687]
v687	#x[688]
o5	#^
v687	#x[688]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v687	#x[688]
n2
o2	#*
v687	#x[688]
v688	#x[689]
o5	#^
v688	#x[689]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v688	#x[689]
n2
o2	#*
v688	#x[689]
v689	#x[690]
o5	#^
v689	#x[690]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v689	#x[690]
n2
o2	#*
v689	#x[690]
v690	#x[691]
o5	#^
v690	#x[691]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v690	#x[691]
n2
o2	#*
v690	#x[691]
v691	#x[692]
o5	#^
v691	#x[692]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v691	#x[692]
n2
o2	#*
v691	#x[692]
v692	#x[693]
o5	#^
v692	#x[693]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v692	#x[693]
n2
o2	#*
v692	#x[693]
v693	#x[694]
o5	#^
v693	#x[694]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v693	#x[694]
n2
o2	#*
v693	#x[694]
v694	#x[695]
o5	#^
v694	#x[695]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v694	#x[695]
n2
o2	#*
v694	#x[695]
v695	#x[696]
o5	#^
v695	#x[696]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v695	#x[696]
n2
o2	#*
v695	#x[696]
v696	#x[697]
o5	#^
v696	#x[697]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v696	#x[697]
n2
o2	#*
v696	#x[697]
v697	#x[698]
o5	#^
v697	#x[698]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v697	#x[698]
n2
o2	#*
v697	#x[698]
v698	#x[699]
o5	#^
v698	#x[699]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v698	#x[699]
n2
o2	#*
v698	#x[699]
v699	#x[700]
o5	#^
v699	#x[700]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v699	#x[700]
n2
o2	#*
v699	#x[700]
v700	#x[701]
o5	#^
v700	#x[701]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v700	#x[701]
n2
o2	#*
v700	#x[701]
v701	#x[702]
o5	#^
v701	#x[702]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v701	#x[702]
n2
o2	#*
v701	#x[702]
v702	#x[703]
o5	#^
v702	#x[703]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v702	#x[703]
n2
o2	#*
v702	#x[703]
v703	#x[704]
o5	#^
v703	#x[704]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v703	#x[704]
n2
o2	#*
v703	#x[704]
v704	#x[705]
o5	#^
v704	#x[705]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v704	#x[705]
n2
o2	#*
v704	#x[705]
v705	#x[706]
o5	#^
v705	#x[706]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v705	#x[706]
n2
o2	#*
v705	#x[706]
v706	#x[707]
o5	#^
v706	#x[707]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v706	#x[707]
n2
o2	#*
v706	#x[707]
v707	#x[708]
o5	#^
v707	#x[708]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v707	#x[708]
n2
o2	#*
v707	#x[708]
v708	#x[709]
o5	#^
v708	#x[709]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v708	#x[709]
n2
o2	#*
v708	#x[709]
v709	#x[710]
o5	#^
v709	#x[710]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v709	#x[710]
n2
o2	#*
v709	#x[710]
v710	#x[711]
o5	#^
v710	#x[711]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v710	#x[711]
n2
o2	#*
v710	#x[711]
v711	#x[712]
o5	#^
v711	#x[712]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v711	#x[712]
n2
o2	#*
v711	#x[712]
v712	#x[713]
o5	#^
v712	#x[713]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v712	#x[713]
n2
o2	#*
v712	#x[713]
v713	#x[714]
o5	#^
v713	#x[714]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v713	#x[714]
n2
o2	#*
v713	#x[714]
v714	#x[715]
o5	#^
v714	#x[715]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v714	#x[715]
n2
o2	#*
v714	#x[715]
v715	#x[716]
o5	#^
v715	#x[716]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v715	#x[716]
n2
o2	#*
v715	#x[716]
v716	#x[717]
o5	#^
v716	#x[717]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v716	#x[717]
n2
o2	#*
v716	#x[717]
v717	#x[718]
o5	#^
v717	#x[718]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v717	#x[718]
n2
o2	#*
v717	#x[718]
v718	#x[719]
o5	#^
v718	#x[719]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v718	#x[719]
n2
o2	#*
v718	#x[719]
v719	#x[720]
o5	#^
v719	#x[720]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v719	#x[720]
n2
o2	#*
v719	#x[720]
v720	#x[721]
o5	#^
v720	#x[721]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v720	#x[721]
n2
o2	#*
v720	#x[721]
v721	#x[722]
o5	#^
v721	#x[722]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v721	#x[722]
n2
o2	#*
v721	#x[722]
v722	#x[723]
o5	#^
v722	#x[723]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v722	#x[723]
n2
o2	#*
v722	#x[723]
v723	#x[724]
o5	#^
v723	#x[724]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v723	#x[724]
n2
o2	#*
v723	#x[724]
v724	#x[725]
o5	#^
v724	#x[725]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v724	#x[725]
n2
o2	#*
v724	#x[725]
v725	#x[726]
o5	#^
v725	#x[726]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v725	#x[726]
n2
o2	#*
v725	#x[726]
v726	#x[727]
o5	#^
v726	#x[727]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v726	#x[727]
n2
o2	#*
v726	#x[727]
v727	#x[728]
o5	#^
v727	#x[728]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v727	#x[728]
n2
o2	#*
v727	#x[728]
v728	#x[729]
o5	#^
v728	#x[729]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v728	#x[729]
n2
o2	#*
v728	#x[729]
v729	#x[730]
o5	#^
v729	#x[730]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v729	#x[730]
n2
o2	#*
v729	#x[730]
v730	#x[731]
o5	#^
v730	#x[731]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v730	#x[731]
n2
o2	#*
v730	#x[731]
v731	#x[732]
o5	#^
v731	#x[732]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v731	#x[732]
n2
o2	#*
v731	#x[732]
v732	#x[733]
o5	#^
v732	#x[733]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v732	#x[733]
n2
o2	#*
v732	#x[733]
v733	#x[734]
o5	#^
v733	#x[734]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v733	#x[734]
n2
o2	#*
v733	#x[734]
v734	#x[735]
o5	#^
v734	#x[735]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v734	#x[735]
n2
o2	#*
v734	#x[735]
v735	#x[736]
o5	#^
v735	#x[736]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v735	#x[736]
n2
o2	#*
v735	#x[736]
v736	#x[737]
o5	#^
v736	#x[737]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v736	#x[737]
n2
o2	#*
v736	#x[737]
v737	#x[738]
o5	#^
v737	#x[738]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v737	#x[738]
n2
o2	#*
v737	#x[738]
v738	#x[739]
o5	#^
v738	#x[739]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v738	#x[739]
n2
o2	#*
v738	#x[739]
v739	#x[740]
o5	#^
v739	#x[740]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v739	#x[740]
n2
o2	#*
v739	#x[740]
v740	#x[741]
o5	#^
v740	#x[741]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v740	#x[741]
n2
o2	#*
v740	#x[741]
v741	#x[742]
o5	#^
v741	#x[742]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v741	#x[742]
n2
o2	#*
v741	#x[742]
v742	#x[743]
o5	#^
v742	#x[743]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v742	#x[743]
n2
o2	#*
v742	#x[743]
v743	#x[744]
o5	#^
v743	#x[744]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v743	#x[744]
n2
o2	#*
v743	#x[744]
v744	#x[745]
o5	#^
v744	#x[745]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v744	#x[745]
n2
o2	#*
v744	#x[745]
v745	#x[746]
o5	#^
v745	#x[746]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v745	#x[746]
n2
o2	#*
v745	#x[746]
v746	#x[747]
o5	#^
v746	#x[747]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v746	#x[747]
n2
o2	#*
v746	#x[747]
v747	#x[748]
o5	#^
v747	#x[748]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v747	#x[748]
n2
o2	#*
v747	#x[748]
v748	#x[749]
o5	#^
v748	#x[749]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v748	#x[749]
n2
o2	#*
v748	#x[749]
v749	#x[750]
o5	#^
v749	#x[750]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v749	#x[750]
n2
o2	#*
v749	#x[750]
v750	#x[751]
o5	#^
v750	#x[751]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v750	#x[751]
n2
o2	#*
v750	#x[751]
v751	#x[752]
o5	#^
v751	#x[752]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v751	#x[752]
n2
o2	#*
v751	#x[752]
v752	#x[753]
o5	#^
v752	#x[753]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v752	#x[753]
n2
o2	#*
v752	#x[753]
v753	#x[754]
o5	#^
v753	#x[754]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v753	#x[754]
n2
o2	#*
v753	#x[754]
v754	#x[755]
o5	#^
v754	#x[755]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v754	#x[755]
n2
o2	#*
v754	#x[755]
v755	#x[756]
o5	#^
v755	#x[756]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v755	#x[756]
n2
o2	#*
v755	#x[756]
v756	#x[757]
o5	#^
v756	#x[757]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v756	#x[757]
n2
o2	#*
v756	#x[757]
v757	#x[758]
o5	#^
v757	#x[758]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v757	#x[758]
n2
o2	#*
v757	#x[758]
v758	#x[759]
o5	#^
v758	#x[759]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v758	#x[759]
n2
o2	#*
v758	#x[759]
v759	#x[760]
o5	#^
v759	#x[760]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v759	#x[760]
n2
o2	#*
v759	#x[760]
v760	#x[761]
o5	#^
v760	#x[761]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v760	#x[761]
n2
o2	#*
v760	#x[761]
v761	#x[762]
o5	#^
v761	#x[762]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v761	#x[762]
n2
o2	#*
v761	#x[762]
v762	#x[763]
o5	#^
v762	#x[763]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v762	#x[763]
n2
o2	#*
v762	#x[763]
v763	#x[764]
o5	#^
v763	#x[764]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v763	#x[764]
n2
o2	#*
v763	#x[764]
v764	#x[765]
o5	#^
v764	#x[765]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v764	#x[765]
n2
o2	#*
v764	#x[765]
v765	#x[766]
o5	#^
v765	#x[766]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v765	#x[766]
n2
o2	#*
v765	#x[766]
v766	#x[767]
o5	#^
v766	#x[767]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v766	#x[767]
n2
o2	#*
v766	#x[767]
v767	#x[768]
o5	#^
v767	#x[768]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v767	#x[768]
n2
o2	#*
v767	#x[768]
v768	#x[769]
o5	#^
v768	#x[769]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v768	#x[769]
n2
o2	#*
v768	#x[769]
v769	#x[770]
o5	#^
v769	#x[770]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v769	#x[770]
n2
o2	#*
v769	#x[770]
v770	#x[771]
o5	#^
v770	#x[771]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v770	#x[771]
n2
o2	#*
v770	#x[771]
v771	#x[772]
o5	#^
v771	#x[772]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v771	#x[772]
n2
o2	#*
v771	#x[772]
v772	#x[773]
o5	#^
v772	#x[773]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v772	#x[773]
n2
o2	#*
v772	#x[773]
v773	#x[774]
o5	#^
v773	#x[774]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v773	#x[774]
n2
o2	#*
v773	#x[774]
v774	#x[775]
o5	#^
v774	#x[775]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v774	#x[775]
n2
o2	#*
v774	#x[775]
v775	#x[776]
o5	#^
v775	#x[776]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v775	#x[776]
n2
o2	#*
v775	#x[776]
v776	#x[777]
o5	#^
v776	#x[777]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v776	#x[777]
n2
o2	#*
v776	#x[777]
v777	#x[778]
o5	#^
v777	#x[778]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v777	#x[778]
n2
o2	#*
v777	#x[778]
v778	#x[779]
o5	#^
v778	#x[779]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v778	#x[779]
n2
o2	#*
v778	#x[779]
v779	#x[780]
o5	#^
v779	#x[780]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v779	#x[780]
n2
o2	#*
v779	#x[780]
v780	#x[781]
o5	#^
v780	#x[781]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v780	#x[781]
n2
o2	#*
v780	#x[781]
v781	#x[782]
o5	#^
v781	#x[782]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v781	#x[782]
n2
o2	#*
v781	#x[782]
v782	#x[783]
o5	#^
v782	#x[783]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v782	#x[783]
n2
o2	#*
v782	#x[783]
v783	#x[784]
o5	#^
v783	#x[784]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v783	#x[784]
n2
o2	#*
v783	#x[784]
v784	#x[785]
o5	#^
v784	#x[785]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v784	#x[785]
n2
o2	#*
v784	#x[785]
v785	#x[786]
o5	#^
v785	#x[786]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v785	#x[786]
n2
o2	#*
v785	#x[786]
v786	#x[787]
o5	#^
v786	#x[787]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v786	#x[787]
n2
o2	#*
v786	#x[787]
v787	#x[788]
o5	#^
v787	#x[788]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v787	#x[788]
n2
o2	#*
v787	#x[788]
v788	#x[789]
o5	#^
v788	#x[789]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v788	#x[789]
n2
o2	#*
v788	#x[789]
v789	#x[790]
o5	#^
v789	#x[790]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v789	#x[790]
n2
o2	#*
v789	#x[790]
v790	#x[791]
o5	#^
v790	#x[791]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v790	#x[791]
n2
o2	#*
v790	#x[791]
v791	#x[792]
o5	#^
v791	#x[792]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v791	#x[792]
n2
o2	#*
v791	#x[792]
v792	#x[793]
o5	#^
v792	#x[793]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v792	#x[793]
n2
o2	#*
v792	#x[793]
v793	#x[794]
o5	#^
v793	#x[794]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v793	#x[794]
n2
o2	#*
v793	#x[794]
v794	#x[795]
o5	#^
v794	#x[795]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v794	#x[795]
n2
o2	#*
v794	#x[795]
v795	#x[796]
o5	#^
v795	#x[796]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v795	#x[796]
n2
o2	#*
v795	#x[796]
v796	#x[797]
o5	#^
v796	#x[797]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v796	#x[797]
n2
o2	#*
v796	#x[797]
v797	#x[798]
o5	#^
v797	#x[798]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v797	#x[798]
n2
o2	#*
v797	#x[798]
v798	#x[799]
o5	#^
v798	#x[799]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v798	#x[799]
n2
o2	#*
v798	#x[799]
v799	#x[800]
o5	#^
v799	#x[800]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v799	#x[800]
n2
o2	#*
v799	#x[800]
v800	#x[801]
o5	#^
v800	#x[801]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v800	#x[801]
n2
o2	#*
v800	#x[801]
v801	#x[802]
o5	#^
v801	#x[802]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v801	#x[802]
n2
o2	#*
v801	#x[802]
v802	#x[803]
o5	#^
v802	#x[803]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v802	#x[803]
n2
o2	#*
v802	#x[803]
v803	#x[804]
o5	#^
v803	#x[804]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v803	#x[804]
n2
o2	#*
v803	#x[804]
v804	#x[805]
o5	#^
v804	#x[805]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v804	#x[805]
n2
o2	#*
v804	#x[805]
v805	#x[806]
o5	#^
v805	#x[806]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v805	#x[806]
n2
o2	#*
v805	#x[806]
v806	#x[807]
o5	#^
v806	#x[807]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v806	#x[807]
n2
o2	#*
v806	#x[807]
v807	#x[808]
o5	#^
v807	#x[808]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v807	#x[808]
n2
o2	#*
v807	#x[808]
v808	#x[809]
o5	#^
v808	#x[809]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v808	#x[809]
n2
o2	#*
v808	#x[809]
v809	#x[810]
o5	#^
v809	#x[810]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v809	#x[810]
n2
o2	#*
v809	#x[810]
v810	#x[811]
o5	#^
v810	#x[811]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v810	#x[811]
n2
o2	#*
v810	#x[811]
v811	#x[812]
o5	#^
v811	#x[812]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v811	#x[812]
n2
o2	#*
v811	#x[812]
v812	#x[813]
o5	#^
v812	#x[813]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v812	#x[813]
n2
o2	#*
v812	#x[813]
v813	#x[814]
o5	#^
v813	#x[814]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v813	#x[814]
n2
o2	#*
v813	#x[814]
v814	#x[815]
o5	#^
v814	#x[815]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v814	#x[815]
n2
o2	#*
v814	#x[815]
v815	#x[816]
o5	#^
v815	#x[816]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v815	#x[816]
n2
o2	#*
v815	#x[816]
v816	#x[817]
o5	#^
v816	#x[817]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v816	#x[817]
n2
o2	#*
v816	#x[817]
v817	#x[818]
o5	#^
v817	#x[818]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v817	#x[818]
n2
o2	#*
v817	#x[818]
v818	#x[819]
o5	#^
v818	#x[819]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v818	#x[819]
n2
o2	#*
v818	#x[819]
v819	#x[820]
o5	#^
v819	#x[820]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v819	#x[820]
n2
o2	#*
v819	#x[820]
v820	#x[821]
o5	#^
v820	#x[821]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v820	#x[821]
n2
o2	#*
v820	#x[821]
v821	#x[822]
o5	#^
v821	#x[822]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v821	#x[822]
n2
o2	#*
v821	#x[822]
v822	#x[823]
o5	#^
v822	#x[823]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v822	#x[823]
n2
o2	#*
v822	#x[823]
v823	#x[824]
o5	#^
v823	#x[824]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v823	#x[824]
n2
o2	#*
v823	#x[824]
v824	#x[825]
o5	#^
v824	#x[825]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v824	#x[825]
n2
o2	#*
v824	#x[825]
v825	#x[826]
o5	#^
v825	#x[826]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v825	#x[826]
n2
o2	#*
v825	#x[826]
v826	#x[827]
o5	#^
v826	#x[827]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v826	#x[827]
n2
o2	#*
v826	#x[827]
v827	#x[828]
o5	#^
v827	#x[828]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v827	#x[828]
n2
o2	#*
v827	#x[828]
v828	#x[829]
o5	#^
v828	#x[829]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v828	#x[829]
n2
o2	#*
v828	#x[829]
v829	#x[830]
o5	#^
v829	#x[830]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v829	#x[830]
n2
o2	#*
v829	#x[830]
v830	#x[831]
o5	#^
v830	#x[831]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v830	#x[831]
n2
o2	#*
v830	#x[831]
v831	#x[832]
o5	#^
v831	#x[832]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v831	#x[832]
n2
o2	#*
v831	#x[832]
v832	#x[833]
o5	#^
v832	#x[833]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v832	#x[833]
n2
o2	#*
v832	#x[833]
v833	#x[834]
o5	#^
v833	#x[834]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v833	#x[834]
n2
o2	#*
v833	#x[834]
v834	#x[835]
o5	#^
v834	#x[835]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v834	#x[835]
n2
o2	#*
v834	#x[835]
v835	#x[836]
o5	#^
v835	#x[836]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v835	#x[836]
n2
o2	#*
v835	#x[836]
v836	#x[837]
o5	#^
v836	#x[837]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v836	#x[837]
n2
o2	#*
v836	#x[837]
v837	#x[838]
o5	#^
v837	#x[838]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v837	#x[838]
n2
o2	#*
v837	#x[838]
v838	#x[839]
o5	#^
v838	#x[839]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v838	#x[839]
n2
o2	#*
v838	#x[839]
v839	#x[840]
o5	#^
v839	#x[840]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v839	#x[840]
n2
o2	#*
v839	#x[840]
v840	#x[841]
o5	#^
v840	#x[841]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v840	#x[841]
n2
o2	#*
v840	#x[841]
v841	#x[842]
o5	#^
v841	#x[842]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v841	#x[842]
n2
o2	#*
v841	#x[842]
v842	#x[843]
o5	#^
v842	#x[843]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v842	#x[843]
n2
o2	#*
v842	#x[843]
v843	#x[844]
o5	#^
v843	#x[844]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v843	#x[844]
n2
o2	#*
v843	#x[844]
v844	#x[845]
o5	#^
v844	#x[845]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v844	#x[845]
n2
o2	#*
v844	#x[845]
v845	#x[846]
o5	#^
v845	#x[846]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v845	#x[846]
n2
o2	#*
v845	#x[846]
v846	#x[847]
o5	#^
v846	#x[847]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v846	#x[847]
n2
o2	#*
v846	#x[847]
v847	#x[848]
o5	#^
v847	#x[848]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v847	#x[848]
n2
o2	#*
v847	#x[848]
v848	#x[849]
o5	#^
v848	#x[849]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v848	#x[849]
n2
o2	#*
v848	#x[849]
v849	#x[850]
o5	#^
v849	#x[850]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v849	#x[850]
n2
o2	#*
v849	#x[850]
v850	#x[851]
o5	#^
v850	#x[851]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v850	#x[851]
n2
o2	#*
v850	#x[851]
v851	#x[852]
o5	#^
v851	#x[852]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v851	#x[852]
n2
o2	#*
v851	#x[852]
v852	#x[853]
o5	#^
v852	#x[853]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v852	#x[853]
n2
o2	#*
v852	#x[853]
v853	#x[854]
o5	#^
v853	#x[854]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v853	#x[854]
n2
o2	#*
v853	#x[854]
v854	#x[855]
o5	#^
v854	#x[855]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v854	#x[855]
n2
o2	#*
v854	#x[855]
v855	#x[856]
o5	#^
v855	#x[856]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v855	#x[856]
n2
o2	#*
v855	#x[856]
v856	#x[857]
o5	#^
v856	#x[857]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v856	#x[857]
n2
o2	#*
v856	#x[857]
v857	#x[858]
o5	#^
v857	#x[858]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v857	#x[858]
n2
o2	#*
v857	#x[858]
v858	#x[859]
o5	#^
v858	#x[859]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v858	#x[859]
n2
o2	#*
v858	#x[859]
v859	#x[860]
o5	#^
v859	#x[860]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v859	#x[860]
n2
o2	#*
v859	#x[860]
v860	#x[861]
o5	#^
v860	#x[861]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v860	#x[861]
n2
o2	#*
v860	#x[861]
v861	#x[862]
o5	#^
v861	#x[862]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v861	#x[862]
n2
o2	#*
v861	#x[862]
v862	#x[863]
o5	#^
v862	#x[863]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v862	#x[863]
n2
o2	#*
v862	#x[863]
v863	#x[864]
o5	#^
v863	#x[864]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v863	#x[864]
n2
o2	#*
v863	#x[864]
v864	#x[865]
o5	#^
v864	#x[865]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v864	#x[865]
n2
o2	#*
v864	#x[865]
v865	#x[866]
o5	#^
v865	#x[866]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v865	#x[866]
n2
o2	#*
v865	#x[866]
v866	#x[867]
o5	#^
v866	#x[867]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v866	#x[867]
n2
o2	#*
v866	#x[867]
v867	#x[868]
o5	#^
v867	#x[868]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v867	#x[868]
n2
o2	#*
v867	#x[868]
v868	#x[869]
o5	#^
v868	#x[869]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v868	#x[869]
n2
o2	#*
v868	#x[869]
v869	#x[870]
o5	#^
v869	#x[870]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v869	#x[870]
n2
o2	#*
v869	#x[870]
v870	#x[871]
o5	#^
v870	#x[871]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v870	#x[871]
n2
o2	#*
v870	#x[871]
v871	#x[872]
o5	#^
v871	#x[872]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v871	#x[872]
n2
o2	#*
v871	#x[872]
v872	#x[873]
o5	#^
v872	#x[873]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v872	#x[873]
n2
o2	#*
v872	#x[873]
v873	#x[874]
o5	#^
v873	#x[874]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v873	#x[874]
n2
o2	#*
v873	#x[874]
v874	#x[875]
o5	#^
v874	#x[875]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v874	#x[875]
n2
o2	#*
v874	#x[875]
v875	#x[876]
o5	#^
v875	#x[876]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v875	#x[876]
n2
o2	#*
v875	#x[876]
v876	#x[877]
o5	#^
v876	#x[877]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v876	#x[877]
n2
o2	#*
v876	#x[877]
v877	#x[878]
o5	#^
v877	#x[878]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v877	#x[878]
n2
o2	#*
v877	#x[878]
v878	#x[879]
o5	#^
v878	#x[879]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v878	#x[879]
n2
o2	#*
v878	#x[879]
v879	#x[880]
o5	#^
v879	#x[880]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v879	#x[880]
n2
o2	#*
v879	#x[880]
v880	#x[881]
o5	#^
v880	#x[881]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v880	#x[881]
n2
o2	#*
v880	#x[881]
v881	#x[882]
o5	#^
v881	#x[882]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v881	#x[882]
n2
o2	#*
v881	#x[882]
v882	#x[883]
o5	#^
v882	#x[883]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v882	#x[883]
n2
o2	#*
v882	#x[883]
v883	#x[884]
o5	#^
v883	#x[884]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v883	#x[884]
n2
o2	#*
v883	#x[884]
v884	#x[885]
o5	#^
v884	#x[885]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v884	#x[885]
n2
o2	#*
v884	#x[885]
v885	#x[886]
o5	#^
v885	#x[886]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v885	#x[886]
n2
o2	#*
v885	#x[886]
v886	#x[887]
o5	#^
v886	#x[887]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v886	#x[887]
n2
o2	#*
v886	#x[887]
v887	#x[888]
o5	#^
v887	#x[888]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v887	#x[888]
n2
o2	#*
v887	#x[888]
v888	#x[889]
o5	#^
v888	#x[889]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v888	#x[889]
n2
o2	#*
v888	#x[889]
v889	#x[890]
o5	#^
v889	#x[890]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v889	#x[890]
n2
o2	#*
v889	#x[890]
v890	#x[891]
o5	#^
v890	#x[891]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v890	#x[891]
n2
o2	#*
v890	#x[891]
v891	#x[892]
o5	#^
v891	#x[892]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v891	#x[892]
n2
o2	#*
v891	#x[892]
v892	#x[893]
o5	#^
v892	#x[893]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v892	#x[893]
n2
o2	#*
v892	#x[893]
v893	#x[894]
o5	#^
v893	#x[894]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v893	#x[894]
n2
o2	#*
v893	#x[894]
v894	#x[895]
o5	#^
v894	#x[895]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v894	#x[895]
n2
o2	#*
v894	#x[895]
v895	#x[896]
o5	#^
v895	#x[896]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v895	#x[896]
n2
o2	#*
v895	#x[896]
v896	#x[897]
o5	#^
v896	#x[897]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v896	#x[897]
n2
o2	#*
v896	#x[897]
v897	#x[898]
o5	#^
v897	#x[898]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v897	#x[898]
n2
o2	#*
v897	#x[898]
v898	#x[899]
o5	#^
v898	#x[899]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v898	#x[899]
n2
o2	#*
v898	#x[899]
v899	#x[900]
o5	#^
v899	#x[900]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v899	#x[900]
n2
o2	#*
v899	#x[900]
v900	#x[901]
o5	#^
v900	#x[901]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v900	#x[901]
n2
o2	#*
v900	#x[901]
v901	#x[902]
o5	#^
v901	#x[902]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v901	#x[902]
n2
o2	#*
v901	#x[902]
v902	#x[903]
o5	#^
v902	#x[903]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v902	#x[903]
n2
o2	#*
v902	#x[903]
v903	#x[904]
o5	#^
v903	#x[904]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v903	#x[904]
n2
o2	#*
v903	#x[904]
v904	#x[905]
o5	#^
v904	#x[905]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v904	#x[905]
n2
o2	#*
v904	#x[905]
v905	#x[906]
o5	#^
v905	#x[906]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v905	#x[906]
n2
o2	#*
v905	#x[906]
v906	#x[907]
o5	#^
v906	#x[907]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v906	#x[907]
n2
o2	#*
v906	#x[907]
v907	#x[908]
o5	#^
v907	#x[908]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v907	#x[908]
n2
o2	#*
v907	#x[908]
v908	#x[909]
o5	#^
v908	#x[909]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v908	#x[909]
n2
o2	#*
v908	#x[909]
v909	#x[910]
o5	#^
v909	#x[910]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v909	#x[910]
n2
o2	#*
v909	#x[910]
v910	#x[911]
o5	#^
v910	#x[911]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v910	#x[911]
n2
o2	#*
v910	#x[911]
v911	#x[912]
o5	#^
v911	#x[912]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v911	#x[912]
n2
o2	#*
v911	#x[912]
v912	#x[913]
o5	#^
v912	#x[913]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v912	#x[913]
n2
o2	#*
v912	#x[913]
v913	#x[914]
o5	#^
v913	#x[914]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v913	#x[914]
n2
o2	#*
v913	#x[914]
v914	#x[915]
o5	#^
v914	#x[915]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v914	#x[915]
n2
o2	#*
v914	#x[915]
v915	#x[916]
o5	#^
v915	#x[916]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v915	#x[916]
n2
o2	#*
v915	#x[916]
v916	#x[917]
o5	#^
v916	#x[917]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v916	#x[917]
n2
o2	#*
v916	#x[917]
v917	#x[918]
o5	#^
v917	#x[918]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v917	#x[918]
n2
o2	#*
v917	#x[918]
v918	#x[919]
o5	#^
v918	#x[919]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v918	#x[919]
n2
o2	#*
v918	#x[919]
v919	#x[920]
o5	#^
v919	#x[920]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v919	#x[920]
n2
o2	#*
v919	#x[920]
v920	#x[921]
o5	#^
v920	#x[921]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v920	#x[921]
n2
o2	#*
v920	#x[921]
v921	#x[922]
o5	#^
v921	#x[922]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v921	#x[922]
n2
o2	#*
v921	#x[922]
v922	#x[923]
o5	#^
v922	#x[923]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v922	#x[923]
n2
o2	#*
v922	#x[923]
v923	#x[924]
o5	#^
v923	#x[924]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v923	#x[924]
n2
o2	#*
v923	#x[924]
v924	#x[925]
o5	#^
v924	#x[925]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v924	#x[925]
n2
o2	#*
v924	#x[925]
v925	#x[926]
o5	#^
v925	#x[926]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v925	#x[926]
n2
o2	#*
v925	#x[926]
v926	#x[927]
o5	#^
v926	#x[927]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v926	#x[927]
n2
o2	#*
v926	#x[927]
v927	#x[928]
o5	#^
v927	#x[928]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v927	#x[928]
n2
o2	#*
v927	#x[928]
v928	#x[929]
o5	#^
v928	#x[929]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v928	#x[929]
n2
o2	#*
v928	#x[929]
v929	#x[930]
o5	#^
v929	#x[930]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v929	#x[930]
n2
o2	#*
v929	#x[930]
v930	#x[931]
o5	#^
v930	#x[931]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v930	#x[931]
n2
o2	#*
v930	#x[931]
v931	#x[932]
o5	#^
v931	#x[932]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v931	#x[932]
n2
o2	#*
v931	#x[932]
v932	#x[933]
o5	#^
v932	#x[933]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v932	#x[933]
n2
o2	#*
v932	#x[933]
v933	#x[934]
o5	#^
v933	#x[934]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v933	#x[934]
n2
o2	#*
v933	#x[934]
v934	#x[935]
o5	#^
v934	#x[935]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v934	#x[935]
n2
o2	#*
v934	#x[935]
v935	#x[936]
o5	#^
v935	#x[936]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v935	#x[936]
n2
o2	#*
v935	#x[936]
v936	#x[937]
o5	#^
v936	#x[937]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v936	#x[937]
n2
o2	#*
v936	#x[937]
v937	#x[938]
o5	#^
v937	#x[938]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v937	#x[938]
n2
o2	#*
v937	#x[938]
v938	#x[939]
o5	#^
v938	#x[939]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v938	#x[939]
n2
o2	#*
v938	#x[939]
v939	#x[940]
o5	#^
v939	#x[940]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v939	#x[940]
n2
o2	#*
v939	#x[940]
v940	#x[941]
o5	#^
v940	#x[941]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v940	#x[941]
n2
o2	#*
v940	#x[941]
v941	#x[942]
o5	#^
v941	#x[942]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v941	#x[942]
n2
o2	#*
v941	#x[942]
v942	#x[943]
o5	#^
v942	#x[943]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v942	#x[943]
n2
o2	#*
v942	#x[943]
v943	#x[944]
o5	#^
v943	#x[944]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v943	#x[944]
n2
o2	#*
v943	#x[944]
v944	#x[945]
o5	#^
v944	#x[945]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v944	#x[945]
n2
o2	#*
v944	#x[945]
v945	#x[946]
o5	#^
v945	#x[946]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v945	#x[946]
n2
o2	#*
v945	#x[946]
v946	#x[947]
o5	#^
v946	#x[947]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v946	#x[947]
n2
o2	#*
v946	#x[947]
v947	#x[948]
o5	#^
v947	#x[948]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v947	#x[948]
n2
o2	#*
v947	#x[948]
v948	#x[949]
o5	#^
v948	#x[949]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v948	#x[949]
n2
o2	#*
v948	#x[949]
v949	#x[950]
o5	#^
v949	#x[950]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v949	#x[950]
n2
o2	#*
v949	#x[950]
v950	#x[951]
o5	#^
v950	#x[951]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v950	#x[951]
n2
o2	#*
v950	#x[951]
v951	#x[952]
o5	#^
v951	#x[952]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v951	#x[952]
n2
o2	#*
v951	#x[952]
v952	#x[953]
o5	#^
v952	#x[953]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v952	#x[953]
n2
o2	#*
v952	#x[953]
v953	#x[954]
o5	#^
v953	#x[954]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v953	#x[954]
n2
o2	#*
v953	#x[954]
v954	#x[955]
o5	#^
v954	#x[955]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v954	#x[955]
n2
o2	#*
v954	#x[955]
v955	#x[956]
o5	#^
v955	#x[956]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v955	#x[956]
n2
o2	#*
v955	#x[956]
v956	#x[957]
o5	#^
v956	#x[957]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v956	#x[957]
n2
o2	#*
v956	#x[957]
v957	#x[958]
o5	#^
v957	#x[958]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v957	#x[958]
n2
o2	#*
v957	#x[958]
v958	#x[959]
o5	#^
v958	#x[959]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v958	#x[959]
n2
o2	#*
v958	#x[959]
v959	#x[960]
o5	#^
v959	#x[960]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v959	#x[960]
n2
o2	#*
v959	#x[960]
v960	#x[961]
o5	#^
v960	#x[961]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v960	#x[961]
n2
o2	#*
v960	#x[961]
v961	#x[962]
o5	#^
v961	#x[962]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v961	#x[962]
n2
o2	#*
v961	#x[962]
v962	#x[963]
o5	#^
v962	#x[963]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v962	#x[963]
n2
o2	#*
v962	#x[963]
v963	#x[964]
o5	#^
v963	#x[964]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v963	#x[964]
n2
o2	#*
v963	#x[964]
v964	#x[965]
o5	#^
v964	#x[965]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v964	#x[965]
n2
o2	#*
v964	#x[965]
v965	#x[966]
o5	#^
v965	#x[966]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v965	#x[966]
n2
o2	#*
v965	#x[966]
v966	#x[967]
o5	#^
v966	#x[967]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v966	#x[967]
n2
o2	#*
v966	#x[967]
v967	#x[968]
o5	#^
v967	#x[968]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v967	#x[968]
n2
o2	#*
v967	#x[968]
v968	#x[969]
o5	#^
v968	#x[969]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v968	#x[969]
n2
o2	#*
v968	#x[969]
v969	#x[970]
o5	#^
v969	#x[970]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v969	#x[970]
n2
o2	#*
v969	#x[970]
v970	#x[971]
o5	#^
v970	#x[971]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v970	#x[971]
n2
o2	#*
v970	#x[971]
v971	#x[972]
o5	#^
v971	#x[972]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v971	#x[972]
n2
o2	#*
v971	#x[972]
v972	#x[973]
o5	#^
v972	#x[973]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v972	#x[973]
n2
o2	#*
v972	#x[973]
v973	#x[974]
o5	#^
v973	#x[974]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v973	#x[974]
n2
o2	#*
v973	#x[974]
v974	#x[975]
o5	#^
v974	#x[975]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v974	#x[975]
n2
o2	#*
v974	#x[975]
v975	#x[976]
o5	#^
v975	#x[976]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v975	#x[976]
n2
o2	#*
v975	#x[976]
v976	#x[977]
o5	#^
v976	#x[977]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v976	#x[977]
n2
o2	#*
v976	#x[977]
v977	#x[978]
o5	#^
v977	#x[978]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v977	#x[978]
n2
o2	#*
v977	#x[978]
v978	#x[979]
o5	#^
v978	#x[979]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v978	#x[979]
n2
o2	#*
v978	#x[979]
v979	#x[980]
o5	#^
v979	#x[980]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v979	#x[980]
n2
o2	#*
v979	#x[980]
v980	#x[981]
o5	#^
v980	#x[981]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v980	#x[981]
n2
o2	#*
v980	#x[981]
v981	#x[982]
o5	#^
v981	#x[982]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v981	#x[982]
n2
o2	#*
v981	#x[982]
v982	#x[983]
o5	#^
v982	#x[983]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v982	#x[983]
n2
o2	#*
v982	#x[983]
v983	#x[984]
o5	#^
v983	#x[984]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v983	#x[984]
n2
o2	#*
v983	#x[984]
v984	#x[985]
o5	#^
v984	#x[985]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v984	#x[985]
n2
o2	#*
v984	#x[985]
v985	#x[986]
o5	#^
v985	#x[986]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v985	#x[986]
n2
o2	#*
v985	#x[986]
v986	#x[987]
o5	#^
v986	#x[987]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v986	#x[987]
n2
o2	#*
v986	#x[987]
v987	#x[988]
o5	#^
v987	#x[988]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v987	#x[988]
n2
o2	#*
v987	#x[988]
v988	#x[989]
o5	#^
v988	#x[989]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v988	#x[989]
n2
o2	#*
v988	#x[989]
v989	#x[990]
o5	#^
v989	#x[990]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v989	#x[990]
n2
o2	#*
v989	#x[990]
v990	#x[991]
o5	#^
v990	#x[991]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v990	#x[991]
n2
o2	#*
v990	#x[991]
v991	#x[992]
o5	#^
v991	#x[992]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v991	#x[992]
n2
o2	#*
v991	#x[992]
v992	#x[993]
o5	#^
v992	#x[993]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v992	#x[993]
n2
o2	#*
v992	#x[993]
v993	#x[994]
o5	#^
v993	#x[994]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v993	#x[994]
n2
o2	#*
v993	#x[994]
v994	#x[995]
o5	#^
v994	#x[995]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v994	#x[995]
n2
o2	#*
v994	#x[995]
v995	#x[996]
o5	#^
v995	#x[996]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v995	#x[996]
n2
o2	#*
v995	#x[996]
v996	#x[997]
o5	#^
v996	#x[997]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v996	#x[997]
n2
o2	#*
v996	#x[997]
v997	#x[998]
o5	#^
v997	#x[998]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v997	#x[998]
n2
o2	#*
v997	#x[998]
v998	#x[999]
o5	#^
v998	#x[999]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v998	#x[999]
n2
o2	#*
v998	#x[999]
v999	#x[1000]
o5	#^
v999	#x[1000]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v999	#x[1000]
n2
o2	#*
v999	#x[1000]
v1000	#x[1001]
o5	#^
v1000	#x[1001]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1000	#x[1001]
n2
o2	#*
v1000	#x[1001]
v1001	#x[1002]
o5	#^
v1001	#x[1002]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1001	#x[1002]
n2
o2	#*
v1001	#x[1002]
v1002	#x[1003]
o5	#^
v1002	#x[1003]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1002	#x[1003]
n2
o2	#*
v1002	#x[1003]
v1003	#x[1004]
o5	#^
v1003	#x[1004]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1003	#x[1004]
n2
o2	#*
v1003	#x[1004]
v1004	#x[1005]
o5	#^
v1004	#x[1005]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1004	#x[1005]
n2
o2	#*
v1004	#x[1005]
v1005	#x[1006]
o5	#^
v1005	#x[1006]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1005	#x[1006]
n2
o2	#*
v1005	#x[1006]
v1006	#x[1007]
o5	#^
v1006	#x[1007]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1006	#x[1007]
n2
o2	#*
v1006	#x[1007]
v1007	#x[1008]
o5	#^
v1007	#x[1008]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1007	#x[1008]
n2
o2	#*
v1007	#x[1008]
v1008	#x[1009]
o5	#^
v1008	#x[1009]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1008	#x[1009]
n2
o2	#*
v1008	#x[1009]
v1009	#x[1010]
o5	#^
v1009	#x[1010]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1009	#x[1010]
n2
o2	#*
v1009	#x[1010]
v1010	#x[1011]
o5	#^
v1010	#x[1011]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1010	#x[1011]
n2
o2	#*
v1010	#x[1011]
v1011	#x[1012]
o5	#^
v1011	#x[1012]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1011	#x[1012]
n2
o2	#*
v1011	#x[1012]
v1012	#x[1013]
o5	#^
v1012	#x[1013]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1012	#x[1013]
n2
o2	#*
v1012	#x[1013]
v1013	#x[1014]
o5	#^
v1013	#x[1014]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1013	#x[1014]
n2
o2	#*
v1013	#x[1014]
v1014	#x[1015]
o5	#^
v1014	#x[1015]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1014	#x[1015]
n2
o2	#*
v1014	#x[1015]
v1015	#x[1016]
o5	#^
v1015	#x[1016]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1015	#x[1016]
n2
o2	#*
v1015	#x[1016]
v1016	#x[1017]
o5	#^
v1016	#x[1017]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1016	#x[1017]
n2
o2	#*
v1016	#x[1017]
v1017	#x[1018]
o5	#^
v1017	#x[1018]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1017	#x[1018]
n2
o2	#*
v1017	#x[1018]
v1018	#x[1019]
o5	#^
v1018	#x[1019]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1018	#x[1019]
n2
o2	#*
v1018	#x[1019]
v1019	#x[1020]
o5	#^
v1019	#x[1020]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1019	#x[1020]
n2
o2	#*
v1019	#x[1020]
v1020	#x[1021]
o5	#^
v1020	#x[1021]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1020	#x[1021]
n2
o2	#*
v1020	#x[1021]
v1021	#x[1022]
o5	#^
v1021	#x[1022]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1021	#x[1022]
n2
o2	#*
v1021	#x[1022]
v1022	#x[1023]
o5	#^
v1022	#x[1023]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1022	#x[1023]
n2
o2	#*
v1022	#x[1023]
v1023	#x[1024]
o5	#^
v1023	#x[1024]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1023	#x[1024]
n2
o2	#*
v1023	#x[1024]
v1024	#x[1025]
o5	#^
v1024	#x[1025]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1024	#x[1025]
n2
o2	#*
v1024	#x[1025]
v1025	#x[1026]
o5	#^
v1025	#x[1026]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1025	#x[1026]
n2
o2	#*
v1025	#x[1026]
v1026	#x[1027]
o5	#^
v1026	#x[1027]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1026	#x[1027]
n2
o2	#*
v1026	#x[1027]
v1027	#x[1028]
o5	#^
v1027	#x[1028]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1027	#x[1028]
n2
o2	#*
v1027	#x[1028]
v1028	#x[1029]
o5	#^
v1028	#x[1029]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1028	#x[1029]
n2
o2	#*
v1028	#x[1029]
v1029	#x[1030]
o5	#^
v1029	#x[1030]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1029	#x[1030]
n2
o2	#*
v1029	#x[1030]
v1030	#x[1031]
o5	#^
v1030	#x[1031]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1030	#x[1031]
n2
o2	#*
v1030	#x[1031]
v1031	#x[1032]
o5	#^
v1031	#x[1032]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1031	#x[1032]
n2
o2	#*
v1031	#x[1032]
v1032	#x[1033]
o5	#^
v1032	#x[1033]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1032	#x[1033]
n2
o2	#*
v1032	#x[1033]
v1033	#x[1034]
o5	#^
v1033	#x[1034]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1033	#x[1034]
n2
o2	#*
v1033	#x[1034]
v1034	#x[1035]
o5	#^
v1034	#x[1035]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1034	#x[1035]
n2
o2	#*
v1034	#x[1035]
v1035	#x[1036]
o5	#^
v1035	#x[1036]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1035	#x[1036]
n2
o2	#*
v1035	#x[1036]
v1036	#x[1037]
o5	#^
v1036	#x[1037]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1036	#x[1037]
n2
o2	#*
v1036	#x[1037]
v1037	#x[1038]
o5	#^
v1037	#x[1038]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1037	#x[1038]
n2
o2	#*
v1037	#x[1038]
v1038	#x[1039]
o5	#^
v1038	#x[1039]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1038	#x[1039]
n2
o2	#*
v1038	#x[1039]
v1039	#x[1040]
o5	#^
v1039	#x[1040]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1039	#x[1040]
n2
o2	#*
v1039	#x[1040]
v1040	#x[1041]
o5	#^
v1040	#x[1041]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1040	#x[1041]
n2
o2	#*
v1040	#x[1041]
v1041	#x[1042]
o5	#^
v1041	#x[1042]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1041	#x[1042]
n2
o2	#*
v1041	#x[1042]
v1042	#x[1043]
o5	#^
v1042	#x[1043]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1042	#x[1043]
n2
o2	#*
v1042	#x[1043]
v1043	#x[1044]
o5	#^
v1043	#x[1044]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1043	#x[1044]
n2
o2	#*
v1043	#x[1044]
v1044	#x[1045]
o5	#^
v1044	#x[1045]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1044	#x[1045]
n2
o2	#*
v1044	#x[1045]
v1045	#x[1046]
o5	#^
v1045	#x[1046]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1045	#x[1046]
n2
o2	#*
v1045	#x[1046]
v1046	#x[1047]
o5	#^
v1046	#x[1047]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1046	#x[1047]
n2
o2	#*
v1046	#x[1047]
v1047	#x[1048]
o5	#^
v1047	#x[1048]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1047	#x[1048]
n2
o2	#*
v1047	#x[1048]
v1048	#x[1049]
o5	#^
v1048	#x[1049]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1048	#x[1049]
n2
o2	#*
v1048	#x[1049]
v1049	#x[1050]
o5	#^
v1049	#x[1050]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1049	#x[1050]
n2
o2	#*
v1049	#x[1050]
v1050	#x[1051]
o5	#^
v1050	#x[1051]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1050	#x[1051]
n2
o2	#*
v1050	#x[1051]
v1051	#x[1052]
o5	#^
v1051	#x[1052]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1051	#x[1052]
n2
o2	#*
v1051	#x[1052]
v1052	#x[1053]
o5	#^
v1052	#x[1053]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1052	#x[1053]
n2
o2	#*
v1052	#x[1053]
v1053	#x[1054]
o5	#^
v1053	#x[1054]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1053	#x[1054]
n2
o2	#*
v1053	#x[1054]
v1054	#x[1055]
o5	#^
v1054	#x[1055]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1054	#x[1055]
n2
o2	#*
v1054	#x[1055]
v1055	#x[1056]
o5	#^
v1055	#x[1056]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1055	#x[1056]
n2
o2	#*
v1055	#x[1056]
v1056	#x[1057]
o5	#^
v1056	#x[1057]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1056	#x[1057]
n2
o2	#*
v1056	#x[1057]
v1057	#x[1058]
o5	#^
v1057	#x[1058]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1057	#x[1058]
n2
o2	#*
v1057	#x[1058]
v1058	#x[1059]
o5	#^
v1058	#x[1059]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1058	#x[1059]
n2
o2	#*
v1058	#x[1059]
v1059	#x[1060]
o5	#^
v1059	#x[1060]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1059	#x[1060]
n2
o2	#*
v1059	#x[1060]
v1060	#x[1061]
o5	#^
v1060	#x[1061]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1060	#x[1061]
n2
o2	#*
v1060	#x[1061]
v1061	#x[1062]
o5	#^
v1061	#x[1062]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1061	#x[1062]
n2
o2	#*
v1061	#x[1062]
v1062	#x[1063]
o5	#^
v1062	#x[1063]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1062	#x[1063]
n2
o2	#*
v1062	#x[1063]
v1063	#x[1064]
o5	#^
v1063	#x[1064]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1063	#x[1064]
n2
o2	#*
v1063	#x[1064]
v1064	#x[1065]
o5	#^
v1064	#x[1065]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1064	#x[1065]
n2
o2	#*
v1064	#x[1065]
v1065	#x[1066]
o5	#^
v1065	#x[1066]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1065	#x[1066]
n2
o2	#*
v1065	#x[1066]
v1066	#x[1067]
o5	#^
v1066	#x[1067]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1066	#x[1067]
n2
o2	#*
v1066	#x[1067]
v1067	#x[1068]
o5	#^
v1067	#x[1068]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1067	#x[1068]
n2
o2	#*
v1067	#x[1068]
v1068	#x[1069]
o5	#^
v1068	#x[1069]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1068	#x[1069]
n2
o2	#*
v1068	#x[1069]
v1069	#x[1070]
o5	#^
v1069	#x[1070]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1069	#x[1070]
n2
o2	#*
v1069	#x[1070]
v1070	#x[1071]
o5	#^
v1070	#x[1071]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1070	#x[1071]
n2
o2	#*
v1070	#x[1071]
v1071	#x[1072]
o5	#^
v1071	#x[1072]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1071	#x[1072]
n2
o2	#*
v1071	#x[1072]
v1072	#x[1073]
o5	#^
v1072	#x[1073]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1072	#x[1073]
n2
o2	#*
v1072	#x[1073]
v1073	#x[1074]
o5	#^
v1073	#x[1074]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1073	#x[1074]
n2
o2	#*
v1073	#x[1074]
v1074	#x[1075]
o5	#^
v1074	#x[1075]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1074	#x[1075]
n2
o2	#*
v1074	#x[1075]
v1075	#x[1076]
o5	#^
v1075	#x[1076]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1075	#x[1076]
n2
o2	#*
v1075	#x[1076]
v1076	#x[1077]
o5	#^
v1076	#x[1077]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1076	#x[1077]
n2
o2	#*
v1076	#x[1077]
v1077	#x[1078]
o5	#^
v1077	#x[1078]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1077	#x[1078]
n2
o2	#*
v1077	#x[1078]
v1078	#x[1079]
o5	#^
v1078	#x[1079]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1078	#x[1079]
n2
o2	#*
v1078	#x[1079]
v1079	#x[1080]
o5	#^
v1079	#x[1080]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1079	#x[1080]
n2
o2	#*
v1079	#x[1080]
v1080	#x[1081]
o5	#^
v1080	#x[1081]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1080	#x[1081]
n2
o2	#*
v1080	#x[1081]
v1081	#x[1082]
o5	#^
v1081	#x[1082]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1081	#x[1082]
n2
o2	#*
v1081	#x[1082]
v1082	#x[1083]
o5	#^
v1082	#x[1083]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1082	#x[1083]
n2
o2	#*
v1082	#x[1083]
v1083	#x[1084]
o5	#^
v1083	#x[1084]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1083	#x[1084]
n2
o2	#*
v1083	#x[1084]
v1084	#x[1085]
o5	#^
v1084	#x[1085]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1084	#x[1085]
n2
o2	#*
v1084	#x[1085]
v1085	#x[1086]
o5	#^
v1085	#x[1086]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1085	#x[1086]
n2
o2	#*
v1085	#x[1086]
v1086	#x[1087]
o5	#^
v1086	#x[1087]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1086	#x[1087]
n2
o2	#*
v1086	#x[1087]
v1087	#x[1088]
o5	#^
v1087	#x[1088]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1087	#x[1088]
n2
o2	#*
v1087	#x[1088]
v1088	#x[1089]
o5	#^
v1088	#x[1089]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1088	#x[1089]
n2
o2	#*
v1088	#x[1089]
v1089	#x[1090]
o5	#^
v1089	#x[1090]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1089	#x[1090]
n2
o2	#*
v1089	#x[1090]
v1090	#x[1091]
o5	#^
v1090	#x[1091]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1090	#x[1091]
n2
o2	#*
v1090	#x[1091]
v1091	#x[1092]
o5	#^
v1091	#x[1092]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1091	#x[1092]
n2
o2	#*
v1091	#x[1092]
v1092	#x[1093]
o5	#^
v1092	#x[1093]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1092	#x[1093]
n2
o2	#*
v1092	#x[1093]
v1093	#x[1094]
o5	#^
v1093	#x[1094]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1093	#x[1094]
n2
o2	#*
v1093	#x[1094]
v1094	#x[1095]
o5	#^
v1094	#x[1095]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1094	#x[1095]
n2
o2	#*
v1094	#x[1095]
v1095	#x[1096]
o5	#^
v1095	#x[1096]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1095	#x[1096]
n2
o2	#*
v1095	#x[1096]
v1096	#x[1097]
o5	#^
v1096	#x[1097]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1096	#x[1097]
n2
o2	#*
v1096	#x[1097]
v1097	#x[1098]
o5	#^
v1097	#x[1098]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1097	#x[1098]
n2
o2	#*
v1097	#x[1098]
v1098	#x[1099]
o5	#^
v1098	#x[1099]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1098	#x[1099]
n2
o2	#*
v1098	#x[1099]
v1099	#x[1100]
o5	#^
v1099	#x[1100]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1099	#x[1100]
n2
o2	#*
v1099	#x[1100]
v1100	#x[1101]
o5	#^
v1100	#x[1101]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1100	#x[1101]
n2
o2	#*
v1100	#x[1101]
v1101	#x[1102]
o5	#^
v1101	#x[1102]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1101	#x[1102]
n2
o2	#*
v1101	#x[1102]
v1102	#x[1103]
o5	#^
v1102	#x[1103]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1102	#x[1103]
n2
o2	#*
v1102	#x[1103]
v1103	#x[1104]
o5	#^
v1103	#x[1104]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1103	#x[1104]
n2
o2	#*
v1103	#x[1104]
v1104	#x[1105]
o5	#^
v1104	#x[1105]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1104	#x[1105]
n2
o2	#*
v1104	#x[1105]
v1105	#x[1106]
o5	#^
v1105	#x[1106]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1105	#x[1106]
n2
o2	#*
v1105	#x[1106]
v1106	#x[1107]
o5	#^
v1106	#x[1107]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1106	#x[1107]
n2
o2	#*
v1106	#x[1107]
v1107	#x[1108]
o5	#^
v1107	#x[1108]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1107	#x[1108]
n2
o2	#*
v1107	#x[1108]
v1108	#x[1109]
o5	#^
v1108	#x[1109]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1108	#x[1109]
n2
o2	#*
v1108	#x[1109]
v1109	#x[1110]
o5	#^
v1109	#x[1110]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1109	#x[1110]
n2
o2	#*
v1109	#x[1110]
v1110	#x[1111]
o5	#^
v1110	#x[1111]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1110	#x[1111]
n2
o2	#*
v1110	#x[1111]
v1111	#x[1112]
o5	#^
v1111	#x[1112]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1111	#x[1112]
n2
o2	#*
v1111	#x[1112]
v1112	#x[1113]
o5	#^
v1112	#x[1113]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1112	#x[1113]
n2
o2	#*
v1112	#x[1113]
v1113	#x[1114]
o5	#^
v1113	#x[1114]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1113	#x[1114]
n2
o2	#*
v1113	#x[1114]
v1114	#x[1115]
o5	#^
v1114	#x[1115]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1114	#x[1115]
n2
o2	#*
v1114	#x[1115]
v1115	#x[1116]
o5	#^
v1115	#x[1116]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1115	#x[1116]
n2
o2	#*
v1115	#x[1116]
v1116	#x[1117]
o5	#^
v1116	#x[1117]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1116	#x[1117]
n2
o2	#*
v1116	#x[1117]
v1117	#x[1118]
o5	#^
v1117	#x[1118]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1117	#x[1118]
n2
o2	#*
v1117	#x[1118]
v1118	#x[1119]
o5	#^
v1118	#x[1119]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1118	#x[1119]
n2
o2	#*
v1118	#x[1119]
v1119	#x[1120]
o5	#^
v1119	#x[1120]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1119	#x[1120]
n2
o2	#*
v1119	#x[1120]
v1120	#x[1121]
o5	#^
v1120	#x[1121]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1120	#x[1121]
n2
o2	#*
v1120	#x[1121]
v1121	#x[1122]
o5	#^
v1121	#x[1122]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1121	#x[1122]
n2
o2	#*
v1121	#x[1122]
v1122	#x[1123]
o5	#^
v1122	#x[1123]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1122	#x[1123]
n2
o2	#*
v1122	#x[1123]
v1123	#x[1124]
o5	#^
v1123	#x[1124]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1123	#x[1124]
n2
o2	#*
v1123	#x[1124]
v1124	#x[1125]
o5	#^
v1124	#x[1125]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1124	#x[1125]
n2
o2	#*
v1124	#x[1125]
v1125	#x[1126]
o5	#^
v1125	#x[1126]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1125	#x[1126]
n2
o2	#*
v1125	#x[1126]
v1126	#x[1127]
o5	#^
v1126	#x[1127]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1126	#x[1127]
n2
o2	#*
v1126	#x[1127]
v1127	#x[1128]
o5	#^
v1127	#x[1128]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1127	#x[1128]
n2
o2	#*
v1127	#x[1128]
v1128	#x[1129]
o5	#^
v1128	#x[1129]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1128	#x[1129]
n2
o2	#*
v1128	#x[1129]
v1129	#x[1130]
o5	#^
v1129	#x[1130]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1129	#x[1130]
n2
o2	#*
v1129	#x[1130]
v1130	#x[1131]
o5	#^
v1130	#x[1131]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1130	#x[1131]
n2
o2	#*
v1130	#x[1131]
v1131	#x[1132]
o5	#^
v1131	#x[1132]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1131	#x[1132]
n2
o2	#*
v1131	#x[1132]
v1132	#x[1133]
o5	#^
v1132	#x[1133]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1132	#x[1133]
n2
o2	#*
v1132	#x[1133]
v1133	#x[1134]
o5	#^
v1133	#x[1134]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1133	#x[1134]
n2
o2	#*
v1133	#x[1134]
v1134	#x[1135]
o5	#^
v1134	#x[1135]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1134	#x[1135]
n2
o2	#*
v1134	#x[1135]
v1135	#x[1136]
o5	#^
v1135	#x[1136]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1135	#x[1136]
n2
o2	#*
v1135	#x[1136]
v1136	#x[1137]
o5	#^
v1136	#x[1137]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1136	#x[1137]
n2
o2	#*
v1136	#x[1137]
v1137	#x[1138]
o5	#^
v1137	#x[1138]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1137	#x[1138]
n2
o2	#*
v1137	#x[1138]
v1138	#x[1139]
o5	#^
v1138	#x[1139]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1138	#x[1139]
n2
o2	#*
v1138	#x[1139]
v1139	#x[1140]
o5	#^
v1139	#x[1140]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1139	#x[1140]
n2
o2	#*
v1139	#x[1140]
v1140	#x[1141]
o5	#^
v1140	#x[1141]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1140	#x[1141]
n2
o2	#*
v1140	#x[1141]
v1141	#x[1142]
o5	#^
v1141	#x[1142]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1141	#x[1142]
n2
o2	#*
v1141	#x[1142]
v1142	#x[1143]
o5	#^
v1142	#x[1143]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1142	#x[1143]
n2
o2	#*
v1142	#x[1143]
v1143	#x[1144]
o5	#^
v1143	#x[1144]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1143	#x[1144]
n2
o2	#*
v1143	#x[1144]
v1144	#x[1145]
o5	#^
v1144	#x[1145]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1144	#x[1145]
n2
o2	#*
v1144	#x[1145]
v1145	#x[1146]
o5	#^
v1145	#x[1146]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1145	#x[1146]
n2
o2	#*
v1145	#x[1146]
v1146	#x[1147]
o5	#^
v1146	#x[1147]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1146	#x[1147]
n2
o2	#*
v1146	#x[1147]
v1147	#x[1148]
o5	#^
v1147	#x[1148]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1147	#x[1148]
n2
o2	#*
v1147	#x[1148]
v1148	#x[1149]
o5	#^
v1148	#x[1149]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1148	#x[1149]
n2
o2	#*
v1148	#x[1149]
v1149	#x[1150]
o5	#^
v1149	#x[1150]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1149	#x[1150]
n2
o2	#*
v1149	#x[1150]
v1150	#x[1151]
o5	#^
v1150	#x[1151]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1150	#x[1151]
n2
o2	#*
v1150	#x[1151]
v1151	#x[1152]
o5	#^
v1151	#x[1152]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1151	#x[1152]
n2
o2	#*
v1151	#x[1152]
v1152	#x[1153]
o5	#^
v1152	#x[1153]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1152	#x[1153]
n2
o2	#*
v1152	#x[1153]
v1153	#x[1154]
o5	#^
v1153	#x[1154]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1153	#x[1154]
n2
o2	#*
v1153	#x[1154]
v1154	#x[1155]
o5	#^
v1154	#x[1155]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1154	#x[1155]
n2
o2	#*
v1154	#x[1155]
v1155	#x[1156]
o5	#^
v1155	#x[1156]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1155	#x[1156]
n2
o2	#*
v1155	#x[1156]
v1156	#x[1157]
o5	#^
v1156	#x[1157]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1156	#x[1157]
n2
o2	#*
v1156	#x[1157]
v1157	#x[1158]
o5	#^
v1157	#x[1158]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1157	#x[1158]
n2
o2	#*
v1157	#x[1158]
v1158	#x[1159]
o5	#^
v1158	#x[1159]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1158	#x[1159]
n2
o2	#*
v1158	#x[1159]
v1159	#x[1160]
o5	#^
v1159	#x[1160]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1159	#x[1160]
n2
o2	#*
v1159	#x[1160]
v1160	#x[1161]
o5	#^
v1160	#x[1161]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1160	#x[1161]
n2
o2	#*
v1160	#x[1161]
v1161	#x[1162]
o5	#^
v1161	#x[1162]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1161	#x[1162]
n2
o2	#*
v1161	#x[1162]
v1162	#x[1163]
o5	#^
v1162	#x[1163]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1162	#x[1163]
n2
o2	#*
v1162	#x[1163]
v1163	#x[1164]
o5	#^
v1163	#x[1164]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1163	#x[1164]
n2
o2	#*
v1163	#x[1164]
v1164	#x[1165]
o5	#^
v1164	#x[1165]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1164	#x[1165]
n2
o2	#*
v1164	#x[1165]
v1165	#x[1166]
o5	#^
v1165	#x[1166]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1165	#x[1166]
n2
o2	#*
v1165	#x[1166]
v1166	#x[1167]
o5	#^
v1166	#x[1167]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1166	#x[1167]
n2
o2	#*
v1166	#x[1167]
v1167	#x[1168]
o5	#^
v1167	#x[1168]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1167	#x[1168]
n2
o2	#*
v1167	#x[1168]
v1168	#x[1169]
o5	#^
v1168	#x[1169]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1168	#x[1169]
n2
o2	#*
v1168	#x[1169]
v1169	#x[1170]
o5	#^
v1169	#x[1170]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1169	#x[1170]
n2
o2	#*
v1169	#x[1170]
v1170	#x[1171]
o5	#^
v1170	#x[1171]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1170	#x[1171]
n2
o2	#*
v1170	#x[1171]
v1171	#x[1172]
o5	#^
v1171	#x[1172]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1171	#x[1172]
n2
o2	#*
v1171	#x[1172]
v1172	#x[1173]
o5	#^
v1172	#x[1173]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1172	#x[1173]
n2
o2	#*
v1172	#x[1173]
v1173	#x[1174]
o5	#^
v1173	#x[1174]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1173	#x[1174]
n2
o2	#*
v1173	#x[1174]
v1174	#x[1175]
o5	#^
v1174	#x[1175]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1174	#x[1175]
n2
o2	#*
v1174	#x[1175]
v1175	#x[1176]
o5	#^
v1175	#x[1176]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1175	#x[1176]
n2
o2	#*
v1175	#x[1176]
v1176	#x[1177]
o5	#^
v1176	#x[1177]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1176	#x[1177]
n2
o2	#*
v1176	#x[1177]
v1177	#x[1178]
o5	#^
v1177	#x[1178]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1177	#x[1178]
n2
o2	#*
v1177	#x[1178]
v1178	#x[1179]
o5	#^
v1178	#x[1179]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1178	#x[1179]
n2
o2	#*
v1178	#x[1179]
v1179	#x[1180]
o5	#^
v1179	#x[1180]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1179	#x[1180]
n2
o2	#*
v1179	#x[1180]
v1180	#x[1181]
o5	#^
v1180	#x[1181]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1180	#x[1181]
n2
o2	#*
v1180	#x[1181]
v1181	#x[1182]
o5	#^
v1181	#x[1182]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1181	#x[1182]
n2
o2	#*
v1181	#x[1182]
v1182	#x[1183]
o5	#^
v1182	#x[1183]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1182	#x[1183]
n2
o2	#*
v1182	#x[1183]
v1183	#x[1184]
o5	#^
v1183	#x[1184]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1183	#x[1184]
n2
o2	#*
v1183	#x[1184]
v1184	#x[1185]
o5	#^
v1184	#x[1185]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1184	#x[1185]
n2
o2	#*
v1184	#x[1185]
v1185	#x[1186]
o5	#^
v1185	#x[1186]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1185	#x[1186]
n2
o2	#*
v1185	#x[1186]
v1186	#x[1187]
o5	#^
v1186	#x[1187]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1186	#x[1187]
n2
o2	#*
v1186	#x[1187]
v1187	#x[1188]
o5	#^
v1187	#x[1188]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1187	#x[1188]
n2
o2	#*
v1187	#x[1188]
v1188	#x[1189]
o5	#^
v1188	#x[1189]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1188	#x[1189]
n2
o2	#*
v1188	#x[1189]
v1189	#x[1190]
o5	#^
v1189	#x[1190]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1189	#x[1190]
n2
o2	#*
v1189	#x[1190]
v1190	#x[1191]
o5	#^
v1190	#x[1191]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1190	#x[1191]
n2
o2	#*
v1190	#x[1191]
v1191	#x[1192]
o5	#^
v1191	#x[1192]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1191	#x[1192]
n2
o2	#*
v1191	#x[1192]
v1192	#x[1193]
o5	#^
v1192	#x[1193]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1192	#x[1193]
n2
o2	#*
v1192	#x[1193]
v1193	#x[1194]
o5	#^
v1193	#x[1194]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1193	#x[1194]
n2
o2	#*
v1193	#x[1194]
v1194	#x[1195]
o5	#^
v1194	#x[1195]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1194	#x[1195]
n2
o2	#*
v1194	#x[1195]
v1195	#x[1196]
o5	#^
v1195	#x[1196]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1195	#x[1196]
n2
o2	#*
v1195	#x[1196]
v1196	#x[1197]
o5	#^
v1196	#x[1197]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1196	#x[1197]
n2
o2	#*
v1196	#x[1197]
v1197	#x[1198]
o5	#^
v1197	#x[1198]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1197	#x[1198]
n2
o2	#*
v1197	#x[1198]
v1198	#x[1199]
o5	#^
v1198	#x[1199]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1198	#x[1199]
n2
o2	#*
v1198	#x[1199]
v1199	#x[1200]
o5	#^
v1199	#x[1200]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1199	#x[1200]
n2
o2	#*
v1199	#x[1200]
v1200	#x[1201]
o5	#^
v1200	#x[1201]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1200	#x[1201]
n2
o2	#*
v1200	#x[1201]
v1201	#x[1202]
o5	#^
v1201	#x[1202]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1201	#x[1202]
n2
o2	#*
v1201	#x[1202]
v1202	#x[1203]
o5	#^
v1202	#x[1203]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1202	#x[1203]
n2
o2	#*
v1202	#x[1203]
v1203	#x[1204]
o5	#^
v1203	#x[1204]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1203	#x[1204]
n2
o2	#*
v1203	#x[1204]
v1204	#x[1205]
o5	#^
v1204	#x[1205]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1204	#x[1205]
n2
o2	#*
v1204	#x[1205]
v1205	#x[1206]
o5	#^
v1205	#x[1206]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1205	#x[1206]
n2
o2	#*
v1205	#x[1206]
v1206	#x[1207]
o5	#^
v1206	#x[1207]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1206	#x[1207]
n2
o2	#*
v1206	#x[1207]
v1207	#x[1208]
o5	#^
v1207	#x[1208]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1207	#x[1208]
n2
o2	#*
v1207	#x[1208]
v1208	#x[1209]
o5	#^
v1208	#x[1209]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1208	#x[1209]
n2
o2	#*
v1208	#x[1209]
v1209	#x[1210]
o5	#^
v1209	#x[1210]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1209	#x[1210]
n2
o2	#*
v1209	#x[1210]
v1210	#x[1211]
o5	#^
v1210	#x[1211]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1210	#x[1211]
n2
o2	#*
v1210	#x[1211]
v1211	#x[1212]
o5	#^
v1211	#x[1212]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1211	#x[1212]
n2
o2	#*
v1211	#x[1212]
v1212	#x[1213]
o5	#^
v1212	#x[1213]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1212	#x[1213]
n2
o2	#*
v1212	#x[1213]
v1213	#x[1214]
o5	#^
v1213	#x[1214]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1213	#x[1214]
n2
o2	#*
v1213	#x[1214]
v1214	#x[1215]
o5	#^
v1214	#x[1215]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1214	#x[1215]
n2
o2	#*
v1214	#x[1215]
v1215	#x[1216]
o5	#^
v1215	#x[1216]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1215	#x[1216]
n2
o2	#*
v1215	#x[1216]
v1216	#x[1217]
o5	#^
v1216	#x[1217]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1216	#x[1217]
n2
o2	#*
v1216	#x[1217]
v1217	#x[1218]
o5	#^
v1217	#x[1218]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1217	#x[1218]
n2
o2	#*
v1217	#x[1218]
v1218	#x[1219]
o5	#^
v1218	#x[1219]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1218	#x[1219]
n2
o2	#*
v1218	#x[1219]
v1219	#x[1220]
o5	#^
v1219	#x[1220]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1219	#x[1220]
n2
o2	#*
v1219	#x[1220]
v1220	#x[1221]
o5	#^
v1220	#x[1221]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1220	#x[1221]
n2
o2	#*
v1220	#x[1221]
v1221	#x[1222]
o5	#^
v1221	#x[1222]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1221	#x[1222]
n2
o2	#*
v1221	#x[1222]
v1222	#x[1223]
o5	#^
v1222	#x[1223]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1222	#x[1223]
n2
o2	#*
v1222	#x[1223]
v1223	#x[1224]
o5	#^
v1223	#x[1224]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1223	#x[1224]
n2
o2	#*
v1223	#x[1224]
v1224	#x[1225]
o5	#^
v1224	#x[1225]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1224	#x[1225]
n2
o2	#*
v1224	#x[1225]
v1225	#x[1226]
o5	#^
v1225	#x[1226]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1225	#x[1226]
n2
o2	#*
v1225	#x[1226]
v1226	#x[1227]
o5	#^
v1226	#x[1227]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1226	#x[1227]
n2
o2	#*
v1226	#x[1227]
v1227	#x[1228]
o5	#^
v1227	#x[1228]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1227	#x[1228]
n2
o2	#*
v1227	#x[1228]
v1228	#x[1229]
o5	#^
v1228	#x[1229]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1228	#x[1229]
n2
o2	#*
v1228	#x[1229]
v1229	#x[1230]
o5	#^
v1229	#x[1230]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1229	#x[1230]
n2
o2	#*
v1229	#x[1230]
v1230	#x[1231]
o5	#^
v1230	#x[1231]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1230	#x[1231]
n2
o2	#*
v1230	#x[1231]
v1231	#x[1232]
o5	#^
v1231	#x[1232]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1231	#x[1232]
n2
o2	#*
v1231	#x[1232]
v1232	#x[1233]
o5	#^
v1232	#x[1233]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1232	#x[1233]
n2
o2	#*
v1232	#x[1233]
v1233	#x[1234]
o5	#^
v1233	#x[1234]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1233	#x[1234]
n2
o2	#*
v1233	#x[1234]
v1234	#x[1235]
o5	#^
v1234	#x[1235]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1234	#x[1235]
n2
o2	#*
v1234	#x[1235]
v1235	#x[1236]
o5	#^
v1235	#x[1236]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1235	#x[1236]
n2
o2	#*
v1235	#x[1236]
v1236	#x[1237]
o5	#^
v1236	#x[1237]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1236	#x[1237]
n2
o2	#*
v1236	#x[1237]
v1237	#x[1238]
o5	#^
v1237	#x[1238]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1237	#x[1238]
n2
o2	#*
v1237	#x[1238]
v1238	#x[1239]
o5	#^
v1238	#x[1239]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1238	#x[1239]
n2
o2	#*
v1238	#x[1239]
v1239	#x[1240]
o5	#^
v1239	#x[1240]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1239	#x[1240]
n2
o2	#*
v1239	#x[1240]
v1240	#x[1241]
o5	#^
v1240	#x[1241]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1240	#x[1241]
n2
o2	#*
v1240	#x[1241]
v1241	#x[1242]
o5	#^
v1241	#x[1242]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1241	#x[1242]
n2
o2	#*
v1241	#x[1242]
v1242	#x[1243]
o5	#^
v1242	#x[1243]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1242	#x[1243]
n2
o2	#*
v1242	#x[1243]
v1243	#x[1244]
o5	#^
v1243	#x[1244]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1243	#x[1244]
n2
o2	#*
v1243	#x[1244]
v1244	#x[1245]
o5	#^
v1244	#x[1245]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1244	#x[1245]
n2
o2	#*
v1244	#x[1245]
v1245	#x[1246]
o5	#^
v1245	#x[1246]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1245	#x[1246]
n2
o2	#*
v1245	#x[1246]
v1246	#x[1247]
o5	#^
v1246	#x[1247]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1246	#x[1247]
n2
o2	#*
v1246	#x[1247]
v1247	#x[1248]
o5	#^
v1247	#x[1248]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1247	#x[1248]
n2
o2	#*
v1247	#x[1248]
v1248	#x[1249]
o5	#^
v1248	#x[1249]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1248	#x[1249]
n2
o2	#*
v1248	#x[1249]
v1249	#x[1250]
o5	#^
v1249	#x[1250]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1249	#x[1250]
n2
o2	#*
v1249	#x[1250]
v1250	#x[1251]
o5	#^
v1250	#x[1251]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1250	#x[1251]
n2
o2	#*
v1250	#x[1251]
v1251	#x[1252]
o5	#^
v1251	#x[1252]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1251	#x[1252]
n2
o2	#*
v1251	#x[1252]
v1252	#x[1253]
o5	#^
v1252	#x[1253]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1252	#x[1253]
n2
o2	#*
v1252	#x[1253]
v1253	#x[1254]
o5	#^
v1253	#x[1254]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1253	#x[1254]
n2
o2	#*
v1253	#x[1254]
v1254	#x[1255]
o5	#^
v1254	#x[1255]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1254	#x[1255]
n2
o2	#*
v1254	#x[1255]
v1255	#x[1256]
o5	#^
v1255	#x[1256]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1255	#x[1256]
n2
o2	#*
v1255	#x[1256]
v1256	#x[1257]
o5	#^
v1256	#x[1257]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1256	#x[1257]
n2
o2	#*
v1256	#x[1257]
v1257	#x[1258]
o5	#^
v1257	#x[1258]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1257	#x[1258]
n2
o2	#*
v1257	#x[1258]
v1258	#x[1259]
o5	#^
v1258	#x[1259]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1258	#x[1259]
n2
o2	#*
v1258	#x[1259]
v1259	#x[1260]
o5	#^
v1259	#x[1260]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1259	#x[1260]
n2
o2	#*
v1259	#x[1260]
v1260	#x[1261]
o5	#^
v1260	#x[1261]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1260	#x[1261]
n2
o2	#*
v1260	#x[1261]
v1261	#x[1262]
o5	#^
v1261	#x[1262]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1261	#x[1262]
n2
o2	#*
v1261	#x[1262]
v1262	#x[1263]
o5	#^
v1262	#x[1263]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1262	#x[1263]
n2
o2	#*
v1262	#x[1263]
v1263	#x[1264]
o5	#^
v1263	#x[1264]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1263	#x[1264]
n2
o2	#*
v1263	#x[1264]
v1264	#x[1265]
o5	#^
v1264	#x[1265]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1264	#x[1265]
n2
o2	#*
v1264	#x[1265]
v1265	#x[1266]
o5	#^
v1265	#x[1266]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1265	#x[1266]
n2
o2	#*
v1265	#x[1266]
v1266	#x[1267]
o5	#^
v1266	#x[1267]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1266	#x[1267]
n2
o2	#*
v1266	#x[1267]
v1267	#x[1268]
o5	#^
v1267	#x[1268]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1267	#x[1268]
n2
o2	#*
v1267	#x[1268]
v1268	#x[1269]
o5	#^
v1268	#x[1269]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1268	#x[1269]
n2
o2	#*
v1268	#x[1269]
v1269	#x[1270]
o5	#^
v1269	#x[1270]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1269	#x[1270]
n2
o2	#*
v1269	#x[1270]
v1270	#x[1271]
o5	#^
v1270	#x[1271]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1270	#x[1271]
n2
o2	#*
v1270	#x[1271]
v1271	#x[1272]
o5	#^
v1271	#x[1272]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1271	#x[1272]
n2
o2	#*
v1271	#x[1272]
v1272	#x[1273]
o5	#^
v1272	#x[1273]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1272	#x[1273]
n2
o2	#*
v1272	#x[1273]
v1273	#x[1274]
o5	#^
v1273	#x[1274]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1273	#x[1274]
n2
o2	#*
v1273	#x[1274]
v1274	#x[1275]
o5	#^
v1274	#x[1275]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1274	#x[1275]
n2
o2	#*
v1274	#x[1275]
v1275	#x[1276]
o5	#^
v1275	#x[1276]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1275	#x[1276]
n2
o2	#*
v1275	#x[1276]
v1276	#x[1277]
o5	#^
v1276	#x[1277]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1276	#x[1277]
n2
o2	#*
v1276	#x[1277]
v1277	#x[1278]
o5	#^
v1277	#x[1278]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1277	#x[1278]
n2
o2	#*
v1277	#x[1278]
v1278	#x[1279]
o5	#^
v1278	#x[1279]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1278	#x[1279]
n2
o2	#*
v1278	#x[1279]
v1279	#x[1280]
o5	#^
v1279	#x[1280]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1279	#x[1280]
n2
o2	#*
v1279	#x[1280]
v1280	#x[1281]
o5	#^
v1280	#x[1281]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1280	#x[1281]
n2
o2	#*
v1280	#x[1281]
v1281	#x[1282]
o5	#^
v1281	#x[1282]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1281	#x[1282]
n2
o2	#*
v1281	#x[1282]
v1282	#x[1283]
o5	#^
v1282	#x[1283]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1282	#x[1283]
n2
o2	#*
v1282	#x[1283]
v1283	#x[1284]
o5	#^
v1283	#x[1284]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1283	#x[1284]
n2
o2	#*
v1283	#x[1284]
v1284	#x[1285]
o5	#^
v1284	#x[1285]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1284	#x[1285]
n2
o2	#*
v1284	#x[1285]
v1285	#x[1286]
o5	#^
v1285	#x[1286]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1285	#x[1286]
n2
o2	#*
v1285	#x[1286]
v1286	#x[1287]
o5	#^
v1286	#x[1287]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1286	#x[1287]
n2
o2	#*
v1286	#x[1287]
v1287	#x[1288]
o5	#^
v1287	#x[1288]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1287	#x[1288]
n2
o2	#*
v1287	#x[1288]
v1288	#x[1289]
o5	#^
v1288	#x[1289]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1288	#x[1289]
n2
o2	#*
v1288	#x[1289]
v1289	#x[1290]
o5	#^
v1289	#x[1290]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1289	#x[1290]
n2
o2	#*
v1289	#x[1290]
v1290	#x[1291]
o5	#^
v1290	#x[1291]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1290	#x[1291]
n2
o2	#*
v1290	#x[1291]
v1291	#x[1292]
o5	#^
v1291	#x[1292]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1291	#x[1292]
n2
o2	#*
v1291	#x[1292]
v1292	#x[1293]
o5	#^
v1292	#x[1293]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1292	#x[1293]
n2
o2	#*
v1292	#x[1293]
v1293	#x[1294]
o5	#^
v1293	#x[1294]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1293	#x[1294]
n2
o2	#*
v1293	#x[1294]
v1294	#x[1295]
o5	#^
v1294	#x[1295]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1294	#x[1295]
n2
o2	#*
v1294	#x[1295]
v1295	#x[1296]
o5	#^
v1295	#x[1296]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1295	#x[1296]
n2
o2	#*
v1295	#x[1296]
v1296	#x[1297]
o5	#^
v1296	#x[1297]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1296	#x[1297]
n2
o2	#*
v1296	#x[1297]
v1297	#x[1298]
o5	#^
v1297	#x[1298]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1297	#x[1298]
n2
o2	#*
v1297	#x[1298]
v1298	#x[1299]
o5	#^
v1298	#x[1299]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1298	#x[1299]
n2
o2	#*
v1298	#x[1299]
v1299	#x[1300]
o5	#^
v1299	#x[1300]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1299	#x[1300]
n2
o2	#*
v1299	#x[1300]
v1300	#x[1301]
o5	#^
v1300	#x[1301]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1300	#x[1301]
n2
o2	#*
v1300	#x[1301]
v1301	#x[1302]
o5	#^
v1301	#x[1302]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1301	#x[1302]
n2
o2	#*
v1301	#x[1302]
v1302	#x[1303]
o5	#^
v1302	#x[1303]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1302	#x[1303]
n2
o2	#*
v1302	#x[1303]
v1303	#x[1304]
o5	#^
v1303	#x[1304]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1303	#x[1304]
n2
o2	#*
v1303	#x[1304]
v1304	#x[1305]
o5	#^
v1304	#x[1305]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1304	#x[1305]
n2
o2	#*
v1304	#x[1305]
v1305	#x[1306]
o5	#^
v1305	#x[1306]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1305	#x[1306]
n2
o2	#*
v1305	#x[1306]
v1306	#x[1307]
o5	#^
v1306	#x[1307]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1306	#x[1307]
n2
o2	#*
v1306	#x[1307]
v1307	#x[1308]
o5	#^
v1307	#x[1308]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1307	#x[1308]
n2
o2	#*
v1307	#x[1308]
v1308	#x[1309]
o5	#^
v1308	#x[1309]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1308	#x[1309]
n2
o2	#*
v1308	#x[1309]
v1309	#x[1310]
o5	#^
v1309	#x[1310]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1309	#x[1310]
n2
o2	#*
v1309	#x[1310]
v1310	#x[1311]
o5	#^
v1310	#x[1311]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1310	#x[1311]
n2
o2	#*
v1310	#x[1311]
v1311	#x[1312]
o5	#^
v1311	#x[1312]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1311	#x[1312]
n2
o2	#*
v1311	#x[1312]
v1312	#x[1313]
o5	#^
v1312	#x[1313]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1312	#x[1313]
n2
o2	#*
v1312	#x[1313]
v1313	#x[1314]
o5	#^
v1313	#x[1314]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1313	#x[1314]
n2
o2	#*
v1313	#x[1314]
v1314	#x[1315]
o5	#^
v1314	#x[1315]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1314	#x[1315]
n2
o2	#*
v1314	#x[1315]
v1315	#x[1316]
o5	#^
v1315	#x[1316]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1315	#x[1316]
n2
o2	#*
v1315	#x[1316]
v1316	#x[1317]
o5	#^
v1316	#x[1317]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1316	#x[1317]
n2
o2	#*
v1316	#x[1317]
v1317	#x[1318]
o5	#^
v1317	#x[1318]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1317	#x[1318]
n2
o2	#*
v1317	#x[1318]
v1318	#x[1319]
o5	#^
v1318	#x[1319]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1318	#x[1319]
n2
o2	#*
v1318	#x[1319]
v1319	#x[1320]
o5	#^
v1319	#x[1320]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1319	#x[1320]
n2
o2	#*
v1319	#x[1320]
v1320	#x[1321]
o5	#^
v1320	#x[1321]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1320	#x[1321]
n2
o2	#*
v1320	#x[1321]
v1321	#x[1322]
o5	#^
v1321	#x[1322]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1321	#x[1322]
n2
o2	#*
v1321	#x[1322]
v1322	#x[1323]
o5	#^
v1322	#x[1323]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1322	#x[1323]
n2
o2	#*
v1322	#x[1323]
v1323	#x[1324]
o5	#^
v1323	#x[1324]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1323	#x[1324]
n2
o2	#*
v1323	#x[1324]
v1324	#x[1325]
o5	#^
v1324	#x[1325]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1324	#x[1325]
n2
o2	#*
v1324	#x[1325]
v1325	#x[1326]
o5	#^
v1325	#x[1326]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1325	#x[1326]
n2
o2	#*
v1325	#x[1326]
v1326	#x[1327]
o5	#^
v1326	#x[1327]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1326	#x[1327]
n2
o2	#*
v1326	#x[1327]
v1327	#x[1328]
o5	#^
v1327	#x[1328]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1327	#x[1328]
n2
o2	#*
v1327	#x[1328]
v1328	#x[1329]
o5	#^
v1328	#x[1329]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1328	#x[1329]
n2
o2	#*
v1328	#x[1329]
v1329	#x[1330]
o5	#^
v1329	#x[1330]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1329	#x[1330]
n2
o2	#*
v1329	#x[1330]
v1330	#x[1331]
o5	#^
v1330	#x[1331]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1330	#x[1331]
n2
o2	#*
v1330	#x[1331]
v1331	#x[1332]
o5	#^
v1331	#x[1332]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1331	#x[1332]
n2
o2	#*
v1331	#x[1332]
v1332	#x[1333]
o5	#^
v1332	#x[1333]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1332	#x[1333]
n2
o2	#*
v1332	#x[1333]
v1333	#x[1334]
o5	#^
v1333	#x[1334]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1333	#x[1334]
n2
o2	#*
v1333	#x[1334]
v1334	#x[1335]
o5	#^
v1334	#x[1335]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1334	#x[1335]
n2
o2	#*
v1334	#x[1335]
v1335	#x[1336]
o5	#^
v1335	#x[1336]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1335	#x[1336]
n2
o2	#*
v1335	#x[1336]
v1336	#x[1337]
o5	#^
v1336	#x[1337]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1336	#x[1337]
n2
o2	#*
v1336	#x[1337]
v1337	#x[1338]
o5	#^
v1337	#x[1338]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1337	#x[1338]
n2
o2	#*
v1337	#x[1338]
v1338	#x[1339]
o5	#^
v1338	#x[1339]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1338	#x[1339]
n2
o2	#*
v1338	#x[1339]
v1339	#x[1340]
o5	#^
v1339	#x[1340]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1339	#x[1340]
n2
o2	#*
v1339	#x[1340]
v1340	#x[1341]
o5	#^
v1340	#x[1341]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1340	#x[1341]
n2
o2	#*
v1340	#x[1341]
v1341	#x[1342]
o5	#^
v1341	#x[1342]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1341	#x[1342]
n2
o2	#*
v1341	#x[1342]
v1342	#x[1343]
o5	#^
v1342	#x[1343]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1342	#x[1343]
n2
o2	#*
v1342	#x[1343]
v1343	#x[1344]
o5	#^
v1343	#x[1344]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1343	#x[1344]
n2
o2	#*
v1343	#x[1344]
v1344	#x[1345]
o5	#^
v1344	#x[1345]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1344	#x[1345]
n2
o2	#*
v1344	#x[1345]
v1345	#x[1346]
o5	#^
v1345	#x[1346]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1345	#x[1346]
n2
o2	#*
v1345	#x[1346]
v1346	#x[1347]
o5	#^
v1346	#x[1347]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1346	#x[1347]
n2
o2	#*
v1346	#x[1347]
v1347	#x[1348]
o5	#^
v1347	#x[1348]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1347	#x[1348]
n2
o2	#*
v1347	#x[1348]
v1348	#x[1349]
o5	#^
v1348	#x[1349]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1348	#x[1349]
n2
o2	#*
v1348	#x[1349]
v1349	#x[1350]
o5	#^
v1349	#x[1350]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1349	#x[1350]
n2
o2	#*
v1349	#x[1350]
v1350	#x[1351]
o5	#^
v1350	#x[1351]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1350	#x[1351]
n2
o2	#*
v1350	#x[1351]
v1351	#x[1352]
o5	#^
v1351	#x[1352]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1351	#x[1352]
n2
o2	#*
v1351	#x[1352]
v1352	#x[1353]
o5	#^
v1352	#x[1353]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1352	#x[1353]
n2
o2	#*
v1352	#x[1353]
v1353	#x[1354]
o5	#^
v1353	#x[1354]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1353	#x[1354]
n2
o2	#*
v1353	#x[1354]
v1354	#x[1355]
o5	#^
v1354	#x[1355]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1354	#x[1355]
n2
o2	#*
v1354	#x[1355]
v1355	#x[1356]
o5	#^
v1355	#x[1356]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1355	#x[1356]
n2
o2	#*
v1355	#x[1356]
v1356	#x[1357]
o5	#^
v1356	#x[1357]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1356	#x[1357]
n2
o2	#*
v1356	#x[1357]
v1357	#x[1358]
o5	#^
v1357	#x[1358]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1357	#x[1358]
n2
o2	#*
v1357	#x[1358]
v1358	#x[1359]
o5	#^
v1358	#x[1359]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1358	#x[1359]
n2
o2	#*
v1358	#x[1359]
v1359	#x[1360]
o5	#^
v1359	#x[1360]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1359	#x[1360]
n2
o2	#*
v1359	#x[1360]
v1360	#x[1361]
o5	#^
v1360	#x[1361]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1360	#x[1361]
n2
o2	#*
v1360	#x[1361]
v1361	#x[1362]
o5	#^
v1361	#x[1362]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1361	#x[1362]
n2
o2	#*
v1361	#x[1362]
v1362	#x[1363]
o5	#^
v1362	#x[1363]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1362	#x[1363]
n2
o2	#*
v1362	#x[1363]
v1363	#x[1364]
o5	#^
v1363	#x[1364]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1363	#x[1364]
n2
o2	#*
v1363	#x[1364]
v1364	#x[1365]
o5	#^
v1364	#x[1365]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1364	#x[1365]
n2
o2	#*
v1364	#x[1365]
v1365	#x[1366]
o5	#^
v1365	#x[1366]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1365	#x[1366]
n2
o2	#*
v1365	#x[1366]
v1366	#x[1367]
o5	#^
v1366	#x[1367]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1366	#x[1367]
n2
o2	#*
v1366	#x[1367]
v1367	#x[1368]
o5	#^
v1367	#x[1368]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1367	#x[1368]
n2
o2	#*
v1367	#x[1368]
v1368	#x[1369]
o5	#^
v1368	#x[1369]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1368	#x[1369]
n2
o2	#*
v1368	#x[1369]
v1369	#x[1370]
o5	#^
v1369	#x[1370]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1369	#x[1370]
n2
o2	#*
v1369	#x[1370]
v1370	#x[1371]
o5	#^
v1370	#x[1371]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1370	#x[1371]
n2
o2	#*
v1370	#x[1371]
v1371	#x[1372]
o5	#^
v1371	#x[1372]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1371	#x[1372]
n2
o2	#*
v1371	#x[1372]
v1372	#x[1373]
o5	#^
v1372	#x[1373]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1372	#x[1373]
n2
o2	#*
v1372	#x[1373]
v1373	#x[1374]
o5	#^
v1373	#x[1374]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1373	#x[1374]
n2
o2	#*
v1373	#x[1374]
v1374	#x[1375]
o5	#^
v1374	#x[1375]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1374	#x[1375]
n2
o2	#*
v1374	#x[1375]
v1375	#x[1376]
o5	#^
v1375	#x[1376]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1375	#x[1376]
n2
o2	#*
v1375	#x[1376]
v1376	#x[1377]
o5	#^
v1376	#x[1377]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1376	#x[1377]
n2
o2	#*
v1376	#x[1377]
v1377	#x[1378]
o5	#^
v1377	#x[1378]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1377	#x[1378]
n2
o2	#*
v1377	#x[1378]
v1378	#x[1379]
o5	#^
v1378	#x[1379]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1378	#x[1379]
n2
o2	#*
v1378	#x[1379]
v1379	#x[1380]
o5	#^
v1379	#x[1380]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1379	#x[1380]
n2
o2	#*
v1379	#x[1380]
v1380	#x[1381]
o5	#^
v1380	#x[1381]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1380	#x[1381]
n2
o2	#*
v1380	#x[1381]
v1381	#x[1382]
o5	#^
v1381	#x[1382]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1381	#x[1382]
n2
o2	#*
v1381	#x[1382]
v1382	#x[1383]
o5	#^
v1382	#x[1383]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1382	#x[1383]
n2
o2	#*
v1382	#x[1383]
v1383	#x[1384]
o5	#^
v1383	#x[1384]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1383	#x[1384]
n2
o2	#*
v1383	#x[1384]
v1384	#x[1385]
o5	#^
v1384	#x[1385]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1384	#x[1385]
n2
o2	#*
v1384	#x[1385]
v1385	#x[1386]
o5	#^
v1385	#x[1386]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1385	#x[1386]
n2
o2	#*
v1385	#x[1386]
v1386	#x[1387]
o5	#^
v1386	#x[1387]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1386	#x[1387]
n2
o2	#*
v1386	#x[1387]
v1387	#x[1388]
o5	#^
v1387	#x[1388]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1387	#x[1388]
n2
o2	#*
v1387	#x[1388]
v1388	#x[1389]
o5	#^
v1388	#x[1389]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1388	#x[1389]
n2
o2	#*
v1388	#x[1389]
v1389	#x[1390]
o5	#^
v1389	#x[1390]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1389	#x[1390]
n2
o2	#*
v1389	#x[1390]
v1390	#x[1391]
o5	#^
v1390	#x[1391]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1390	#x[1391]
n2
o2	#*
v1390	#x[1391]
v1391	#x[1392]
o5	#^
v1391	#x[1392]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1391	#x[1392]
n2
o2	#*
v1391	#x[1392]
v1392	#x[1393]
o5	#^
v1392	#x[1393]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1392	#x[1393]
n2
o2	#*
v1392	#x[1393]
v1393	#x[1394]
o5	#^
v1393	#x[1394]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1393	#x[1394]
n2
o2	#*
v1393	#x[1394]
v1394	#x[1395]
o5	#^
v1394	#x[1395]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1394	#x[1395]
n2
o2	#*
v1394	#x[1395]
v1395	#x[1396]
o5	#^
v1395	#x[1396]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1395	#x[1396]
n2
o2	#*
v1395	#x[1396]
v1396	#x[1397]
o5	#^
v1396	#x[1397]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1396	#x[1397]
n2
o2	#*
v1396	#x[1397]
v1397	#x[1398]
o5	#^
v1397	#x[1398]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1397	#x[1398]
n2
o2	#*
v1397	#x[1398]
v1398	#x[1399]
o5	#^
v1398	#x[1399]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1398	#x[1399]
n2
o2	#*
v1398	#x[1399]
v1399	#x[1400]
o5	#^
v1399	#x[1400]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1399	#x[1400]
n2
o2	#*
v1399	#x[1400]
v1400	#x[1401]
o5	#^
v1400	#x[1401]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1400	#x[1401]
n2
o2	#*
v1400	#x[1401]
v1401	#x[1402]
o5	#^
v1401	#x[1402]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1401	#x[1402]
n2
o2	#*
v1401	#x[1402]
v1402	#x[1403]
o5	#^
v1402	#x[1403]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1402	#x[1403]
n2
o2	#*
v1402	#x[1403]
v1403	#x[1404]
o5	#^
v1403	#x[1404]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1403	#x[1404]
n2
o2	#*
v1403	#x[1404]
v1404	#x[1405]
o5	#^
v1404	#x[1405]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1404	#x[1405]
n2
o2	#*
v1404	#x[1405]
v1405	#x[1406]
o5	#^
v1405	#x[1406]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1405	#x[1406]
n2
o2	#*
v1405	#x[1406]
v1406	#x[1407]
o5	#^
v1406	#x[1407]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1406	#x[1407]
n2
o2	#*
v1406	#x[1407]
v1407	#x[1408]
o5	#^
v1407	#x[1408]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1407	#x[1408]
n2
o2	#*
v1407	#x[1408]
v1408	#x[1409]
o5	#^
v1408	#x[1409]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1408	#x[1409]
n2
o2	#*
v1408	#x[1409]
v1409	#x[1410]
o5	#^
v1409	#x[1410]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1409	#x[1410]
n2
o2	#*
v1409	#x[1410]
v1410	#x[1411]
o5	#^
v1410	#x[1411]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1410	#x[1411]
n2
o2	#*
v1410	#x[1411]
v1411	#x[1412]
o5	#^
v1411	#x[1412]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1411	#x[1412]
n2
o2	#*
v1411	#x[1412]
v1412	#x[1413]
o5	#^
v1412	#x[1413]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1412	#x[1413]
n2
o2	#*
v1412	#x[1413]
v1413	#x[1414]
o5	#^
v1413	#x[1414]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1413	#x[1414]
n2
o2	#*
v1413	#x[1414]
v1414	#x[1415]
o5	#^
v1414	#x[1415]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1414	#x[1415]
n2
o2	#*
v1414	#x[1415]
v1415	#x[1416]
o5	#^
v1415	#x[1416]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1415	#x[1416]
n2
o2	#*
v1415	#x[1416]
v1416	#x[1417]
o5	#^
v1416	#x[1417]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1416	#x[1417]
n2
o2	#*
v1416	#x[1417]
v1417	#x[1418]
o5	#^
v1417	#x[1418]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1417	#x[1418]
n2
o2	#*
v1417	#x[1418]
v1418	#x[1419]
o5	#^
v1418	#x[1419]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1418	#x[1419]
n2
o2	#*
v1418	#x[1419]
v1419	#x[1420]
o5	#^
v1419	#x[1420]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1419	#x[1420]
n2
o2	#*
v1419	#x[1420]
v1420	#x[1421]
o5	#^
v1420	#x[1421]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1420	#x[1421]
n2
o2	#*
v1420	#x[1421]
v1421	#x[1422]
o5	#^
v1421	#x[1422]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1421	#x[1422]
n2
o2	#*
v1421	#x[1422]
v1422	#x[1423]
o5	#^
v1422	#x[1423]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1422	#x[1423]
n2
o2	#*
v1422	#x[1423]
v1423	#x[1424]
o5	#^
v1423	#x[1424]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1423	#x[1424]
n2
o2	#*
v1423	#x[1424]
v1424	#x[1425]
o5	#^
v1424	#x[1425]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1424	#x[1425]
n2
o2	#*
v1424	#x[1425]
v1425	#x[1426]
o5	#^
v1425	#x[1426]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1425	#x[1426]
n2
o2	#*
v1425	#x[1426]
v1426	#x[1427]
o5	#^
v1426	#x[1427]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1426	#x[1427]
n2
o2	#*
v1426	#x[1427]
v1427	#x[1428]
o5	#^
v1427	#x[1428]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1427	#x[1428]
n2
o2	#*
v1427	#x[1428]
v1428	#x[1429]
o5	#^
v1428	#x[1429]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1428	#x[1429]
n2
o2	#*
v1428	#x[1429]
v1429	#x[1430]
o5	#^
v1429	#x[1430]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1429	#x[1430]
n2
o2	#*
v1429	#x[1430]
v1430	#x[1431]
o5	#^
v1430	#x[1431]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1430	#x[1431]
n2
o2	#*
v1430	#x[1431]
v1431	#x[1432]
o5	#^
v1431	#x[1432]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1431	#x[1432]
n2
o2	#*
v1431	#x[1432]
v1432	#x[1433]
o5	#^
v1432	#x[1433]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1432	#x[1433]
n2
o2	#*
v1432	#x[1433]
v1433	#x[1434]
o5	#^
v1433	#x[1434]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1433	#x[1434]
n2
o2	#*
v1433	#x[1434]
v1434	#x[1435]
o5	#^
v1434	#x[1435]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1434	#x[1435]
n2
o2	#*
v1434	#x[1435]
v1435	#x[1436]
o5	#^
v1435	#x[1436]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1435	#x[1436]
n2
o2	#*
v1435	#x[1436]
v1436	#x[1437]
o5	#^
v1436	#x[1437]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1436	#x[1437]
n2
o2	#*
v1436	#x[1437]
v1437	#x[1438]
o5	#^
v1437	#x[1438]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1437	#x[1438]
n2
o2	#*
v1437	#x[1438]
v1438	#x[1439]
o5	#^
v1438	#x[1439]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1438	#x[1439]
n2
o2	#*
v1438	#x[1439]
v1439	#x[1440]
o5	#^
v1439	#x[1440]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1439	#x[1440]
n2
o2	#*
v1439	#x[1440]
v1440	#x[1441]
o5	#^
v1440	#x[1441]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1440	#x[1441]
n2
o2	#*
v1440	#x[1441]
v1441	#x[1442]
o5	#^
v1441	#x[1442]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1441	#x[1442]
n2
o2	#*
v1441	#x[1442]
v1442	#x[1443]
o5	#^
v1442	#x[1443]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1442	#x[1443]
n2
o2	#*
v1442	#x[1443]
v1443	#x[1444]
o5	#^
v1443	#x[1444]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1443	#x[1444]
n2
o2	#*
v1443	#x[1444]
v1444	#x[1445]
o5	#^
v1444	#x[1445]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1444	#x[1445]
n2
o2	#*
v1444	#x[1445]
v1445	#x[1446]
o5	#^
v1445	#x[1446]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1445	#x[1446]
n2
o2	#*
v1445	#x[1446]
v1446	#x[1447]
o5	#^
v1446	#x[1447]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1446	#x[1447]
n2
o2	#*
v1446	#x[1447]
v1447	#x[1448]
o5	#^
v1447	#x[1448]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1447	#x[1448]
n2
o2	#*
v1447	#x[1448]
v1448	#x[1449]
o5	#^
v1448	#x[1449]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1448	#x[1449]
n2
o2	#*
v1448	#x[1449]
v1449	#x[1450]
o5	#^
v1449	#x[1450]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1449	#x[1450]
n2
o2	#*
v1449	#x[1450]
v1450	#x[1451]
o5	#^
v1450	#x[1451]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1450	#x[1451]
n2
o2	#*
v1450	#x[1451]
v1451	#x[1452]
o5	#^
v1451	#x[1452]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1451	#x[1452]
n2
o2	#*
v1451	#x[1452]
v1452	#x[1453]
o5	#^
v1452	#x[1453]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1452	#x[1453]
n2
o2	#*
v1452	#x[1453]
v1453	#x[1454]
o5	#^
v1453	#x[1454]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1453	#x[1454]
n2
o2	#*
v1453	#x[1454]
v1454	#x[1455]
o5	#^
v1454	#x[1455]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1454	#x[1455]
n2
o2	#*
v1454	#x[1455]
v1455	#x[1456]
o5	#^
v1455	#x[1456]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1455	#x[1456]
n2
o2	#*
v1455	#x[1456]
v1456	#x[1457]
o5	#^
v1456	#x[1457]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1456	#x[1457]
n2
o2	#*
v1456	#x[1457]
v1457	#x[1458]
o5	#^
v1457	#x[1458]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1457	#x[1458]
n2
o2	#*
v1457	#x[1458]
v1458	#x[1459]
o5	#^
v1458	#x[1459]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1458	#x[1459]
n2
o2	#*
v1458	#x[1459]
v1459	#x[1460]
o5	#^
v1459	#x[1460]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1459	#x[1460]
n2
o2	#*
v1459	#x[1460]
v1460	#x[1461]
o5	#^
v1460	#x[1461]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1460	#x[1461]
n2
o2	#*
v1460	#x[1461]
v1461	#x[1462]
o5	#^
v1461	#x[1462]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1461	#x[1462]
n2
o2	#*
v1461	#x[1462]
v1462	#x[1463]
o5	#^
v1462	#x[1463]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1462	#x[1463]
n2
o2	#*
v1462	#x[1463]
v1463	#x[1464]
o5	#^
v1463	#x[1464]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1463	#x[1464]
n2
o2	#*
v1463	#x[1464]
v1464	#x[1465]
o5	#^
v1464	#x[1465]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1464	#x[1465]
n2
o2	#*
v1464	#x[1465]
v1465	#x[1466]
o5	#^
v1465	#x[1466]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1465	#x[1466]
n2
o2	#*
v1465	#x[1466]
v1466	#x[1467]
o5	#^
v1466	#x[1467]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1466	#x[1467]
n2
o2	#*
v1466	#x[1467]
v1467	#x[1468]
o5	#^
v1467	#x[1468]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1467	#x[1468]
n2
o2	#*
v1467	#x[1468]
v1468	#x[1469]
o5	#^
v1468	#x[1469]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1468	#x[1469]
n2
o2	#*
v1468	#x[1469]
v1469	#x[1470]
o5	#^
v1469	#x[1470]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1469	#x[1470]
n2
o2	#*
v1469	#x[1470]
v1470	#x[1471]
o5	#^
v1470	#x[1471]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1470	#x[1471]
n2
o2	#*
v1470	#x[1471]
v1471	#x[1472]
o5	#^
v1471	#x[1472]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1471	#x[1472]
n2
o2	#*
v1471	#x[1472]
v1472	#x[1473]
o5	#^
v1472	#x[1473]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1472	#x[1473]
n2
o2	#*
v1472	#x[1473]
v1473	#x[1474]
o5	#^
v1473	#x[1474]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1473	#x[1474]
n2
o2	#*
v1473	#x[1474]
v1474	#x[1475]
o5	#^
v1474	#x[1475]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1474	#x[1475]
n2
o2	#*
v1474	#x[1475]
v1475	#x[1476]
o5	#^
v1475	#x[1476]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1475	#x[1476]
n2
o2	#*
v1475	#x[1476]
v1476	#x[1477]
o5	#^
v1476	#x[1477]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1476	#x[1477]
n2
o2	#*
v1476	#x[1477]
v1477	#x[1478]
o5	#^
v1477	#x[1478]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1477	#x[1478]
n2
o2	#*
v1477	#x[1478]
v1478	#x[1479]
o5	#^
v1478	#x[1479]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1478	#x[1479]
n2
o2	#*
v1478	#x[1479]
v1479	#x[1480]
o5	#^
v1479	#x[1480]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1479	#x[1480]
n2
o2	#*
v1479	#x[1480]
v1480	#x[1481]
o5	#^
v1480	#x[1481]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1480	#x[1481]
n2
o2	#*
v1480	#x[1481]
v1481	#x[1482]
o5	#^
v1481	#x[1482]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1481	#x[1482]
n2
o2	#*
v1481	#x[1482]
v1482	#x[1483]
o5	#^
v1482	#x[1483]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1482	#x[1483]
n2
o2	#*
v1482	#x[1483]
v1483	#x[1484]
o5	#^
v1483	#x[1484]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1483	#x[1484]
n2
o2	#*
v1483	#x[1484]
v1484	#x[1485]
o5	#^
v1484	#x[1485]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1484	#x[1485]
n2
o2	#*
v1484	#x[1485]
v1485	#x[1486]
o5	#^
v1485	#x[1486]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1485	#x[1486]
n2
o2	#*
v1485	#x[1486]
v1486	#x[1487]
o5	#^
v1486	#x[1487]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1486	#x[1487]
n2
o2	#*
v1486	#x[1487]
v1487	#x[1488]
o5	#^
v1487	#x[1488]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1487	#x[1488]
n2
o2	#*
v1487	#x[1488]
v1488	#x[1489]
o5	#^
v1488	#x[1489]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1488	#x[1489]
n2
o2	#*
v1488	#x[1489]
v1489	#x[1490]
o5	#^
v1489	#x[1490]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1489	#x[1490]
n2
o2	#*
v1489	#x[1490]
v1490	#x[1491]
o5	#^
v1490	#x[1491]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1490	#x[1491]
n2
o2	#*
v1490	#x[1491]
v1491	#x[1492]
o5	#^
v1491	#x[1492]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1491	#x[1492]
n2
o2	#*
v1491	#x[1492]
v1492	#x[1493]
o5	#^
v1492	#x[1493]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1492	#x[1493]
n2
o2	#*
v1492	#x[1493]
v1493	#x[1494]
o5	#^
v1493	#x[1494]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1493	#x[1494]
n2
o2	#*
v1493	#x[1494]
v1494	#x[1495]
o5	#^
v1494	#x[1495]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1494	#x[1495]
n2
o2	#*
v1494	#x[1495]
v1495	#x[1496]
o5	#^
v1495	#x[1496]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1495	#x[1496]
n2
o2	#*
v1495	#x[1496]
v1496	#x[1497]
o5	#^
v1496	#x[1497]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1496	#x[1497]
n2
o2	#*
v1496	#x[1497]
v1497	#x[1498]
o5	#^
v1497	#x[1498]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1497	#x[1498]
n2
o2	#*
v1497	#x[1498]
v1498	#x[1499]
o5	#^
v1498	#x[1499]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1498	#x[1499]
n2
o2	#*
v1498	#x[1499]
v1499	#x[1500]
o5	#^
v1499	#x[1500]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1499	#x[1500]
n2
o2	#*
v1499	#x[1500]
v1500	#x[1501]
o5	#^
v1500	#x[1501]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1500	#x[1501]
n2
o2	#*
v1500	#x[1501]
v1501	#x[1502]
o5	#^
v1501	#x[1502]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1501	#x[1502]
n2
o2	#*
v1501	#x[1502]
v1502	#x[1503]
o5	#^
v1502	#x[1503]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1502	#x[1503]
n2
o2	#*
v1502	#x[1503]
v1503	#x[1504]
o5	#^
v1503	#x[1504]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1503	#x[1504]
n2
o2	#*
v1503	#x[1504]
v1504	#x[1505]
o5	#^
v1504	#x[1505]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1504	#x[1505]
n2
o2	#*
v1504	#x[1505]
v1505	#x[1506]
o5	#^
v1505	#x[1506]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1505	#x[1506]
n2
o2	#*
v1505	#x[1506]
v1506	#x[1507]
o5	#^
v1506	#x[1507]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1506	#x[1507]
n2
o2	#*
v1506	#x[1507]
v1507	#x[1508]
o5	#^
v1507	#x[1508]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1507	#x[1508]
n2
o2	#*
v1507	#x[1508]
v1508	#x[1509]
o5	#^
v1508	#x[1509]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1508	#x[1509]
n2
o2	#*
v1508	#x[1509]
v1509	#x[1510]
o5	#^
v1509	#x[1510]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1509	#x[1510]
n2
o2	#*
v1509	#x[1510]
v1510	#x[1511]
o5	#^
v1510	#x[1511]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1510	#x[1511]
n2
o2	#*
v1510	#x[1511]
v1511	#x[1512]
o5	#^
v1511	#x[1512]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1511	#x[1512]
n2
o2	#*
v1511	#x[1512]
v1512	#x[1513]
o5	#^
v1512	#x[1513]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1512	#x[1513]
n2
o2	#*
v1512	#x[1513]
v1513	#x[1514]
o5	#^
v1513	#x[1514]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1513	#x[1514]
n2
o2	#*
v1513	#x[1514]
v1514	#x[1515]
o5	#^
v1514	#x[1515]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1514	#x[1515]
n2
o2	#*
v1514	#x[1515]
v1515	#x[1516]
o5	#^
v1515	#x[1516]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1515	#x[1516]
n2
o2	#*
v1515	#x[1516]
v1516	#x[1517]
o5	#^
v1516	#x[1517]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1516	#x[1517]
n2
o2	#*
v1516	#x[1517]
v1517	#x[1518]
o5	#^
v1517	#x[1518]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1517	#x[1518]
n2
o2	#*
v1517	#x[1518]
v1518	#x[1519]
o5	#^
v1518	#x[1519]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1518	#x[1519]
n2
o2	#*
v1518	#x[1519]
v1519	#x[1520]
o5	#^
v1519	#x[1520]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1519	#x[1520]
n2
o2	#*
v1519	#x[1520]
v1520	#x[1521]
o5	#^
v1520	#x[1521]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1520	#x[1521]
n2
o2	#*
v1520	#x[1521]
v1521	#x[1522]
o5	#^
v1521	#x[1522]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1521	#x[1522]
n2
o2	#*
v1521	#x[1522]
v1522	#x[1523]
o5	#^
v1522	#x[1523]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1522	#x[1523]
n2
o2	#*
v1522	#x[1523]
v1523	#x[1524]
o5	#^
v1523	#x[1524]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1523	#x[1524]
n2
o2	#*
v1523	#x[1524]
v1524	#x[1525]
o5	#^
v1524	#x[1525]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1524	#x[1525]
n2
o2	#*
v1524	#x[1525]
v1525	#x[1526]
o5	#^
v1525	#x[1526]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1525	#x[1526]
n2
o2	#*
v1525	#x[1526]
v1526	#x[1527]
o5	#^
v1526	#x[1527]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1526	#x[1527]
n2
o2	#*
v1526	#x[1527]
v1527	#x[1528]
o5	#^
v1527	#x[1528]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1527	#x[1528]
n2
o2	#*
v1527	#x[1528]
v1528	#x[1529]
o5	#^
v1528	#x[1529]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1528	#x[1529]
n2
o2	#*
v1528	#x[1529]
v1529	#x[1530]
o5	#^
v1529	#x[1530]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1529	#x[1530]
n2
o2	#*
v1529	#x[1530]
v1530	#x[1531]
o5	#^
v1530	#x[1531]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1530	#x[1531]
n2
o2	#*
v1530	#x[1531]
v1531	#x[1532]
o5	#^
v1531	#x[1532]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1531	#x[1532]
n2
o2	#*
v1531	#x[1532]
v1532	#x[1533]
o5	#^
v1532	#x[1533]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1532	#x[1533]
n2
o2	#*
v1532	#x[1533]
v1533	#x[1534]
o5	#^
v1533	#x[1534]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1533	#x[1534]
n2
o2	#*
v1533	#x[1534]
v1534	#x[1535]
o5	#^
v1534	#x[1535]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1534	#x[1535]
n2
o2	#*
v1534	#x[1535]
v1535	#x[1536]
o5	#^
v1535	#x[1536]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1535	#x[1536]
n2
o2	#*
v1535	#x[1536]
v1536	#x[1537]
o5	#^
v1536	#x[1537]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1536	#x[1537]
n2
o2	#*
v1536	#x[1537]
v1537	#x[1538]
o5	#^
v1537	#x[1538]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1537	#x[1538]
n2
o2	#*
v1537	#x[1538]
v1538	#x[1539]
o5	#^
v1538	#x[1539]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1538	#x[1539]
n2
o2	#*
v1538	#x[1539]
v1539	#x[1540]
o5	#^
v1539	#x[1540]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1539	#x[1540]
n2
o2	#*
v1539	#x[1540]
v1540	#x[1541]
o5	#^
v1540	#x[1541]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1540	#x[1541]
n2
o2	#*
v1540	#x[1541]
v1541	#x[1542]
o5	#^
v1541	#x[1542]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1541	#x[1542]
n2
o2	#*
v1541	#x[1542]
v1542	#x[1543]
o5	#^
v1542	#x[1543]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1542	#x[1543]
n2
o2	#*
v1542	#x[1543]
v1543	#x[1544]
o5	#^
v1543	#x[1544]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1543	#x[1544]
n2
o2	#*
v1543	#x[1544]
v1544	#x[1545]
o5	#^
v1544	#x[1545]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1544	#x[1545]
n2
o2	#*
v1544	#x[1545]
v1545	#x[1546]
o5	#^
v1545	#x[1546]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1545	#x[1546]
n2
o2	#*
v1545	#x[1546]
v1546	#x[1547]
o5	#^
v1546	#x[1547]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1546	#x[1547]
n2
o2	#*
v1546	#x[1547]
v1547	#x[1548]
o5	#^
v1547	#x[1548]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1547	#x[1548]
n2
o2	#*
v1547	#x[1548]
v1548	#x[1549]
o5	#^
v1548	#x[1549]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1548	#x[1549]
n2
o2	#*
v1548	#x[1549]
v1549	#x[1550]
o5	#^
v1549	#x[1550]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1549	#x[1550]
n2
o2	#*
v1549	#x[1550]
v1550	#x[1551]
o5	#^
v1550	#x[1551]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1550	#x[1551]
n2
o2	#*
v1550	#x[1551]
v1551	#x[1552]
o5	#^
v1551	#x[1552]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1551	#x[1552]
n2
o2	#*
v1551	#x[1552]
v1552	#x[1553]
o5	#^
v1552	#x[1553]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1552	#x[1553]
n2
o2	#*
v1552	#x[1553]
v1553	#x[1554]
o5	#^
v1553	#x[1554]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1553	#x[1554]
n2
o2	#*
v1553	#x[1554]
v1554	#x[1555]
o5	#^
v1554	#x[1555]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1554	#x[1555]
n2
o2	#*
v1554	#x[1555]
v1555	#x[1556]
o5	#^
v1555	#x[1556]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1555	#x[1556]
n2
o2	#*
v1555	#x[1556]
v1556	#x[1557]
o5	#^
v1556	#x[1557]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1556	#x[1557]
n2
o2	#*
v1556	#x[1557]
v1557	#x[1558]
o5	#^
v1557	#x[1558]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1557	#x[1558]
n2
o2	#*
v1557	#x[1558]
v1558	#x[1559]
o5	#^
v1558	#x[1559]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1558	#x[1559]
n2
o2	#*
v1558	#x[1559]
v1559	#x[1560]
o5	#^
v1559	#x[1560]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1559	#x[1560]
n2
o2	#*
v1559	#x[1560]
v1560	#x[1561]
o5	#^
v1560	#x[1561]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1560	#x[1561]
n2
o2	#*
v1560	#x[1561]
v1561	#x[1562]
o5	#^
v1561	#x[1562]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1561	#x[1562]
n2
o2	#*
v1561	#x[1562]
v1562	#x[1563]
o5	#^
v1562	#x[1563]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1562	#x[1563]
n2
o2	#*
v1562	#x[1563]
v1563	#x[1564]
o5	#^
v1563	#x[1564]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1563	#x[1564]
n2
o2	#*
v1563	#x[1564]
v1564	#x[1565]
o5	#^
v1564	#x[1565]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1564	#x[1565]
n2
o2	#*
v1564	#x[1565]
v1565	#x[1566]
o5	#^
v1565	#x[1566]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1565	#x[1566]
n2
o2	#*
v1565	#x[1566]
v1566	#x[1567]
o5	#^
v1566	#x[1567]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1566	#x[1567]
n2
o2	#*
v1566	#x[1567]
v1567	#x[1568]
o5	#^
v1567	#x[1568]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1567	#x[1568]
n2
o2	#*
v1567	#x[1568]
v1568	#x[1569]
o5	#^
v1568	#x[1569]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1568	#x[1569]
n2
o2	#*
v1568	#x[1569]
v1569	#x[1570]
o5	#^
v1569	#x[1570]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1569	#x[1570]
n2
o2	#*
v1569	#x[1570]
v1570	#x[1571]
o5	#^
v1570	#x[1571]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1570	#x[1571]
n2
o2	#*
v1570	#x[1571]
v1571	#x[1572]
o5	#^
v1571	#x[1572]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1571	#x[1572]
n2
o2	#*
v1571	#x[1572]
v1572	#x[1573]
o5	#^
v1572	#x[1573]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1572	#x[1573]
n2
o2	#*
v1572	#x[1573]
v1573	#x[1574]
o5	#^
v1573	#x[1574]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1573	#x[1574]
n2
o2	#*
v1573	#x[1574]
v1574	#x[1575]
o5	#^
v1574	#x[1575]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1574	#x[1575]
n2
o2	#*
v1574	#x[1575]
v1575	#x[1576]
o5	#^
v1575	#x[1576]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1575	#x[1576]
n2
o2	#*
v1575	#x[1576]
v1576	#x[1577]
o5	#^
v1576	#x[1577]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1576	#x[1577]
n2
o2	#*
v1576	#x[1577]
v1577	#x[1578]
o5	#^
v1577	#x[1578]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1577	#x[1578]
n2
o2	#*
v1577	#x[1578]
v1578	#x[1579]
o5	#^
v1578	#x[1579]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1578	#x[1579]
n2
o2	#*
v1578	#x[1579]
v1579	#x[1580]
o5	#^
v1579	#x[1580]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1579	#x[1580]
n2
o2	#*
v1579	#x[1580]
v1580	#x[1581]
o5	#^
v1580	#x[1581]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1580	#x[1581]
n2
o2	#*
v1580	#x[1581]
v1581	#x[1582]
o5	#^
v1581	#x[1582]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1581	#x[1582]
n2
o2	#*
v1581	#x[1582]
v1582	#x[1583]
o5	#^
v1582	#x[1583]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1582	#x[1583]
n2
o2	#*
v1582	#x[1583]
v1583	#x[1584]
o5	#^
v1583	#x[1584]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1583	#x[1584]
n2
o2	#*
v1583	#x[1584]
v1584	#x[1585]
o5	#^
v1584	#x[1585]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1584	#x[1585]
n2
o2	#*
v1584	#x[1585]
v1585	#x[1586]
o5	#^
v1585	#x[1586]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1585	#x[1586]
n2
o2	#*
v1585	#x[1586]
v1586	#x[1587]
o5	#^
v1586	#x[1587]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1586	#x[1587]
n2
o2	#*
v1586	#x[1587]
v1587	#x[1588]
o5	#^
v1587	#x[1588]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1587	#x[1588]
n2
o2	#*
v1587	#x[1588]
v1588	#x[1589]
o5	#^
v1588	#x[1589]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1588	#x[1589]
n2
o2	#*
v1588	#x[1589]
v1589	#x[1590]
o5	#^
v1589	#x[1590]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1589	#x[1590]
n2
o2	#*
v1589	#x[1590]
v1590	#x[1591]
o5	#^
v1590	#x[1591]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1590	#x[1591]
n2
o2	#*
v1590	#x[1591]
v1591	#x[1592]
o5	#^
v1591	#x[1592]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1591	#x[1592]
n2
o2	#*
v1591	#x[1592]
v1592	#x[1593]
o5	#^
v1592	#x[1593]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1592	#x[1593]
n2
o2	#*
v1592	#x[1593]
v1593	#x[1594]
o5	#^
v1593	#x[1594]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1593	#x[1594]
n2
o2	#*
v1593	#x[1594]
v1594	#x[1595]
o5	#^
v1594	#x[1595]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1594	#x[1595]
n2
o2	#*
v1594	#x[1595]
v1595	#x[1596]
o5	#^
v1595	#x[1596]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1595	#x[1596]
n2
o2	#*
v1595	#x[1596]
v1596	#x[1597]
o5	#^
v1596	#x[1597]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1596	#x[1597]
n2
o2	#*
v1596	#x[1597]
v1597	#x[1598]
o5	#^
v1597	#x[1598]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1597	#x[1598]
n2
o2	#*
v1597	#x[1598]
v1598	#x[1599]
o5	#^
v1598	#x[1599]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1598	#x[1599]
n2
o2	#*
v1598	#x[1599]
v1599	#x[1600]
o5	#^
v1599	#x[1600]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1599	#x[1600]
n2
o2	#*
v1599	#x[1600]
v1600	#x[1601]
o5	#^
v1600	#x[1601]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1600	#x[1601]
n2
o2	#*
v1600	#x[1601]
v1601	#x[1602]
o5	#^
v1601	#x[1602]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1601	#x[1602]
n2
o2	#*
v1601	#x[1602]
v1602	#x[1603]
o5	#^
v1602	#x[1603]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1602	#x[1603]
n2
o2	#*
v1602	#x[1603]
v1603	#x[1604]
o5	#^
v1603	#x[1604]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1603	#x[1604]
n2
o2	#*
v1603	#x[1604]
v1604	#x[1605]
o5	#^
v1604	#x[1605]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1604	#x[1605]
n2
o2	#*
v1604	#x[1605]
v1605	#x[1606]
o5	#^
v1605	#x[1606]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1605	#x[1606]
n2
o2	#*
v1605	#x[1606]
v1606	#x[1607]
o5	#^
v1606	#x[1607]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1606	#x[1607]
n2
o2	#*
v1606	#x[1607]
v1607	#x[1608]
o5	#^
v1607	#x[1608]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1607	#x[1608]
n2
o2	#*
v1607	#x[1608]
v1608	#x[1609]
o5	#^
v1608	#x[1609]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1608	#x[1609]
n2
o2	#*
v1608	#x[1609]
v1609	#x[1610]
o5	#^
v1609	#x[1610]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1609	#x[1610]
n2
o2	#*
v1609	#x[1610]
v1610	#x[1611]
o5	#^
v1610	#x[1611]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1610	#x[1611]
n2
o2	#*
v1610	#x[1611]
v1611	#x[1612]
o5	#^
v1611	#x[1612]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1611	#x[1612]
n2
o2	#*
v1611	#x[1612]
v1612	#x[1613]
o5	#^
v1612	#x[1613]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1612	#x[1613]
n2
o2	#*
v1612	#x[1613]
v1613	#x[1614]
o5	#^
v1613	#x[1614]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1613	#x[1614]
n2
o2	#*
v1613	#x[1614]
v1614	#x[1615]
o5	#^
v1614	#x[1615]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1614	#x[1615]
n2
o2	#*
v1614	#x[1615]
v1615	#x[1616]
o5	#^
v1615	#x[1616]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1615	#x[1616]
n2
o2	#*
v1615	#x[1616]
v1616	#x[1617]
o5	#^
v1616	#x[1617]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1616	#x[1617]
n2
o2	#*
v1616	#x[1617]
v1617	#x[1618]
o5	#^
v1617	#x[1618]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1617	#x[1618]
n2
o2	#*
v1617	#x[1618]
v1618	#x[1619]
o5	#^
v1618	#x[1619]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1618	#x[1619]
n2
o2	#*
v1618	#x[1619]
v1619	#x[1620]
o5	#^
v1619	#x[1620]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1619	#x[1620]
n2
o2	#*
v1619	#x[1620]
v1620	#x[1621]
o5	#^
v1620	#x[1621]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1620	#x[1621]
n2
o2	#*
v1620	#x[1621]
v1621	#x[1622]
o5	#^
v1621	#x[1622]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1621	#x[1622]
n2
o2	#*
v1621	#x[1622]
v1622	#x[1623]
o5	#^
v1622	#x[1623]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1622	#x[1623]
n2
o2	#*
v1622	#x[1623]
v1623	#x[1624]
o5	#^
v1623	#x[1624]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1623	#x[1624]
n2
o2	#*
v1623	#x[1624]
v1624	#x[1625]
o5	#^
v1624	#x[1625]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1624	#x[1625]
n2
o2	#*
v1624	#x[1625]
v1625	#x[1626]
o5	#^
v1625	#x[1626]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1625	#x[1626]
n2
o2	#*
v1625	#x[1626]
v1626	#x[1627]
o5	#^
v1626	#x[1627]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1626	#x[1627]
n2
o2	#*
v1626	#x[1627]
v1627	#x[1628]
o5	#^
v1627	#x[1628]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1627	#x[1628]
n2
o2	#*
v1627	#x[1628]
v1628	#x[1629]
o5	#^
v1628	#x[1629]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1628	#x[1629]
n2
o2	#*
v1628	#x[1629]
v1629	#x[1630]
o5	#^
v1629	#x[1630]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1629	#x[1630]
n2
o2	#*
v1629	#x[1630]
v1630	#x[1631]
o5	#^
v1630	#x[1631]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1630	#x[1631]
n2
o2	#*
v1630	#x[1631]
v1631	#x[1632]
o5	#^
v1631	#x[1632]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1631	#x[1632]
n2
o2	#*
v1631	#x[1632]
v1632	#x[1633]
o5	#^
v1632	#x[1633]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1632	#x[1633]
n2
o2	#*
v1632	#x[1633]
v1633	#x[1634]
o5	#^
v1633	#x[1634]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1633	#x[1634]
n2
o2	#*
v1633	#x[1634]
v1634	#x[1635]
o5	#^
v1634	#x[1635]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1634	#x[1635]
n2
o2	#*
v1634	#x[1635]
v1635	#x[1636]
o5	#^
v1635	#x[1636]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1635	#x[1636]
n2
o2	#*
v1635	#x[1636]
v1636	#x[1637]
o5	#^
v1636	#x[1637]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1636	#x[1637]
n2
o2	#*
v1636	#x[1637]
v1637	#x[1638]
o5	#^
v1637	#x[1638]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1637	#x[1638]
n2
o2	#*
v1637	#x[1638]
v1638	#x[1639]
o5	#^
v1638	#x[1639]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1638	#x[1639]
n2
o2	#*
v1638	#x[1639]
v1639	#x[1640]
o5	#^
v1639	#x[1640]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1639	#x[1640]
n2
o2	#*
v1639	#x[1640]
v1640	#x[1641]
o5	#^
v1640	#x[1641]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1640	#x[1641]
n2
o2	#*
v1640	#x[1641]
v1641	#x[1642]
o5	#^
v1641	#x[1642]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1641	#x[1642]
n2
o2	#*
v1641	#x[1642]
v1642	#x[1643]
o5	#^
v1642	#x[1643]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1642	#x[1643]
n2
o2	#*
v1642	#x[1643]
v1643	#x[1644]
o5	#^
v1643	#x[1644]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1643	#x[1644]
n2
o2	#*
v1643	#x[1644]
v1644	#x[1645]
o5	#^
v1644	#x[1645]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1644	#x[1645]
n2
o2	#*
v1644	#x[1645]
v1645	#x[1646]
o5	#^
v1645	#x[1646]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1645	#x[1646]
n2
o2	#*
v1645	#x[1646]
v1646	#x[1647]
o5	#^
v1646	#x[1647]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1646	#x[1647]
n2
o2	#*
v1646	#x[1647]
v1647	#x[1648]
o5	#^
v1647	#x[1648]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1647	#x[1648]
n2
o2	#*
v1647	#x[1648]
v1648	#x[1649]
o5	#^
v1648	#x[1649]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1648	#x[1649]
n2
o2	#*
v1648	#x[1649]
v1649	#x[1650]
o5	#^
v1649	#x[1650]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1649	#x[1650]
n2
o2	#*
v1649	#x[1650]
v1650	#x[1651]
o5	#^
v1650	#x[1651]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1650	#x[1651]
n2
o2	#*
v1650	#x[1651]
v1651	#x[1652]
o5	#^
v1651	#x[1652]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1651	#x[1652]
n2
o2	#*
v1651	#x[1652]
v1652	#x[1653]
o5	#^
v1652	#x[1653]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1652	#x[1653]
n2
o2	#*
v1652	#x[1653]
v1653	#x[1654]
o5	#^
v1653	#x[1654]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1653	#x[1654]
n2
o2	#*
v1653	#x[1654]
v1654	#x[1655]
o5	#^
v1654	#x[1655]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1654	#x[1655]
n2
o2	#*
v1654	#x[1655]
v1655	#x[1656]
o5	#^
v1655	#x[1656]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1655	#x[1656]
n2
o2	#*
v1655	#x[1656]
v1656	#x[1657]
o5	#^
v1656	#x[1657]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1656	#x[1657]
n2
o2	#*
v1656	#x[1657]
v1657	#x[1658]
o5	#^
v1657	#x[1658]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1657	#x[1658]
n2
o2	#*
v1657	#x[1658]
v1658	#x[1659]
o5	#^
v1658	#x[1659]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1658	#x[1659]
n2
o2	#*
v1658	#x[1659]
v1659	#x[1660]
o5	#^
v1659	#x[1660]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1659	#x[1660]
n2
o2	#*
v1659	#x[1660]
v1660	#x[1661]
o5	#^
v1660	#x[1661]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1660	#x[1661]
n2
o2	#*
v1660	#x[1661]
v1661	#x[1662]
o5	#^
v1661	#x[1662]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1661	#x[1662]
n2
o2	#*
v1661	#x[1662]
v1662	#x[1663]
o5	#^
v1662	#x[1663]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1662	#x[1663]
n2
o2	#*
v1662	#x[1663]
v1663	#x[1664]
o5	#^
v1663	#x[1664]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1663	#x[1664]
n2
o2	#*
v1663	#x[1664]
v1664	#x[1665]
o5	#^
v1664	#x[1665]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1664	#x[1665]
n2
o2	#*
v1664	#x[1665]
v1665	#x[1666]
o5	#^
v1665	#x[1666]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1665	#x[1666]
n2
o2	#*
v1665	#x[1666]
v1666	#x[1667]
o5	#^
v1666	#x[1667]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1666	#x[1667]
n2
o2	#*
v1666	#x[1667]
v1667	#x[1668]
o5	#^
v1667	#x[1668]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1667	#x[1668]
n2
o2	#*
v1667	#x[1668]
v1668	#x[1669]
o5	#^
v1668	#x[1669]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1668	#x[1669]
n2
o2	#*
v1668	#x[1669]
v1669	#x[1670]
o5	#^
v1669	#x[1670]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1669	#x[1670]
n2
o2	#*
v1669	#x[1670]
v1670	#x[1671]
o5	#^
v1670	#x[1671]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1670	#x[1671]
n2
o2	#*
v1670	#x[1671]
v1671	#x[1672]
o5	#^
v1671	#x[1672]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1671	#x[1672]
n2
o2	#*
v1671	#x[1672]
v1672	#x[1673]
o5	#^
v1672	#x[1673]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1672	#x[1673]
n2
o2	#*
v1672	#x[1673]
v1673	#x[1674]
o5	#^
v1673	#x[1674]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1673	#x[1674]
n2
o2	#*
v1673	#x[1674]
v1674	#x[1675]
o5	#^
v1674	#x[1675]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1674	#x[1675]
n2
o2	#*
v1674	#x[1675]
v1675	#x[1676]
o5	#^
v1675	#x[1676]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1675	#x[1676]
n2
o2	#*
v1675	#x[1676]
v1676	#x[1677]
o5	#^
v1676	#x[1677]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1676	#x[1677]
n2
o2	#*
v1676	#x[1677]
v1677	#x[1678]
o5	#^
v1677	#x[1678]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1677	#x[1678]
n2
o2	#*
v1677	#x[1678]
v1678	#x[1679]
o5	#^
v1678	#x[1679]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1678	#x[1679]
n2
o2	#*
v1678	#x[1679]
v1679	#x[1680]
o5	#^
v1679	#x[1680]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1679	#x[1680]
n2
o2	#*
v1679	#x[1680]
v1680	#x[1681]
o5	#^
v1680	#x[1681]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1680	#x[1681]
n2
o2	#*
v1680	#x[1681]
v1681	#x[1682]
o5	#^
v1681	#x[1682]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1681	#x[1682]
n2
o2	#*
v1681	#x[1682]
v1682	#x[1683]
o5	#^
v1682	#x[1683]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1682	#x[1683]
n2
o2	#*
v1682	#x[1683]
v1683	#x[1684]
o5	#^
v1683	#x[1684]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1683	#x[1684]
n2
o2	#*
v1683	#x[1684]
v1684	#x[1685]
o5	#^
v1684	#x[1685]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1684	#x[1685]
n2
o2	#*
v1684	#x[1685]
v1685	#x[1686]
o5	#^
v1685	#x[1686]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1685	#x[1686]
n2
o2	#*
v1685	#x[1686]
v1686	#x[1687]
o5	#^
v1686	#x[1687]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1686	#x[1687]
n2
o2	#*
v1686	#x[1687]
v1687	#x[1688]
o5	#^
v1687	#x[1688]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1687	#x[1688]
n2
o2	#*
v1687	#x[1688]
v1688	#x[1689]
o5	#^
v1688	#x[1689]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1688	#x[1689]
n2
o2	#*
v1688	#x[1689]
v1689	#x[1690]
o5	#^
v1689	#x[1690]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1689	#x[1690]
n2
o2	#*
v1689	#x[1690]
v1690	#x[1691]
o5	#^
v1690	#x[1691]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1690	#x[1691]
n2
o2	#*
v1690	#x[1691]
v1691	#x[1692]
o5	#^
v1691	#x[1692]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1691	#x[1692]
n2
o2	#*
v1691	#x[1692]
v1692	#x[1693]
o5	#^
v1692	#x[1693]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1692	#x[1693]
n2
o2	#*
v1692	#x[1693]
v1693	#x[1694]
o5	#^
v1693	#x[1694]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1693	#x[1694]
n2
o2	#*
v1693	#x[1694]
v1694	#x[1695]
o5	#^
v1694	#x[1695]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1694	#x[1695]
n2
o2	#*
v1694	#x[1695]
v1695	#x[1696]
o5	#^
v1695	#x[1696]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1695	#x[1696]
n2
o2	#*
v1695	#x[1696]
v1696	#x[1697]
o5	#^
v1696	#x[1697]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1696	#x[1697]
n2
o2	#*
v1696	#x[1697]
v1697	#x[1698]
o5	#^
v1697	#x[1698]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1697	#x[1698]
n2
o2	#*
v1697	#x[1698]
v1698	#x[1699]
o5	#^
v1698	#x[1699]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1698	#x[1699]
n2
o2	#*
v1698	#x[1699]
v1699	#x[1700]
o5	#^
v1699	#x[1700]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1699	#x[1700]
n2
o2	#*
v1699	#x[1700]
v1700	#x[1701]
o5	#^
v1700	#x[1701]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1700	#x[1701]
n2
o2	#*
v1700	#x[1701]
v1701	#x[1702]
o5	#^
v1701	#x[1702]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1701	#x[1702]
n2
o2	#*
v1701	#x[1702]
v1702	#x[1703]
o5	#^
v1702	#x[1703]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1702	#x[1703]
n2
o2	#*
v1702	#x[1703]
v1703	#x[1704]
o5	#^
v1703	#x[1704]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1703	#x[1704]
n2
o2	#*
v1703	#x[1704]
v1704	#x[1705]
o5	#^
v1704	#x[1705]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1704	#x[1705]
n2
o2	#*
v1704	#x[1705]
v1705	#x[1706]
o5	#^
v1705	#x[1706]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1705	#x[1706]
n2
o2	#*
v1705	#x[1706]
v1706	#x[1707]
o5	#^
v1706	#x[1707]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1706	#x[1707]
n2
o2	#*
v1706	#x[1707]
v1707	#x[1708]
o5	#^
v1707	#x[1708]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1707	#x[1708]
n2
o2	#*
v1707	#x[1708]
v1708	#x[1709]
o5	#^
v1708	#x[1709]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1708	#x[1709]
n2
o2	#*
v1708	#x[1709]
v1709	#x[1710]
o5	#^
v1709	#x[1710]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1709	#x[1710]
n2
o2	#*
v1709	#x[1710]
v1710	#x[1711]
o5	#^
v1710	#x[1711]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1710	#x[1711]
n2
o2	#*
v1710	#x[1711]
v1711	#x[1712]
o5	#^
v1711	#x[1712]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1711	#x[1712]
n2
o2	#*
v1711	#x[1712]
v1712	#x[1713]
o5	#^
v1712	#x[1713]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1712	#x[1713]
n2
o2	#*
v1712	#x[1713]
v1713	#x[1714]
o5	#^
v1713	#x[1714]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1713	#x[1714]
n2
o2	#*
v1713	#x[1714]
v1714	#x[1715]
o5	#^
v1714	#x[1715]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1714	#x[1715]
n2
o2	#*
v1714	#x[1715]
v1715	#x[1716]
o5	#^
v1715	#x[1716]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1715	#x[1716]
n2
o2	#*
v1715	#x[1716]
v1716	#x[1717]
o5	#^
v1716	#x[1717]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1716	#x[1717]
n2
o2	#*
v1716	#x[1717]
v1717	#x[1718]
o5	#^
v1717	#x[1718]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1717	#x[1718]
n2
o2	#*
v1717	#x[1718]
v1718	#x[1719]
o5	#^
v1718	#x[1719]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1718	#x[1719]
n2
o2	#*
v1718	#x[1719]
v1719	#x[1720]
o5	#^
v1719	#x[1720]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1719	#x[1720]
n2
o2	#*
v1719	#x[1720]
v1720	#x[1721]
o5	#^
v1720	#x[1721]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1720	#x[1721]
n2
o2	#*
v1720	#x[1721]
v1721	#x[1722]
o5	#^
v1721	#x[1722]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1721	#x[1722]
n2
o2	#*
v1721	#x[1722]
v1722	#x[1723]
o5	#^
v1722	#x[1723]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1722	#x[1723]
n2
o2	#*
v1722	#x[1723]
v1723	#x[1724]
o5	#^
v1723	#x[1724]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1723	#x[1724]
n2
o2	#*
v1723	#x[1724]
v1724	#x[1725]
o5	#^
v1724	#x[1725]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1724	#x[1725]
n2
o2	#*
v1724	#x[1725]
v1725	#x[1726]
o5	#^
v1725	#x[1726]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1725	#x[1726]
n2
o2	#*
v1725	#x[1726]
v1726	#x[1727]
o5	#^
v1726	#x[1727]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1726	#x[1727]
n2
o2	#*
v1726	#x[1727]
v1727	#x[1728]
o5	#^
v1727	#x[1728]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1727	#x[1728]
n2
o2	#*
v1727	#x[1728]
v1728	#x[1729]
o5	#^
v1728	#x[1729]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1728	#x[1729]
n2
o2	#*
v1728	#x[1729]
v1729	#x[1730]
o5	#^
v1729	#x[1730]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1729	#x[1730]
n2
o2	#*
v1729	#x[1730]
v1730	#x[1731]
o5	#^
v1730	#x[1731]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1730	#x[1731]
n2
o2	#*
v1730	#x[1731]
v1731	#x[1732]
o5	#^
v1731	#x[1732]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1731	#x[1732]
n2
o2	#*
v1731	#x[1732]
v1732	#x[1733]
o5	#^
v1732	#x[1733]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1732	#x[1733]
n2
o2	#*
v1732	#x[1733]
v1733	#x[1734]
o5	#^
v1733	#x[1734]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1733	#x[1734]
n2
o2	#*
v1733	#x[1734]
v1734	#x[1735]
o5	#^
v1734	#x[1735]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1734	#x[1735]
n2
o2	#*
v1734	#x[1735]
v1735	#x[1736]
o5	#^
v1735	#x[1736]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1735	#x[1736]
n2
o2	#*
v1735	#x[1736]
v1736	#x[1737]
o5	#^
v1736	#x[1737]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1736	#x[1737]
n2
o2	#*
v1736	#x[1737]
v1737	#x[1738]
o5	#^
v1737	#x[1738]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1737	#x[1738]
n2
o2	#*
v1737	#x[1738]
v1738	#x[1739]
o5	#^
v1738	#x[1739]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1738	#x[1739]
n2
o2	#*
v1738	#x[1739]
v1739	#x[1740]
o5	#^
v1739	#x[1740]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1739	#x[1740]
n2
o2	#*
v1739	#x[1740]
v1740	#x[1741]
o5	#^
v1740	#x[1741]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1740	#x[1741]
n2
o2	#*
v1740	#x[1741]
v1741	#x[1742]
o5	#^
v1741	#x[1742]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1741	#x[1742]
n2
o2	#*
v1741	#x[1742]
v1742	#x[1743]
o5	#^
v1742	#x[1743]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1742	#x[1743]
n2
o2	#*
v1742	#x[1743]
v1743	#x[1744]
o5	#^
v1743	#x[1744]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1743	#x[1744]
n2
o2	#*
v1743	#x[1744]
v1744	#x[1745]
o5	#^
v1744	#x[1745]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1744	#x[1745]
n2
o2	#*
v1744	#x[1745]
v1745	#x[1746]
o5	#^
v1745	#x[1746]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1745	#x[1746]
n2
o2	#*
v1745	#x[1746]
v1746	#x[1747]
o5	#^
v1746	#x[1747]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1746	#x[1747]
n2
o2	#*
v1746	#x[1747]
v1747	#x[1748]
o5	#^
v1747	#x[1748]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1747	#x[1748]
n2
o2	#*
v1747	#x[1748]
v1748	#x[1749]
o5	#^
v1748	#x[1749]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1748	#x[1749]
n2
o2	#*
v1748	#x[1749]
v1749	#x[1750]
o5	#^
v1749	#x[1750]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1749	#x[1750]
n2
o2	#*
v1749	#x[1750]
v1750	#x[1751]
o5	#^
v1750	#x[1751]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1750	#x[1751]
n2
o2	#*
v1750	#x[1751]
v1751	#x[1752]
o5	#^
v1751	#x[1752]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1751	#x[1752]
n2
o2	#*
v1751	#x[1752]
v1752	#x[1753]
o5	#^
v1752	#x[1753]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1752	#x[1753]
n2
o2	#*
v1752	#x[1753]
v1753	#x[1754]
o5	#^
v1753	#x[1754]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1753	#x[1754]
n2
o2	#*
v1753	#x[1754]
v1754	#x[1755]
o5	#^
v1754	#x[1755]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1754	#x[1755]
n2
o2	#*
v1754	#x[1755]
v1755	#x[1756]
o5	#^
v1755	#x[1756]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1755	#x[1756]
n2
o2	#*
v1755	#x[1756]
v1756	#x[1757]
o5	#^
v1756	#x[1757]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1756	#x[1757]
n2
o2	#*
v1756	#x[1757]
v1757	#x[1758]
o5	#^
v1757	#x[1758]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1757	#x[1758]
n2
o2	#*
v1757	#x[1758]
v1758	#x[1759]
o5	#^
v1758	#x[1759]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1758	#x[1759]
n2
o2	#*
v1758	#x[1759]
v1759	#x[1760]
o5	#^
v1759	#x[1760]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1759	#x[1760]
n2
o2	#*
v1759	#x[1760]
v1760	#x[1761]
o5	#^
v1760	#x[1761]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1760	#x[1761]
n2
o2	#*
v1760	#x[1761]
v1761	#x[1762]
o5	#^
v1761	#x[1762]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1761	#x[1762]
n2
o2	#*
v1761	#x[1762]
v1762	#x[1763]
o5	#^
v1762	#x[1763]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1762	#x[1763]
n2
o2	#*
v1762	#x[1763]
v1763	#x[1764]
o5	#^
v1763	#x[1764]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1763	#x[1764]
n2
o2	#*
v1763	#x[1764]
v1764	#x[1765]
o5	#^
v1764	#x[1765]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1764	#x[1765]
n2
o2	#*
v1764	#x[1765]
v1765	#x[1766]
o5	#^
v1765	#x[1766]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1765	#x[1766]
n2
o2	#*
v1765	#x[1766]
v1766	#x[1767]
o5	#^
v1766	#x[1767]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1766	#x[1767]
n2
o2	#*
v1766	#x[1767]
v1767	#x[1768]
o5	#^
v1767	#x[1768]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1767	#x[1768]
n2
o2	#*
v1767	#x[1768]
v1768	#x[1769]
o5	#^
v1768	#x[1769]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1768	#x[1769]
n2
o2	#*
v1768	#x[1769]
v1769	#x[1770]
o5	#^
v1769	#x[1770]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1769	#x[1770]
n2
o2	#*
v1769	#x[1770]
v1770	#x[1771]
o5	#^
v1770	#x[1771]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1770	#x[1771]
n2
o2	#*
v1770	#x[1771]
v1771	#x[1772]
o5	#^
v1771	#x[1772]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1771	#x[1772]
n2
o2	#*
v1771	#x[1772]
v1772	#x[1773]
o5	#^
v1772	#x[1773]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1772	#x[1773]
n2
o2	#*
v1772	#x[1773]
v1773	#x[1774]
o5	#^
v1773	#x[1774]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1773	#x[1774]
n2
o2	#*
v1773	#x[1774]
v1774	#x[1775]
o5	#^
v1774	#x[1775]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1774	#x[1775]
n2
o2	#*
v1774	#x[1775]
v1775	#x[1776]
o5	#^
v1775	#x[1776]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1775	#x[1776]
n2
o2	#*
v1775	#x[1776]
v1776	#x[1777]
o5	#^
v1776	#x[1777]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1776	#x[1777]
n2
o2	#*
v1776	#x[1777]
v1777	#x[1778]
o5	#^
v1777	#x[1778]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1777	#x[1778]
n2
o2	#*
v1777	#x[1778]
v1778	#x[1779]
o5	#^
v1778	#x[1779]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1778	#x[1779]
n2
o2	#*
v1778	#x[1779]
v1779	#x[1780]
o5	#^
v1779	#x[1780]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1779	#x[1780]
n2
o2	#*
v1779	#x[1780]
v1780	#x[1781]
o5	#^
v1780	#x[1781]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1780	#x[1781]
n2
o2	#*
v1780	#x[1781]
v1781	#x[1782]
o5	#^
v1781	#x[1782]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1781	#x[1782]
n2
o2	#*
v1781	#x[1782]
v1782	#x[1783]
o5	#^
v1782	#x[1783]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1782	#x[1783]
n2
o2	#*
v1782	#x[1783]
v1783	#x[1784]
o5	#^
v1783	#x[1784]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1783	#x[1784]
n2
o2	#*
v1783	#x[1784]
v1784	#x[1785]
o5	#^
v1784	#x[1785]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1784	#x[1785]
n2
o2	#*
v1784	#x[1785]
v1785	#x[1786]
o5	#^
v1785	#x[1786]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1785	#x[1786]
n2
o2	#*
v1785	#x[1786]
v1786	#x[1787]
o5	#^
v1786	#x[1787]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1786	#x[1787]
n2
o2	#*
v1786	#x[1787]
v1787	#x[1788]
o5	#^
v1787	#x[1788]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1787	#x[1788]
n2
o2	#*
v1787	#x[1788]
v1788	#x[1789]
o5	#^
v1788	#x[1789]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1788	#x[1789]
n2
o2	#*
v1788	#x[1789]
v1789	#x[1790]
o5	#^
v1789	#x[1790]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1789	#x[1790]
n2
o2	#*
v1789	#x[1790]
v1790	#x[1791]
o5	#^
v1790	#x[1791]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1790	#x[1791]
n2
o2	#*
v1790	#x[1791]
v1791	#x[1792]
o5	#^
v1791	#x[1792]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1791	#x[1792]
n2
o2	#*
v1791	#x[1792]
v1792	#x[1793]
o5	#^
v1792	#x[1793]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1792	#x[1793]
n2
o2	#*
v1792	#x[1793]
v1793	#x[1794]
o5	#^
v1793	#x[1794]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1793	#x[1794]
n2
o2	#*
v1793	#x[1794]
v1794	#x[1795]
o5	#^
v1794	#x[1795]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1794	#x[1795]
n2
o2	#*
v1794	#x[1795]
v1795	#x[1796]
o5	#^
v1795	#x[1796]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1795	#x[1796]
n2
o2	#*
v1795	#x[1796]
v1796	#x[1797]
o5	#^
v1796	#x[1797]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1796	#x[1797]
n2
o2	#*
v1796	#x[1797]
v1797	#x[1798]
o5	#^
v1797	#x[1798]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1797	#x[1798]
n2
o2	#*
v1797	#x[1798]
v1798	#x[1799]
o5	#^
v1798	#x[1799]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1798	#x[1799]
n2
o2	#*
v1798	#x[1799]
v1799	#x[1800]
o5	#^
v1799	#x[1800]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1799	#x[1800]
n2
o2	#*
v1799	#x[1800]
v1800	#x[1801]
o5	#^
v1800	#x[1801]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1800	#x[1801]
n2
o2	#*
v1800	#x[1801]
v1801	#x[1802]
o5	#^
v1801	#x[1802]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1801	#x[1802]
n2
o2	#*
v1801	#x[1802]
v1802	#x[1803]
o5	#^
v1802	#x[1803]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1802	#x[1803]
n2
o2	#*
v1802	#x[1803]
v1803	#x[1804]
o5	#^
v1803	#x[1804]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1803	#x[1804]
n2
o2	#*
v1803	#x[1804]
v1804	#x[1805]
o5	#^
v1804	#x[1805]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1804	#x[1805]
n2
o2	#*
v1804	#x[1805]
v1805	#x[1806]
o5	#^
v1805	#x[1806]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1805	#x[1806]
n2
o2	#*
v1805	#x[1806]
v1806	#x[1807]
o5	#^
v1806	#x[1807]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1806	#x[1807]
n2
o2	#*
v1806	#x[1807]
v1807	#x[1808]
o5	#^
v1807	#x[1808]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1807	#x[1808]
n2
o2	#*
v1807	#x[1808]
v1808	#x[1809]
o5	#^
v1808	#x[1809]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1808	#x[1809]
n2
o2	#*
v1808	#x[1809]
v1809	#x[1810]
o5	#^
v1809	#x[1810]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1809	#x[1810]
n2
o2	#*
v1809	#x[1810]
v1810	#x[1811]
o5	#^
v1810	#x[1811]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1810	#x[1811]
n2
o2	#*
v1810	#x[1811]
v1811	#x[1812]
o5	#^
v1811	#x[1812]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1811	#x[1812]
n2
o2	#*
v1811	#x[1812]
v1812	#x[1813]
o5	#^
v1812	#x[1813]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1812	#x[1813]
n2
o2	#*
v1812	#x[1813]
v1813	#x[1814]
o5	#^
v1813	#x[1814]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1813	#x[1814]
n2
o2	#*
v1813	#x[1814]
v1814	#x[1815]
o5	#^
v1814	#x[1815]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1814	#x[1815]
n2
o2	#*
v1814	#x[1815]
v1815	#x[1816]
o5	#^
v1815	#x[1816]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1815	#x[1816]
n2
o2	#*
v1815	#x[1816]
v1816	#x[1817]
o5	#^
v1816	#x[1817]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1816	#x[1817]
n2
o2	#*
v1816	#x[1817]
v1817	#x[1818]
o5	#^
v1817	#x[1818]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1817	#x[1818]
n2
o2	#*
v1817	#x[1818]
v1818	#x[1819]
o5	#^
v1818	#x[1819]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1818	#x[1819]
n2
o2	#*
v1818	#x[1819]
v1819	#x[1820]
o5	#^
v1819	#x[1820]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1819	#x[1820]
n2
o2	#*
v1819	#x[1820]
v1820	#x[1821]
o5	#^
v1820	#x[1821]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1820	#x[1821]
n2
o2	#*
v1820	#x[1821]
v1821	#x[1822]
o5	#^
v1821	#x[1822]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1821	#x[1822]
n2
o2	#*
v1821	#x[1822]
v1822	#x[1823]
o5	#^
v1822	#x[1823]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1822	#x[1823]
n2
o2	#*
v1822	#x[1823]
v1823	#x[1824]
o5	#^
v1823	#x[1824]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1823	#x[1824]
n2
o2	#*
v1823	#x[1824]
v1824	#x[1825]
o5	#^
v1824	#x[1825]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1824	#x[1825]
n2
o2	#*
v1824	#x[1825]
v1825	#x[1826]
o5	#^
v1825	#x[1826]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1825	#x[1826]
n2
o2	#*
v1825	#x[1826]
v1826	#x[1827]
o5	#^
v1826	#x[1827]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1826	#x[1827]
n2
o2	#*
v1826	#x[1827]
v1827	#x[1828]
o5	#^
v1827	#x[1828]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1827	#x[1828]
n2
o2	#*
v1827	#x[1828]
v1828	#x[1829]
o5	#^
v1828	#x[1829]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1828	#x[1829]
n2
o2	#*
v1828	#x[1829]
v1829	#x[1830]
o5	#^
v1829	#x[1830]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1829	#x[1830]
n2
o2	#*
v1829	#x[1830]
v1830	#x[1831]
o5	#^
v1830	#x[1831]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1830	#x[1831]
n2
o2	#*
v1830	#x[1831]
v1831	#x[1832]
o5	#^
v1831	#x[1832]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1831	#x[1832]
n2
o2	#*
v1831	#x[1832]
v1832	#x[1833]
o5	#^
v1832	#x[1833]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1832	#x[1833]
n2
o2	#*
v1832	#x[1833]
v1833	#x[1834]
o5	#^
v1833	#x[1834]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1833	#x[1834]
n2
o2	#*
v1833	#x[1834]
v1834	#x[1835]
o5	#^
v1834	#x[1835]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1834	#x[1835]
n2
o2	#*
v1834	#x[1835]
v1835	#x[1836]
o5	#^
v1835	#x[1836]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1835	#x[1836]
n2
o2	#*
v1835	#x[1836]
v1836	#x[1837]
o5	#^
v1836	#x[1837]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1836	#x[1837]
n2
o2	#*
v1836	#x[1837]
v1837	#x[1838]
o5	#^
v1837	#x[1838]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1837	#x[1838]
n2
o2	#*
v1837	#x[1838]
v1838	#x[1839]
o5	#^
v1838	#x[1839]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1838	#x[1839]
n2
o2	#*
v1838	#x[1839]
v1839	#x[1840]
o5	#^
v1839	#x[1840]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1839	#x[1840]
n2
o2	#*
v1839	#x[1840]
v1840	#x[1841]
o5	#^
v1840	#x[1841]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1840	#x[1841]
n2
o2	#*
v1840	#x[1841]
v1841	#x[1842]
o5	#^
v1841	#x[1842]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1841	#x[1842]
n2
o2	#*
v1841	#x[1842]
v1842	#x[1843]
o5	#^
v1842	#x[1843]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1842	#x[1843]
n2
o2	#*
v1842	#x[1843]
v1843	#x[1844]
o5	#^
v1843	#x[1844]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1843	#x[1844]
n2
o2	#*
v1843	#x[1844]
v1844	#x[1845]
o5	#^
v1844	#x[1845]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1844	#x[1845]
n2
o2	#*
v1844	#x[1845]
v1845	#x[1846]
o5	#^
v1845	#x[1846]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1845	#x[1846]
n2
o2	#*
v1845	#x[1846]
v1846	#x[1847]
o5	#^
v1846	#x[1847]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1846	#x[1847]
n2
o2	#*
v1846	#x[1847]
v1847	#x[1848]
o5	#^
v1847	#x[1848]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1847	#x[1848]
n2
o2	#*
v1847	#x[1848]
v1848	#x[1849]
o5	#^
v1848	#x[1849]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1848	#x[1849]
n2
o2	#*
v1848	#x[1849]
v1849	#x[1850]
o5	#^
v1849	#x[1850]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1849	#x[1850]
n2
o2	#*
v1849	#x[1850]
v1850	#x[1851]
o5	#^
v1850	#x[1851]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1850	#x[1851]
n2
o2	#*
v1850	#x[1851]
v1851	#x[1852]
o5	#^
v1851	#x[1852]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1851	#x[1852]
n2
o2	#*
v1851	#x[1852]
v1852	#x[1853]
o5	#^
v1852	#x[1853]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1852	#x[1853]
n2
o2	#*
v1852	#x[1853]
v1853	#x[1854]
o5	#^
v1853	#x[1854]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1853	#x[1854]
n2
o2	#*
v1853	#x[1854]
v1854	#x[1855]
o5	#^
v1854	#x[1855]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1854	#x[1855]
n2
o2	#*
v1854	#x[1855]
v1855	#x[1856]
o5	#^
v1855	#x[1856]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1855	#x[1856]
n2
o2	#*
v1855	#x[1856]
v1856	#x[1857]
o5	#^
v1856	#x[1857]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1856	#x[1857]
n2
o2	#*
v1856	#x[1857]
v1857	#x[1858]
o5	#^
v1857	#x[1858]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1857	#x[1858]
n2
o2	#*
v1857	#x[1858]
v1858	#x[1859]
o5	#^
v1858	#x[1859]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1858	#x[1859]
n2
o2	#*
v1858	#x[1859]
v1859	#x[1860]
o5	#^
v1859	#x[1860]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1859	#x[1860]
n2
o2	#*
v1859	#x[1860]
v1860	#x[1861]
o5	#^
v1860	#x[1861]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1860	#x[1861]
n2
o2	#*
v1860	#x[1861]
v1861	#x[1862]
o5	#^
v1861	#x[1862]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1861	#x[1862]
n2
o2	#*
v1861	#x[1862]
v1862	#x[1863]
o5	#^
v1862	#x[1863]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1862	#x[1863]
n2
o2	#*
v1862	#x[1863]
v1863	#x[1864]
o5	#^
v1863	#x[1864]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1863	#x[1864]
n2
o2	#*
v1863	#x[1864]
v1864	#x[1865]
o5	#^
v1864	#x[1865]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1864	#x[1865]
n2
o2	#*
v1864	#x[1865]
v1865	#x[1866]
o5	#^
v1865	#x[1866]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1865	#x[1866]
n2
o2	#*
v1865	#x[1866]
v1866	#x[1867]
o5	#^
v1866	#x[1867]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1866	#x[1867]
n2
o2	#*
v1866	#x[1867]
v1867	#x[1868]
o5	#^
v1867	#x[1868]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1867	#x[1868]
n2
o2	#*
v1867	#x[1868]
v1868	#x[1869]
o5	#^
v1868	#x[1869]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1868	#x[1869]
n2
o2	#*
v1868	#x[1869]
v1869	#x[1870]
o5	#^
v1869	#x[1870]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1869	#x[1870]
n2
o2	#*
v1869	#x[1870]
v1870	#x[1871]
o5	#^
v1870	#x[1871]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1870	#x[1871]
n2
o2	#*
v1870	#x[1871]
v1871	#x[1872]
o5	#^
v1871	#x[1872]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1871	#x[1872]
n2
o2	#*
v1871	#x[1872]
v1872	#x[1873]
o5	#^
v1872	#x[1873]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1872	#x[1873]
n2
o2	#*
v1872	#x[1873]
v1873	#x[1874]
o5	#^
v1873	#x[1874]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1873	#x[1874]
n2
o2	#*
v1873	#x[1874]
v1874	#x[1875]
o5	#^
v1874	#x[1875]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1874	#x[1875]
n2
o2	#*
v1874	#x[1875]
v1875	#x[1876]
o5	#^
v1875	#x[1876]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1875	#x[1876]
n2
o2	#*
v1875	#x[1876]
v1876	#x[1877]
o5	#^
v1876	#x[1877]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1876	#x[1877]
n2
o2	#*
v1876	#x[1877]
v1877	#x[1878]
o5	#^
v1877	#x[1878]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1877	#x[1878]
n2
o2	#*
v1877	#x[1878]
v1878	#x[1879]
o5	#^
v1878	#x[1879]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1878	#x[1879]
n2
o2	#*
v1878	#x[1879]
v1879	#x[1880]
o5	#^
v1879	#x[1880]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1879	#x[1880]
n2
o2	#*
v1879	#x[1880]
v1880	#x[1881]
o5	#^
v1880	#x[1881]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1880	#x[1881]
n2
o2	#*
v1880	#x[1881]
v1881	#x[1882]
o5	#^
v1881	#x[1882]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1881	#x[1882]
n2
o2	#*
v1881	#x[1882]
v1882	#x[1883]
o5	#^
v1882	#x[1883]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1882	#x[1883]
n2
o2	#*
v1882	#x[1883]
v1883	#x[1884]
o5	#^
v1883	#x[1884]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1883	#x[1884]
n2
o2	#*
v1883	#x[1884]
v1884	#x[1885]
o5	#^
v1884	#x[1885]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1884	#x[1885]
n2
o2	#*
v1884	#x[1885]
v1885	#x[1886]
o5	#^
v1885	#x[1886]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1885	#x[1886]
n2
o2	#*
v1885	#x[1886]
v1886	#x[1887]
o5	#^
v1886	#x[1887]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1886	#x[1887]
n2
o2	#*
v1886	#x[1887]
v1887	#x[1888]
o5	#^
v1887	#x[1888]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1887	#x[1888]
n2
o2	#*
v1887	#x[1888]
v1888	#x[1889]
o5	#^
v1888	#x[1889]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1888	#x[1889]
n2
o2	#*
v1888	#x[1889]
v1889	#x[1890]
o5	#^
v1889	#x[1890]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1889	#x[1890]
n2
o2	#*
v1889	#x[1890]
v1890	#x[1891]
o5	#^
v1890	#x[1891]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1890	#x[1891]
n2
o2	#*
v1890	#x[1891]
v1891	#x[1892]
o5	#^
v1891	#x[1892]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1891	#x[1892]
n2
o2	#*
v1891	#x[1892]
v1892	#x[1893]
o5	#^
v1892	#x[1893]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1892	#x[1893]
n2
o2	#*
v1892	#x[1893]
v1893	#x[1894]
o5	#^
v1893	#x[1894]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1893	#x[1894]
n2
o2	#*
v1893	#x[1894]
v1894	#x[1895]
o5	#^
v1894	#x[1895]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1894	#x[1895]
n2
o2	#*
v1894	#x[1895]
v1895	#x[1896]
o5	#^
v1895	#x[1896]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1895	#x[1896]
n2
o2	#*
v1895	#x[1896]
v1896	#x[1897]
o5	#^
v1896	#x[1897]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1896	#x[1897]
n2
o2	#*
v1896	#x[1897]
v1897	#x[1898]
o5	#^
v1897	#x[1898]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1897	#x[1898]
n2
o2	#*
v1897	#x[1898]
v1898	#x[1899]
o5	#^
v1898	#x[1899]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1898	#x[1899]
n2
o2	#*
v1898	#x[1899]
v1899	#x[1900]
o5	#^
v1899	#x[1900]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1899	#x[1900]
n2
o2	#*
v1899	#x[1900]
v1900	#x[1901]
o5	#^
v1900	#x[1901]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1900	#x[1901]
n2
o2	#*
v1900	#x[1901]
v1901	#x[1902]
o5	#^
v1901	#x[1902]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1901	#x[1902]
n2
o2	#*
v1901	#x[1902]
v1902	#x[1903]
o5	#^
v1902	#x[1903]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1902	#x[1903]
n2
o2	#*
v1902	#x[1903]
v1903	#x[1904]
o5	#^
v1903	#x[1904]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1903	#x[1904]
n2
o2	#*
v1903	#x[1904]
v1904	#x[1905]
o5	#^
v1904	#x[1905]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1904	#x[1905]
n2
o2	#*
v1904	#x[1905]
v1905	#x[1906]
o5	#^
v1905	#x[1906]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1905	#x[1906]
n2
o2	#*
v1905	#x[1906]
v1906	#x[1907]
o5	#^
v1906	#x[1907]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1906	#x[1907]
n2
o2	#*
v1906	#x[1907]
v1907	#x[1908]
o5	#^
v1907	#x[1908]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1907	#x[1908]
n2
o2	#*
v1907	#x[1908]
v1908	#x[1909]
o5	#^
v1908	#x[1909]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1908	#x[1909]
n2
o2	#*
v1908	#x[1909]
v1909	#x[1910]
o5	#^
v1909	#x[1910]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1909	#x[1910]
n2
o2	#*
v1909	#x[1910]
v1910	#x[1911]
o5	#^
v1910	#x[1911]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1910	#x[1911]
n2
o2	#*
v1910	#x[1911]
v1911	#x[1912]
o5	#^
v1911	#x[1912]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1911	#x[1912]
n2
o2	#*
v1911	#x[1912]
v1912	#x[1913]
o5	#^
v1912	#x[1913]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1912	#x[1913]
n2
o2	#*
v1912	#x[1913]
v1913	#x[1914]
o5	#^
v1913	#x[1914]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1913	#x[1914]
n2
o2	#*
v1913	#x[1914]
v1914	#x[1915]
o5	#^
v1914	#x[1915]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1914	#x[1915]
n2
o2	#*
v1914	#x[1915]
v1915	#x[1916]
o5	#^
v1915	#x[1916]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1915	#x[1916]
n2
o2	#*
v1915	#x[1916]
v1916	#x[1917]
o5	#^
v1916	#x[1917]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1916	#x[1917]
n2
o2	#*
v1916	#x[1917]
v1917	#x[1918]
o5	#^
v1917	#x[1918]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1917	#x[1918]
n2
o2	#*
v1917	#x[1918]
v1918	#x[1919]
o5	#^
v1918	#x[1919]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1918	#x[1919]
n2
o2	#*
v1918	#x[1919]
v1919	#x[1920]
o5	#^
v1919	#x[1920]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1919	#x[1920]
n2
o2	#*
v1919	#x[1920]
v1920	#x[1921]
o5	#^
v1920	#x[1921]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1920	#x[1921]
n2
o2	#*
v1920	#x[1921]
v1921	#x[1922]
o5	#^
v1921	#x[1922]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1921	#x[1922]
n2
o2	#*
v1921	#x[1922]
v1922	#x[1923]
o5	#^
v1922	#x[1923]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1922	#x[1923]
n2
o2	#*
v1922	#x[1923]
v1923	#x[1924]
o5	#^
v1923	#x[1924]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1923	#x[1924]
n2
o2	#*
v1923	#x[1924]
v1924	#x[1925]
o5	#^
v1924	#x[1925]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1924	#x[1925]
n2
o2	#*
v1924	#x[1925]
v1925	#x[1926]
o5	#^
v1925	#x[1926]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1925	#x[1926]
n2
o2	#*
v1925	#x[1926]
v1926	#x[1927]
o5	#^
v1926	#x[1927]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1926	#x[1927]
n2
o2	#*
v1926	#x[1927]
v1927	#x[1928]
o5	#^
v1927	#x[1928]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1927	#x[1928]
n2
o2	#*
v1927	#x[1928]
v1928	#x[1929]
o5	#^
v1928	#x[1929]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1928	#x[1929]
n2
o2	#*
v1928	#x[1929]
v1929	#x[1930]
o5	#^
v1929	#x[1930]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1929	#x[1930]
n2
o2	#*
v1929	#x[1930]
v1930	#x[1931]
o5	#^
v1930	#x[1931]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1930	#x[1931]
n2
o2	#*
v1930	#x[1931]
v1931	#x[1932]
o5	#^
v1931	#x[1932]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1931	#x[1932]
n2
o2	#*
v1931	#x[1932]
v1932	#x[1933]
o5	#^
v1932	#x[1933]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1932	#x[1933]
n2
o2	#*
v1932	#x[1933]
v1933	#x[1934]
o5	#^
v1933	#x[1934]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1933	#x[1934]
n2
o2	#*
v1933	#x[1934]
v1934	#x[1935]
o5	#^
v1934	#x[1935]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1934	#x[1935]
n2
o2	#*
v1934	#x[1935]
v1935	#x[1936]
o5	#^
v1935	#x[1936]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1935	#x[1936]
n2
o2	#*
v1935	#x[1936]
v1936	#x[1937]
o5	#^
v1936	#x[1937]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1936	#x[1937]
n2
o2	#*
v1936	#x[1937]
v1937	#x[1938]
o5	#^
v1937	#x[1938]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1937	#x[1938]
n2
o2	#*
v1937	#x[1938]
v1938	#x[1939]
o5	#^
v1938	#x[1939]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1938	#x[1939]
n2
o2	#*
v1938	#x[1939]
v1939	#x[1940]
o5	#^
v1939	#x[1940]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1939	#x[1940]
n2
o2	#*
v1939	#x[1940]
v1940	#x[1941]
o5	#^
v1940	#x[1941]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1940	#x[1941]
n2
o2	#*
v1940	#x[1941]
v1941	#x[1942]
o5	#^
v1941	#x[1942]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1941	#x[1942]
n2
o2	#*
v1941	#x[1942]
v1942	#x[1943]
o5	#^
v1942	#x[1943]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1942	#x[1943]
n2
o2	#*
v1942	#x[1943]
v1943	#x[1944]
o5	#^
v1943	#x[1944]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1943	#x[1944]
n2
o2	#*
v1943	#x[1944]
v1944	#x[1945]
o5	#^
v1944	#x[1945]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1944	#x[1945]
n2
o2	#*
v1944	#x[1945]
v1945	#x[1946]
o5	#^
v1945	#x[1946]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1945	#x[1946]
n2
o2	#*
v1945	#x[1946]
v1946	#x[1947]
o5	#^
v1946	#x[1947]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1946	#x[1947]
n2
o2	#*
v1946	#x[1947]
v1947	#x[1948]
o5	#^
v1947	#x[1948]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1947	#x[1948]
n2
o2	#*
v1947	#x[1948]
v1948	#x[1949]
o5	#^
v1948	#x[1949]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1948	#x[1949]
n2
o2	#*
v1948	#x[1949]
v1949	#x[1950]
o5	#^
v1949	#x[1950]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1949	#x[1950]
n2
o2	#*
v1949	#x[1950]
v1950	#x[1951]
o5	#^
v1950	#x[1951]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1950	#x[1951]
n2
o2	#*
v1950	#x[1951]
v1951	#x[1952]
o5	#^
v1951	#x[1952]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1951	#x[1952]
n2
o2	#*
v1951	#x[1952]
v1952	#x[1953]
o5	#^
v1952	#x[1953]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1952	#x[1953]
n2
o2	#*
v1952	#x[1953]
v1953	#x[1954]
o5	#^
v1953	#x[1954]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1953	#x[1954]
n2
o2	#*
v1953	#x[1954]
v1954	#x[1955]
o5	#^
v1954	#x[1955]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1954	#x[1955]
n2
o2	#*
v1954	#x[1955]
v1955	#x[1956]
o5	#^
v1955	#x[1956]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1955	#x[1956]
n2
o2	#*
v1955	#x[1956]
v1956	#x[1957]
o5	#^
v1956	#x[1957]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1956	#x[1957]
n2
o2	#*
v1956	#x[1957]
v1957	#x[1958]
o5	#^
v1957	#x[1958]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1957	#x[1958]
n2
o2	#*
v1957	#x[1958]
v1958	#x[1959]
o5	#^
v1958	#x[1959]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1958	#x[1959]
n2
o2	#*
v1958	#x[1959]
v1959	#x[1960]
o5	#^
v1959	#x[1960]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1959	#x[1960]
n2
o2	#*
v1959	#x[1960]
v1960	#x[1961]
o5	#^
v1960	#x[1961]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1960	#x[1961]
n2
o2	#*
v1960	#x[1961]
v1961	#x[1962]
o5	#^
v1961	#x[1962]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1961	#x[1962]
n2
o2	#*
v1961	#x[1962]
v1962	#x[1963]
o5	#^
v1962	#x[1963]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1962	#x[1963]
n2
o2	#*
v1962	#x[1963]
v1963	#x[1964]
o5	#^
v1963	#x[1964]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1963	#x[1964]
n2
o2	#*
v1963	#x[1964]
v1964	#x[1965]
o5	#^
v1964	#x[1965]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1964	#x[1965]
n2
o2	#*
v1964	#x[1965]
v1965	#x[1966]
o5	#^
v1965	#x[1966]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1965	#x[1966]
n2
o2	#*
v1965	#x[1966]
v1966	#x[1967]
o5	#^
v1966	#x[1967]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1966	#x[1967]
n2
o2	#*
v1966	#x[1967]
v1967	#x[1968]
o5	#^
v1967	#x[1968]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1967	#x[1968]
n2
o2	#*
v1967	#x[1968]
v1968	#x[1969]
o5	#^
v1968	#x[1969]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1968	#x[1969]
n2
o2	#*
v1968	#x[1969]
v1969	#x[1970]
o5	#^
v1969	#x[1970]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1969	#x[1970]
n2
o2	#*
v1969	#x[1970]
v1970	#x[1971]
o5	#^
v1970	#x[1971]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1970	#x[1971]
n2
o2	#*
v1970	#x[1971]
v1971	#x[1972]
o5	#^
v1971	#x[1972]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1971	#x[1972]
n2
o2	#*
v1971	#x[1972]
v1972	#x[1973]
o5	#^
v1972	#x[1973]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1972	#x[1973]
n2
o2	#*
v1972	#x[1973]
v1973	#x[1974]
o5	#^
v1973	#x[1974]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1973	#x[1974]
n2
o2	#*
v1973	#x[1974]
v1974	#x[1975]
o5	#^
v1974	#x[1975]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1974	#x[1975]
n2
o2	#*
v1974	#x[1975]
v1975	#x[1976]
o5	#^
v1975	#x[1976]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1975	#x[1976]
n2
o2	#*
v1975	#x[1976]
v1976	#x[1977]
o5	#^
v1976	#x[1977]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1976	#x[1977]
n2
o2	#*
v1976	#x[1977]
v1977	#x[1978]
o5	#^
v1977	#x[1978]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1977	#x[1978]
n2
o2	#*
v1977	#x[1978]
v1978	#x[1979]
o5	#^
v1978	#x[1979]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1978	#x[1979]
n2
o2	#*
v1978	#x[1979]
v1979	#x[1980]
o5	#^
v1979	#x[1980]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1979	#x[1980]
n2
o2	#*
v1979	#x[1980]
v1980	#x[1981]
o5	#^
v1980	#x[1981]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1980	#x[1981]
n2
o2	#*
v1980	#x[1981]
v1981	#x[1982]
o5	#^
v1981	#x[1982]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1981	#x[1982]
n2
o2	#*
v1981	#x[1982]
v1982	#x[1983]
o5	#^
v1982	#x[1983]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1982	#x[1983]
n2
o2	#*
v1982	#x[1983]
v1983	#x[1984]
o5	#^
v1983	#x[1984]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1983	#x[1984]
n2
o2	#*
v1983	#x[1984]
v1984	#x[1985]
o5	#^
v1984	#x[1985]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1984	#x[1985]
n2
o2	#*
v1984	#x[1985]
v1985	#x[1986]
o5	#^
v1985	#x[1986]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1985	#x[1986]
n2
o2	#*
v1985	#x[1986]
v1986	#x[1987]
o5	#^
v1986	#x[1987]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1986	#x[1987]
n2
o2	#*
v1986	#x[1987]
v1987	#x[1988]
o5	#^
v1987	#x[1988]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1987	#x[1988]
n2
o2	#*
v1987	#x[1988]
v1988	#x[1989]
o5	#^
v1988	#x[1989]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1988	#x[1989]
n2
o2	#*
v1988	#x[1989]
v1989	#x[1990]
o5	#^
v1989	#x[1990]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1989	#x[1990]
n2
o2	#*
v1989	#x[1990]
v1990	#x[1991]
o5	#^
v1990	#x[1991]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1990	#x[1991]
n2
o2	#*
v1990	#x[1991]
v1991	#x[1992]
o5	#^
v1991	#x[1992]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1991	#x[1992]
n2
o2	#*
v1991	#x[1992]
v1992	#x[1993]
o5	#^
v1992	#x[1993]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1992	#x[1993]
n2
o2	#*
v1992	#x[1993]
v1993	#x[1994]
o5	#^
v1993	#x[1994]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1993	#x[1994]
n2
o2	#*
v1993	#x[1994]
v1994	#x[1995]
o5	#^
v1994	#x[1995]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1994	#x[1995]
n2
o2	#*
v1994	#x[1995]
v1995	#x[1996]
o5	#^
v1995	#x[1996]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1995	#x[1996]
n2
o2	#*
v1995	#x[1996]
v1996	#x[1997]
o5	#^
v1996	#x[1997]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1996	#x[1997]
n2
o2	#*
v1996	#x[1997]
v1997	#x[1998]
o5	#^
v1997	#x[1998]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1997	#x[1998]
n2
o2	#*
v1997	#x[1998]
v1998	#x[1999]
o5	#^
v1998	#x[1999]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1998	#x[1999]
n2
o2	#*
v1998	#x[1999]
v1999	#x[2000]
o5	#^
v1999	#x[2000]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v1999	#x[2000]
n2
o2	#*
v1999	#x[2000]
v2000	#x[2001]
o5	#^
v2000	#x[2001]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2000	#x[2001]
n2
o2	#*
v2000	#x[2001]
v2001	#x[2002]
o5	#^
v2001	#x[2002]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2001	#x[2002]
n2
o2	#*
v2001	#x[2002]
v2002	#x[2003]
o5	#^
v2002	#x[2003]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2002	#x[2003]
n2
o2	#*
v2002	#x[2003]
v2003	#x[2004]
o5	#^
v2003	#x[2004]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2003	#x[2004]
n2
o2	#*
v2003	#x[2004]
v2004	#x[2005]
o5	#^
v2004	#x[2005]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2004	#x[2005]
n2
o2	#*
v2004	#x[2005]
v2005	#x[2006]
o5	#^
v2005	#x[2006]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2005	#x[2006]
n2
o2	#*
v2005	#x[2006]
v2006	#x[2007]
o5	#^
v2006	#x[2007]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2006	#x[2007]
n2
o2	#*
v2006	#x[2007]
v2007	#x[2008]
o5	#^
v2007	#x[2008]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2007	#x[2008]
n2
o2	#*
v2007	#x[2008]
v2008	#x[2009]
o5	#^
v2008	#x[2009]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2008	#x[2009]
n2
o2	#*
v2008	#x[2009]
v2009	#x[2010]
o5	#^
v2009	#x[2010]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2009	#x[2010]
n2
o2	#*
v2009	#x[2010]
v2010	#x[2011]
o5	#^
v2010	#x[2011]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2010	#x[2011]
n2
o2	#*
v2010	#x[2011]
v2011	#x[2012]
o5	#^
v2011	#x[2012]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2011	#x[2012]
n2
o2	#*
v2011	#x[2012]
v2012	#x[2013]
o5	#^
v2012	#x[2013]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2012	#x[2013]
n2
o2	#*
v2012	#x[2013]
v2013	#x[2014]
o5	#^
v2013	#x[2014]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2013	#x[2014]
n2
o2	#*
v2013	#x[2014]
v2014	#x[2015]
o5	#^
v2014	#x[2015]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2014	#x[2015]
n2
o2	#*
v2014	#x[2015]
v2015	#x[2016]
o5	#^
v2015	#x[2016]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2015	#x[2016]
n2
o2	#*
v2015	#x[2016]
v2016	#x[2017]
o5	#^
v2016	#x[2017]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2016	#x[2017]
n2
o2	#*
v2016	#x[2017]
v2017	#x[2018]
o5	#^
v2017	#x[2018]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2017	#x[2018]
n2
o2	#*
v2017	#x[2018]
v2018	#x[2019]
o5	#^
v2018	#x[2019]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2018	#x[2019]
n2
o2	#*
v2018	#x[2019]
v2019	#x[2020]
o5	#^
v2019	#x[2020]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2019	#x[2020]
n2
o2	#*
v2019	#x[2020]
v2020	#x[2021]
o5	#^
v2020	#x[2021]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2020	#x[2021]
n2
o2	#*
v2020	#x[2021]
v2021	#x[2022]
o5	#^
v2021	#x[2022]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2021	#x[2022]
n2
o2	#*
v2021	#x[2022]
v2022	#x[2023]
o5	#^
v2022	#x[2023]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2022	#x[2023]
n2
o2	#*
v2022	#x[2023]
v2023	#x[2024]
o5	#^
v2023	#x[2024]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2023	#x[2024]
n2
o2	#*
v2023	#x[2024]
v2024	#x[2025]
o5	#^
v2024	#x[2025]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2024	#x[2025]
n2
o2	#*
v2024	#x[2025]
v2025	#x[2026]
o5	#^
v2025	#x[2026]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2025	#x[2026]
n2
o2	#*
v2025	#x[2026]
v2026	#x[2027]
o5	#^
v2026	#x[2027]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2026	#x[2027]
n2
o2	#*
v2026	#x[2027]
v2027	#x[2028]
o5	#^
v2027	#x[2028]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2027	#x[2028]
n2
o2	#*
v2027	#x[2028]
v2028	#x[2029]
o5	#^
v2028	#x[2029]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2028	#x[2029]
n2
o2	#*
v2028	#x[2029]
v2029	#x[2030]
o5	#^
v2029	#x[2030]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2029	#x[2030]
n2
o2	#*
v2029	#x[2030]
v2030	#x[2031]
o5	#^
v2030	#x[2031]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2030	#x[2031]
n2
o2	#*
v2030	#x[2031]
v2031	#x[2032]
o5	#^
v2031	#x[2032]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2031	#x[2032]
n2
o2	#*
v2031	#x[2032]
v2032	#x[2033]
o5	#^
v2032	#x[2033]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2032	#x[2033]
n2
o2	#*
v2032	#x[2033]
v2033	#x[2034]
o5	#^
v2033	#x[2034]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2033	#x[2034]
n2
o2	#*
v2033	#x[2034]
v2034	#x[2035]
o5	#^
v2034	#x[2035]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2034	#x[2035]
n2
o2	#*
v2034	#x[2035]
v2035	#x[2036]
o5	#^
v2035	#x[2036]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2035	#x[2036]
n2
o2	#*
v2035	#x[2036]
v2036	#x[2037]
o5	#^
v2036	#x[2037]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2036	#x[2037]
n2
o2	#*
v2036	#x[2037]
v2037	#x[2038]
o5	#^
v2037	#x[2038]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2037	#x[2038]
n2
o2	#*
v2037	#x[2038]
v2038	#x[2039]
o5	#^
v2038	#x[2039]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2038	#x[2039]
n2
o2	#*
v2038	#x[2039]
v2039	#x[2040]
o5	#^
v2039	#x[2040]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2039	#x[2040]
n2
o2	#*
v2039	#x[2040]
v2040	#x[2041]
o5	#^
v2040	#x[2041]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2040	#x[2041]
n2
o2	#*
v2040	#x[2041]
v2041	#x[2042]
o5	#^
v2041	#x[2042]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2041	#x[2042]
n2
o2	#*
v2041	#x[2042]
v2042	#x[2043]
o5	#^
v2042	#x[2043]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2042	#x[2043]
n2
o2	#*
v2042	#x[2043]
v2043	#x[2044]
o5	#^
v2043	#x[2044]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2043	#x[2044]
n2
o2	#*
v2043	#x[2044]
v2044	#x[2045]
o5	#^
v2044	#x[2045]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2044	#x[2045]
n2
o2	#*
v2044	#x[2045]
v2045	#x[2046]
o5	#^
v2045	#x[2046]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2045	#x[2046]
n2
o2	#*
v2045	#x[2046]
v2046	#x[2047]
o5	#^
v2046	#x[2047]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2046	#x[2047]
n2
o2	#*
v2046	#x[2047]
v2047	#x[2048]
o5	#^
v2047	#x[2048]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2047	#x[2048]
n2
o2	#*
v2047	#x[2048]
v2048	#x[2049]
o5	#^
v2048	#x[2049]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2048	#x[2049]
n2
o2	#*
v2048	#x[2049]
v2049	#x[2050]
o5	#^
v2049	#x[2050]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2049	#x[2050]
n2
o2	#*
v2049	#x[2050]
v2050	#x[2051]
o5	#^
v2050	#x[2051]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2050	#x[2051]
n2
o2	#*
v2050	#x[2051]
v2051	#x[2052]
o5	#^
v2051	#x[2052]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2051	#x[2052]
n2
o2	#*
v2051	#x[2052]
v2052	#x[2053]
o5	#^
v2052	#x[2053]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2052	#x[2053]
n2
o2	#*
v2052	#x[2053]
v2053	#x[2054]
o5	#^
v2053	#x[2054]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2053	#x[2054]
n2
o2	#*
v2053	#x[2054]
v2054	#x[2055]
o5	#^
v2054	#x[2055]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2054	#x[2055]
n2
o2	#*
v2054	#x[2055]
v2055	#x[2056]
o5	#^
v2055	#x[2056]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2055	#x[2056]
n2
o2	#*
v2055	#x[2056]
v2056	#x[2057]
o5	#^
v2056	#x[2057]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2056	#x[2057]
n2
o2	#*
v2056	#x[2057]
v2057	#x[2058]
o5	#^
v2057	#x[2058]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2057	#x[2058]
n2
o2	#*
v2057	#x[2058]
v2058	#x[2059]
o5	#^
v2058	#x[2059]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2058	#x[2059]
n2
o2	#*
v2058	#x[2059]
v2059	#x[2060]
o5	#^
v2059	#x[2060]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2059	#x[2060]
n2
o2	#*
v2059	#x[2060]
v2060	#x[2061]
o5	#^
v2060	#x[2061]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2060	#x[2061]
n2
o2	#*
v2060	#x[2061]
v2061	#x[2062]
o5	#^
v2061	#x[2062]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2061	#x[2062]
n2
o2	#*
v2061	#x[2062]
v2062	#x[2063]
o5	#^
v2062	#x[2063]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2062	#x[2063]
n2
o2	#*
v2062	#x[2063]
v2063	#x[2064]
o5	#^
v2063	#x[2064]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2063	#x[2064]
n2
o2	#*
v2063	#x[2064]
v2064	#x[2065]
o5	#^
v2064	#x[2065]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2064	#x[2065]
n2
o2	#*
v2064	#x[2065]
v2065	#x[2066]
o5	#^
v2065	#x[2066]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2065	#x[2066]
n2
o2	#*
v2065	#x[2066]
v2066	#x[2067]
o5	#^
v2066	#x[2067]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2066	#x[2067]
n2
o2	#*
v2066	#x[2067]
v2067	#x[2068]
o5	#^
v2067	#x[2068]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2067	#x[2068]
n2
o2	#*
v2067	#x[2068]
v2068	#x[2069]
o5	#^
v2068	#x[2069]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2068	#x[2069]
n2
o2	#*
v2068	#x[2069]
v2069	#x[2070]
o5	#^
v2069	#x[2070]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2069	#x[2070]
n2
o2	#*
v2069	#x[2070]
v2070	#x[2071]
o5	#^
v2070	#x[2071]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2070	#x[2071]
n2
o2	#*
v2070	#x[2071]
v2071	#x[2072]
o5	#^
v2071	#x[2072]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2071	#x[2072]
n2
o2	#*
v2071	#x[2072]
v2072	#x[2073]
o5	#^
v2072	#x[2073]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2072	#x[2073]
n2
o2	#*
v2072	#x[2073]
v2073	#x[2074]
o5	#^
v2073	#x[2074]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2073	#x[2074]
n2
o2	#*
v2073	#x[2074]
v2074	#x[2075]
o5	#^
v2074	#x[2075]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2074	#x[2075]
n2
o2	#*
v2074	#x[2075]
v2075	#x[2076]
o5	#^
v2075	#x[2076]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2075	#x[2076]
n2
o2	#*
v2075	#x[2076]
v2076	#x[2077]
o5	#^
v2076	#x[2077]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2076	#x[2077]
n2
o2	#*
v2076	#x[2077]
v2077	#x[2078]
o5	#^
v2077	#x[2078]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2077	#x[2078]
n2
o2	#*
v2077	#x[2078]
v2078	#x[2079]
o5	#^
v2078	#x[2079]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2078	#x[2079]
n2
o2	#*
v2078	#x[2079]
v2079	#x[2080]
o5	#^
v2079	#x[2080]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2079	#x[2080]
n2
o2	#*
v2079	#x[2080]
v2080	#x[2081]
o5	#^
v2080	#x[2081]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2080	#x[2081]
n2
o2	#*
v2080	#x[2081]
v2081	#x[2082]
o5	#^
v2081	#x[2082]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2081	#x[2082]
n2
o2	#*
v2081	#x[2082]
v2082	#x[2083]
o5	#^
v2082	#x[2083]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2082	#x[2083]
n2
o2	#*
v2082	#x[2083]
v2083	#x[2084]
o5	#^
v2083	#x[2084]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2083	#x[2084]
n2
o2	#*
v2083	#x[2084]
v2084	#x[2085]
o5	#^
v2084	#x[2085]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2084	#x[2085]
n2
o2	#*
v2084	#x[2085]
v2085	#x[2086]
o5	#^
v2085	#x[2086]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2085	#x[2086]
n2
o2	#*
v2085	#x[2086]
v2086	#x[2087]
o5	#^
v2086	#x[2087]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2086	#x[2087]
n2
o2	#*
v2086	#x[2087]
v2087	#x[2088]
o5	#^
v2087	#x[2088]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2087	#x[2088]
n2
o2	#*
v2087	#x[2088]
v2088	#x[2089]
o5	#^
v2088	#x[2089]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2088	#x[2089]
n2
o2	#*
v2088	#x[2089]
v2089	#x[2090]
o5	#^
v2089	#x[2090]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2089	#x[2090]
n2
o2	#*
v2089	#x[2090]
v2090	#x[2091]
o5	#^
v2090	#x[2091]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2090	#x[2091]
n2
o2	#*
v2090	#x[2091]
v2091	#x[2092]
o5	#^
v2091	#x[2092]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2091	#x[2092]
n2
o2	#*
v2091	#x[2092]
v2092	#x[2093]
o5	#^
v2092	#x[2093]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2092	#x[2093]
n2
o2	#*
v2092	#x[2093]
v2093	#x[2094]
o5	#^
v2093	#x[2094]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2093	#x[2094]
n2
o2	#*
v2093	#x[2094]
v2094	#x[2095]
o5	#^
v2094	#x[2095]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2094	#x[2095]
n2
o2	#*
v2094	#x[2095]
v2095	#x[2096]
o5	#^
v2095	#x[2096]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2095	#x[2096]
n2
o2	#*
v2095	#x[2096]
v2096	#x[2097]
o5	#^
v2096	#x[2097]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2096	#x[2097]
n2
o2	#*
v2096	#x[2097]
v2097	#x[2098]
o5	#^
v2097	#x[2098]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2097	#x[2098]
n2
o2	#*
v2097	#x[2098]
v2098	#x[2099]
o5	#^
v2098	#x[2099]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2098	#x[2099]
n2
o2	#*
v2098	#x[2099]
v2099	#x[2100]
o5	#^
v2099	#x[2100]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2099	#x[2100]
n2
o2	#*
v2099	#x[2100]
v2100	#x[2101]
o5	#^
v2100	#x[2101]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2100	#x[2101]
n2
o2	#*
v2100	#x[2101]
v2101	#x[2102]
o5	#^
v2101	#x[2102]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2101	#x[2102]
n2
o2	#*
v2101	#x[2102]
v2102	#x[2103]
o5	#^
v2102	#x[2103]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2102	#x[2103]
n2
o2	#*
v2102	#x[2103]
v2103	#x[2104]
o5	#^
v2103	#x[2104]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2103	#x[2104]
n2
o2	#*
v2103	#x[2104]
v2104	#x[2105]
o5	#^
v2104	#x[2105]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2104	#x[2105]
n2
o2	#*
v2104	#x[2105]
v2105	#x[2106]
o5	#^
v2105	#x[2106]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2105	#x[2106]
n2
o2	#*
v2105	#x[2106]
v2106	#x[2107]
o5	#^
v2106	#x[2107]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2106	#x[2107]
n2
o2	#*
v2106	#x[2107]
v2107	#x[2108]
o5	#^
v2107	#x[2108]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2107	#x[2108]
n2
o2	#*
v2107	#x[2108]
v2108	#x[2109]
o5	#^
v2108	#x[2109]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2108	#x[2109]
n2
o2	#*
v2108	#x[2109]
v2109	#x[2110]
o5	#^
v2109	#x[2110]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2109	#x[2110]
n2
o2	#*
v2109	#x[2110]
v2110	#x[2111]
o5	#^
v2110	#x[2111]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2110	#x[2111]
n2
o2	#*
v2110	#x[2111]
v2111	#x[2112]
o5	#^
v2111	#x[2112]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2111	#x[2112]
n2
o2	#*
v2111	#x[2112]
v2112	#x[2113]
o5	#^
v2112	#x[2113]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2112	#x[2113]
n2
o2	#*
v2112	#x[2113]
v2113	#x[2114]
o5	#^
v2113	#x[2114]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2113	#x[2114]
n2
o2	#*
v2113	#x[2114]
v2114	#x[2115]
o5	#^
v2114	#x[2115]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2114	#x[2115]
n2
o2	#*
v2114	#x[2115]
v2115	#x[2116]
o5	#^
v2115	#x[2116]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2115	#x[2116]
n2
o2	#*
v2115	#x[2116]
v2116	#x[2117]
o5	#^
v2116	#x[2117]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2116	#x[2117]
n2
o2	#*
v2116	#x[2117]
v2117	#x[2118]
o5	#^
v2117	#x[2118]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2117	#x[2118]
n2
o2	#*
v2117	#x[2118]
v2118	#x[2119]
o5	#^
v2118	#x[2119]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2118	#x[2119]
n2
o2	#*
v2118	#x[2119]
v2119	#x[2120]
o5	#^
v2119	#x[2120]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2119	#x[2120]
n2
o2	#*
v2119	#x[2120]
v2120	#x[2121]
o5	#^
v2120	#x[2121]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2120	#x[2121]
n2
o2	#*
v2120	#x[2121]
v2121	#x[2122]
o5	#^
v2121	#x[2122]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2121	#x[2122]
n2
o2	#*
v2121	#x[2122]
v2122	#x[2123]
o5	#^
v2122	#x[2123]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2122	#x[2123]
n2
o2	#*
v2122	#x[2123]
v2123	#x[2124]
o5	#^
v2123	#x[2124]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2123	#x[2124]
n2
o2	#*
v2123	#x[2124]
v2124	#x[2125]
o5	#^
v2124	#x[2125]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2124	#x[2125]
n2
o2	#*
v2124	#x[2125]
v2125	#x[2126]
o5	#^
v2125	#x[2126]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2125	#x[2126]
n2
o2	#*
v2125	#x[2126]
v2126	#x[2127]
o5	#^
v2126	#x[2127]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2126	#x[2127]
n2
o2	#*
v2126	#x[2127]
v2127	#x[2128]
o5	#^
v2127	#x[2128]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2127	#x[2128]
n2
o2	#*
v2127	#x[2128]
v2128	#x[2129]
o5	#^
v2128	#x[2129]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2128	#x[2129]
n2
o2	#*
v2128	#x[2129]
v2129	#x[2130]
o5	#^
v2129	#x[2130]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2129	#x[2130]
n2
o2	#*
v2129	#x[2130]
v2130	#x[2131]
o5	#^
v2130	#x[2131]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2130	#x[2131]
n2
o2	#*
v2130	#x[2131]
v2131	#x[2132]
o5	#^
v2131	#x[2132]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2131	#x[2132]
n2
o2	#*
v2131	#x[2132]
v2132	#x[2133]
o5	#^
v2132	#x[2133]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2132	#x[2133]
n2
o2	#*
v2132	#x[2133]
v2133	#x[2134]
o5	#^
v2133	#x[2134]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2133	#x[2134]
n2
o2	#*
v2133	#x[2134]
v2134	#x[2135]
o5	#^
v2134	#x[2135]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2134	#x[2135]
n2
o2	#*
v2134	#x[2135]
v2135	#x[2136]
o5	#^
v2135	#x[2136]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2135	#x[2136]
n2
o2	#*
v2135	#x[2136]
v2136	#x[2137]
o5	#^
v2136	#x[2137]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2136	#x[2137]
n2
o2	#*
v2136	#x[2137]
v2137	#x[2138]
o5	#^
v2137	#x[2138]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2137	#x[2138]
n2
o2	#*
v2137	#x[2138]
v2138	#x[2139]
o5	#^
v2138	#x[2139]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2138	#x[2139]
n2
o2	#*
v2138	#x[2139]
v2139	#x[2140]
o5	#^
v2139	#x[2140]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2139	#x[2140]
n2
o2	#*
v2139	#x[2140]
v2140	#x[2141]
o5	#^
v2140	#x[2141]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2140	#x[2141]
n2
o2	#*
v2140	#x[2141]
v2141	#x[2142]
o5	#^
v2141	#x[2142]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2141	#x[2142]
n2
o2	#*
v2141	#x[2142]
v2142	#x[2143]
o5	#^
v2142	#x[2143]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2142	#x[2143]
n2
o2	#*
v2142	#x[2143]
v2143	#x[2144]
o5	#^
v2143	#x[2144]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2143	#x[2144]
n2
o2	#*
v2143	#x[2144]
v2144	#x[2145]
o5	#^
v2144	#x[2145]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2144	#x[2145]
n2
o2	#*
v2144	#x[2145]
v2145	#x[2146]
o5	#^
v2145	#x[2146]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2145	#x[2146]
n2
o2	#*
v2145	#x[2146]
v2146	#x[2147]
o5	#^
v2146	#x[2147]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2146	#x[2147]
n2
o2	#*
v2146	#x[2147]
v2147	#x[2148]
o5	#^
v2147	#x[2148]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2147	#x[2148]
n2
o2	#*
v2147	#x[2148]
v2148	#x[2149]
o5	#^
v2148	#x[2149]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2148	#x[2149]
n2
o2	#*
v2148	#x[2149]
v2149	#x[2150]
o5	#^
v2149	#x[2150]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2149	#x[2150]
n2
o2	#*
v2149	#x[2150]
v2150	#x[2151]
o5	#^
v2150	#x[2151]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2150	#x[2151]
n2
o2	#*
v2150	#x[2151]
v2151	#x[2152]
o5	#^
v2151	#x[2152]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2151	#x[2152]
n2
o2	#*
v2151	#x[2152]
v2152	#x[2153]
o5	#^
v2152	#x[2153]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2152	#x[2153]
n2
o2	#*
v2152	#x[2153]
v2153	#x[2154]
o5	#^
v2153	#x[2154]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2153	#x[2154]
n2
o2	#*
v2153	#x[2154]
v2154	#x[2155]
o5	#^
v2154	#x[2155]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2154	#x[2155]
n2
o2	#*
v2154	#x[2155]
v2155	#x[2156]
o5	#^
v2155	#x[2156]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2155	#x[2156]
n2
o2	#*
v2155	#x[2156]
v2156	#x[2157]
o5	#^
v2156	#x[2157]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2156	#x[2157]
n2
o2	#*
v2156	#x[2157]
v2157	#x[2158]
o5	#^
v2157	#x[2158]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2157	#x[2158]
n2
o2	#*
v2157	#x[2158]
v2158	#x[2159]
o5	#^
v2158	#x[2159]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2158	#x[2159]
n2
o2	#*
v2158	#x[2159]
v2159	#x[2160]
o5	#^
v2159	#x[2160]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2159	#x[2160]
n2
o2	#*
v2159	#x[2160]
v2160	#x[2161]
o5	#^
v2160	#x[2161]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2160	#x[2161]
n2
o2	#*
v2160	#x[2161]
v2161	#x[2162]
o5	#^
v2161	#x[2162]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2161	#x[2162]
n2
o2	#*
v2161	#x[2162]
v2162	#x[2163]
o5	#^
v2162	#x[2163]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2162	#x[2163]
n2
o2	#*
v2162	#x[2163]
v2163	#x[2164]
o5	#^
v2163	#x[2164]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2163	#x[2164]
n2
o2	#*
v2163	#x[2164]
v2164	#x[2165]
o5	#^
v2164	#x[2165]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2164	#x[2165]
n2
o2	#*
v2164	#x[2165]
v2165	#x[2166]
o5	#^
v2165	#x[2166]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2165	#x[2166]
n2
o2	#*
v2165	#x[2166]
v2166	#x[2167]
o5	#^
v2166	#x[2167]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2166	#x[2167]
n2
o2	#*
v2166	#x[2167]
v2167	#x[2168]
o5	#^
v2167	#x[2168]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2167	#x[2168]
n2
o2	#*
v2167	#x[2168]
v2168	#x[2169]
o5	#^
v2168	#x[2169]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2168	#x[2169]
n2
o2	#*
v2168	#x[2169]
v2169	#x[2170]
o5	#^
v2169	#x[2170]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2169	#x[2170]
n2
o2	#*
v2169	#x[2170]
v2170	#x[2171]
o5	#^
v2170	#x[2171]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2170	#x[2171]
n2
o2	#*
v2170	#x[2171]
v2171	#x[2172]
o5	#^
v2171	#x[2172]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2171	#x[2172]
n2
o2	#*
v2171	#x[2172]
v2172	#x[2173]
o5	#^
v2172	#x[2173]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2172	#x[2173]
n2
o2	#*
v2172	#x[2173]
v2173	#x[2174]
o5	#^
v2173	#x[2174]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2173	#x[2174]
n2
o2	#*
v2173	#x[2174]
v2174	#x[2175]
o5	#^
v2174	#x[2175]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2174	#x[2175]
n2
o2	#*
v2174	#x[2175]
v2175	#x[2176]
o5	#^
v2175	#x[2176]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2175	#x[2176]
n2
o2	#*
v2175	#x[2176]
v2176	#x[2177]
o5	#^
v2176	#x[2177]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2176	#x[2177]
n2
o2	#*
v2176	#x[2177]
v2177	#x[2178]
o5	#^
v2177	#x[2178]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2177	#x[2178]
n2
o2	#*
v2177	#x[2178]
v2178	#x[2179]
o5	#^
v2178	#x[2179]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2178	#x[2179]
n2
o2	#*
v2178	#x[2179]
v2179	#x[2180]
o5	#^
v2179	#x[2180]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2179	#x[2180]
n2
o2	#*
v2179	#x[2180]
v2180	#x[2181]
o5	#^
v2180	#x[2181]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2180	#x[2181]
n2
o2	#*
v2180	#x[2181]
v2181	#x[2182]
o5	#^
v2181	#x[2182]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2181	#x[2182]
n2
o2	#*
v2181	#x[2182]
v2182	#x[2183]
o5	#^
v2182	#x[2183]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2182	#x[2183]
n2
o2	#*
v2182	#x[2183]
v2183	#x[2184]
o5	#^
v2183	#x[2184]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2183	#x[2184]
n2
o2	#*
v2183	#x[2184]
v2184	#x[2185]
o5	#^
v2184	#x[2185]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2184	#x[2185]
n2
o2	#*
v2184	#x[2185]
v2185	#x[2186]
o5	#^
v2185	#x[2186]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2185	#x[2186]
n2
o2	#*
v2185	#x[2186]
v2186	#x[2187]
o5	#^
v2186	#x[2187]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2186	#x[2187]
n2
o2	#*
v2186	#x[2187]
v2187	#x[2188]
o5	#^
v2187	#x[2188]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2187	#x[2188]
n2
o2	#*
v2187	#x[2188]
v2188	#x[2189]
o5	#^
v2188	#x[2189]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2188	#x[2189]
n2
o2	#*
v2188	#x[2189]
v2189	#x[2190]
o5	#^
v2189	#x[2190]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2189	#x[2190]
n2
o2	#*
v2189	#x[2190]
v2190	#x[2191]
o5	#^
v2190	#x[2191]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2190	#x[2191]
n2
o2	#*
v2190	#x[2191]
v2191	#x[2192]
o5	#^
v2191	#x[2192]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2191	#x[2192]
n2
o2	#*
v2191	#x[2192]
v2192	#x[2193]
o5	#^
v2192	#x[2193]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2192	#x[2193]
n2
o2	#*
v2192	#x[2193]
v2193	#x[2194]
o5	#^
v2193	#x[2194]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2193	#x[2194]
n2
o2	#*
v2193	#x[2194]
v2194	#x[2195]
o5	#^
v2194	#x[2195]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2194	#x[2195]
n2
o2	#*
v2194	#x[2195]
v2195	#x[2196]
o5	#^
v2195	#x[2196]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2195	#x[2196]
n2
o2	#*
v2195	#x[2196]
v2196	#x[2197]
o5	#^
v2196	#x[2197]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2196	#x[2197]
n2
o2	#*
v2196	#x[2197]
v2197	#x[2198]
o5	#^
v2197	#x[2198]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2197	#x[2198]
n2
o2	#*
v2197	#x[2198]
v2198	#x[2199]
o5	#^
v2198	#x[2199]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2198	#x[2199]
n2
o2	#*
v2198	#x[2199]
v2199	#x[2200]
o5	#^
v2199	#x[2200]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2199	#x[2200]
n2
o2	#*
v2199	#x[2200]
v2200	#x[2201]
o5	#^
v2200	#x[2201]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2200	#x[2201]
n2
o2	#*
v2200	#x[2201]
v2201	#x[2202]
o5	#^
v2201	#x[2202]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2201	#x[2202]
n2
o2	#*
v2201	#x[2202]
v2202	#x[2203]
o5	#^
v2202	#x[2203]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2202	#x[2203]
n2
o2	#*
v2202	#x[2203]
v2203	#x[2204]
o5	#^
v2203	#x[2204]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2203	#x[2204]
n2
o2	#*
v2203	#x[2204]
v2204	#x[2205]
o5	#^
v2204	#x[2205]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2204	#x[2205]
n2
o2	#*
v2204	#x[2205]
v2205	#x[2206]
o5	#^
v2205	#x[2206]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2205	#x[2206]
n2
o2	#*
v2205	#x[2206]
v2206	#x[2207]
o5	#^
v2206	#x[2207]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2206	#x[2207]
n2
o2	#*
v2206	#x[2207]
v2207	#x[2208]
o5	#^
v2207	#x[2208]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2207	#x[2208]
n2
o2	#*
v2207	#x[2208]
v2208	#x[2209]
o5	#^
v2208	#x[2209]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2208	#x[2209]
n2
o2	#*
v2208	#x[2209]
v2209	#x[2210]
o5	#^
v2209	#x[2210]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2209	#x[2210]
n2
o2	#*
v2209	#x[2210]
v2210	#x[2211]
o5	#^
v2210	#x[2211]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2210	#x[2211]
n2
o2	#*
v2210	#x[2211]
v2211	#x[2212]
o5	#^
v2211	#x[2212]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2211	#x[2212]
n2
o2	#*
v2211	#x[2212]
v2212	#x[2213]
o5	#^
v2212	#x[2213]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2212	#x[2213]
n2
o2	#*
v2212	#x[2213]
v2213	#x[2214]
o5	#^
v2213	#x[2214]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2213	#x[2214]
n2
o2	#*
v2213	#x[2214]
v2214	#x[2215]
o5	#^
v2214	#x[2215]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2214	#x[2215]
n2
o2	#*
v2214	#x[2215]
v2215	#x[2216]
o5	#^
v2215	#x[2216]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2215	#x[2216]
n2
o2	#*
v2215	#x[2216]
v2216	#x[2217]
o5	#^
v2216	#x[2217]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2216	#x[2217]
n2
o2	#*
v2216	#x[2217]
v2217	#x[2218]
o5	#^
v2217	#x[2218]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2217	#x[2218]
n2
o2	#*
v2217	#x[2218]
v2218	#x[2219]
o5	#^
v2218	#x[2219]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2218	#x[2219]
n2
o2	#*
v2218	#x[2219]
v2219	#x[2220]
o5	#^
v2219	#x[2220]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2219	#x[2220]
n2
o2	#*
v2219	#x[2220]
v2220	#x[2221]
o5	#^
v2220	#x[2221]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2220	#x[2221]
n2
o2	#*
v2220	#x[2221]
v2221	#x[2222]
o5	#^
v2221	#x[2222]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2221	#x[2222]
n2
o2	#*
v2221	#x[2222]
v2222	#x[2223]
o5	#^
v2222	#x[2223]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2222	#x[2223]
n2
o2	#*
v2222	#x[2223]
v2223	#x[2224]
o5	#^
v2223	#x[2224]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2223	#x[2224]
n2
o2	#*
v2223	#x[2224]
v2224	#x[2225]
o5	#^
v2224	#x[2225]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2224	#x[2225]
n2
o2	#*
v2224	#x[2225]
v2225	#x[2226]
o5	#^
v2225	#x[2226]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2225	#x[2226]
n2
o2	#*
v2225	#x[2226]
v2226	#x[2227]
o5	#^
v2226	#x[2227]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2226	#x[2227]
n2
o2	#*
v2226	#x[2227]
v2227	#x[2228]
o5	#^
v2227	#x[2228]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2227	#x[2228]
n2
o2	#*
v2227	#x[2228]
v2228	#x[2229]
o5	#^
v2228	#x[2229]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2228	#x[2229]
n2
o2	#*
v2228	#x[2229]
v2229	#x[2230]
o5	#^
v2229	#x[2230]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2229	#x[2230]
n2
o2	#*
v2229	#x[2230]
v2230	#x[2231]
o5	#^
v2230	#x[2231]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2230	#x[2231]
n2
o2	#*
v2230	#x[2231]
v2231	#x[2232]
o5	#^
v2231	#x[2232]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2231	#x[2232]
n2
o2	#*
v2231	#x[2232]
v2232	#x[2233]
o5	#^
v2232	#x[2233]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2232	#x[2233]
n2
o2	#*
v2232	#x[2233]
v2233	#x[2234]
o5	#^
v2233	#x[2234]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2233	#x[2234]
n2
o2	#*
v2233	#x[2234]
v2234	#x[2235]
o5	#^
v2234	#x[2235]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2234	#x[2235]
n2
o2	#*
v2234	#x[2235]
v2235	#x[2236]
o5	#^
v2235	#x[2236]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2235	#x[2236]
n2
o2	#*
v2235	#x[2236]
v2236	#x[2237]
o5	#^
v2236	#x[2237]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2236	#x[2237]
n2
o2	#*
v2236	#x[2237]
v2237	#x[2238]
o5	#^
v2237	#x[2238]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2237	#x[2238]
n2
o2	#*
v2237	#x[2238]
v2238	#x[2239]
o5	#^
v2238	#x[2239]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2238	#x[2239]
n2
o2	#*
v2238	#x[2239]
v2239	#x[2240]
o5	#^
v2239	#x[2240]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2239	#x[2240]
n2
o2	#*
v2239	#x[2240]
v2240	#x[2241]
o5	#^
v2240	#x[2241]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2240	#x[2241]
n2
o2	#*
v2240	#x[2241]
v2241	#x[2242]
o5	#^
v2241	#x[2242]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2241	#x[2242]
n2
o2	#*
v2241	#x[2242]
v2242	#x[2243]
o5	#^
v2242	#x[2243]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2242	#x[2243]
n2
o2	#*
v2242	#x[2243]
v2243	#x[2244]
o5	#^
v2243	#x[2244]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2243	#x[2244]
n2
o2	#*
v2243	#x[2244]
v2244	#x[2245]
o5	#^
v2244	#x[2245]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2244	#x[2245]
n2
o2	#*
v2244	#x[2245]
v2245	#x[2246]
o5	#^
v2245	#x[2246]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2245	#x[2246]
n2
o2	#*
v2245	#x[2246]
v2246	#x[2247]
o5	#^
v2246	#x[2247]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2246	#x[2247]
n2
o2	#*
v2246	#x[2247]
v2247	#x[2248]
o5	#^
v2247	#x[2248]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2247	#x[2248]
n2
o2	#*
v2247	#x[2248]
v2248	#x[2249]
o5	#^
v2248	#x[2249]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2248	#x[2249]
n2
o2	#*
v2248	#x[2249]
v2249	#x[2250]
o5	#^
v2249	#x[2250]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2249	#x[2250]
n2
o2	#*
v2249	#x[2250]
v2250	#x[2251]
o5	#^
v2250	#x[2251]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2250	#x[2251]
n2
o2	#*
v2250	#x[2251]
v2251	#x[2252]
o5	#^
v2251	#x[2252]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2251	#x[2252]
n2
o2	#*
v2251	#x[2252]
v2252	#x[2253]
o5	#^
v2252	#x[2253]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2252	#x[2253]
n2
o2	#*
v2252	#x[2253]
v2253	#x[2254]
o5	#^
v2253	#x[2254]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2253	#x[2254]
n2
o2	#*
v2253	#x[2254]
v2254	#x[2255]
o5	#^
v2254	#x[2255]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2254	#x[2255]
n2
o2	#*
v2254	#x[2255]
v2255	#x[2256]
o5	#^
v2255	#x[2256]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2255	#x[2256]
n2
o2	#*
v2255	#x[2256]
v2256	#x[2257]
o5	#^
v2256	#x[2257]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2256	#x[2257]
n2
o2	#*
v2256	#x[2257]
v2257	#x[2258]
o5	#^
v2257	#x[2258]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2257	#x[2258]
n2
o2	#*
v2257	#x[2258]
v2258	#x[2259]
o5	#^
v2258	#x[2259]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2258	#x[2259]
n2
o2	#*
v2258	#x[2259]
v2259	#x[2260]
o5	#^
v2259	#x[2260]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2259	#x[2260]
n2
o2	#*
v2259	#x[2260]
v2260	#x[2261]
o5	#^
v2260	#x[2261]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2260	#x[2261]
n2
o2	#*
v2260	#x[2261]
v2261	#x[2262]
o5	#^
v2261	#x[2262]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2261	#x[2262]
n2
o2	#*
v2261	#x[2262]
v2262	#x[2263]
o5	#^
v2262	#x[2263]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2262	#x[2263]
n2
o2	#*
v2262	#x[2263]
v2263	#x[2264]
o5	#^
v2263	#x[2264]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2263	#x[2264]
n2
o2	#*
v2263	#x[2264]
v2264	#x[2265]
o5	#^
v2264	#x[2265]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2264	#x[2265]
n2
o2	#*
v2264	#x[2265]
v2265	#x[2266]
o5	#^
v2265	#x[2266]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2265	#x[2266]
n2
o2	#*
v2265	#x[2266]
v2266	#x[2267]
o5	#^
v2266	#x[2267]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2266	#x[2267]
n2
o2	#*
v2266	#x[2267]
v2267	#x[2268]
o5	#^
v2267	#x[2268]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2267	#x[2268]
n2
o2	#*
v2267	#x[2268]
v2268	#x[2269]
o5	#^
v2268	#x[2269]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2268	#x[2269]
n2
o2	#*
v2268	#x[2269]
v2269	#x[2270]
o5	#^
v2269	#x[2270]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2269	#x[2270]
n2
o2	#*
v2269	#x[2270]
v2270	#x[2271]
o5	#^
v2270	#x[2271]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2270	#x[2271]
n2
o2	#*
v2270	#x[2271]
v2271	#x[2272]
o5	#^
v2271	#x[2272]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2271	#x[2272]
n2
o2	#*
v2271	#x[2272]
v2272	#x[2273]
o5	#^
v2272	#x[2273]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2272	#x[2273]
n2
o2	#*
v2272	#x[2273]
v2273	#x[2274]
o5	#^
v2273	#x[2274]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2273	#x[2274]
n2
o2	#*
v2273	#x[2274]
v2274	#x[2275]
o5	#^
v2274	#x[2275]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2274	#x[2275]
n2
o2	#*
v2274	#x[2275]
v2275	#x[2276]
o5	#^
v2275	#x[2276]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2275	#x[2276]
n2
o2	#*
v2275	#x[2276]
v2276	#x[2277]
o5	#^
v2276	#x[2277]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2276	#x[2277]
n2
o2	#*
v2276	#x[2277]
v2277	#x[2278]
o5	#^
v2277	#x[2278]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2277	#x[2278]
n2
o2	#*
v2277	#x[2278]
v2278	#x[2279]
o5	#^
v2278	#x[2279]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2278	#x[2279]
n2
o2	#*
v2278	#x[2279]
v2279	#x[2280]
o5	#^
v2279	#x[2280]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2279	#x[2280]
n2
o2	#*
v2279	#x[2280]
v2280	#x[2281]
o5	#^
v2280	#x[2281]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2280	#x[2281]
n2
o2	#*
v2280	#x[2281]
v2281	#x[2282]
o5	#^
v2281	#x[2282]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2281	#x[2282]
n2
o2	#*
v2281	#x[2282]
v2282	#x[2283]
o5	#^
v2282	#x[2283]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2282	#x[2283]
n2
o2	#*
v2282	#x[2283]
v2283	#x[2284]
o5	#^
v2283	#x[2284]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2283	#x[2284]
n2
o2	#*
v2283	#x[2284]
v2284	#x[2285]
o5	#^
v2284	#x[2285]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2284	#x[2285]
n2
o2	#*
v2284	#x[2285]
v2285	#x[2286]
o5	#^
v2285	#x[2286]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2285	#x[2286]
n2
o2	#*
v2285	#x[2286]
v2286	#x[2287]
o5	#^
v2286	#x[2287]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2286	#x[2287]
n2
o2	#*
v2286	#x[2287]
v2287	#x[2288]
o5	#^
v2287	#x[2288]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2287	#x[2288]
n2
o2	#*
v2287	#x[2288]
v2288	#x[2289]
o5	#^
v2288	#x[2289]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2288	#x[2289]
n2
o2	#*
v2288	#x[2289]
v2289	#x[2290]
o5	#^
v2289	#x[2290]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2289	#x[2290]
n2
o2	#*
v2289	#x[2290]
v2290	#x[2291]
o5	#^
v2290	#x[2291]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2290	#x[2291]
n2
o2	#*
v2290	#x[2291]
v2291	#x[2292]
o5	#^
v2291	#x[2292]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2291	#x[2292]
n2
o2	#*
v2291	#x[2292]
v2292	#x[2293]
o5	#^
v2292	#x[2293]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2292	#x[2293]
n2
o2	#*
v2292	#x[2293]
v2293	#x[2294]
o5	#^
v2293	#x[2294]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2293	#x[2294]
n2
o2	#*
v2293	#x[2294]
v2294	#x[2295]
o5	#^
v2294	#x[2295]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2294	#x[2295]
n2
o2	#*
v2294	#x[2295]
v2295	#x[2296]
o5	#^
v2295	#x[2296]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2295	#x[2296]
n2
o2	#*
v2295	#x[2296]
v2296	#x[2297]
o5	#^
v2296	#x[2297]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2296	#x[2297]
n2
o2	#*
v2296	#x[2297]
v2297	#x[2298]
o5	#^
v2297	#x[2298]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2297	#x[2298]
n2
o2	#*
v2297	#x[2298]
v2298	#x[2299]
o5	#^
v2298	#x[2299]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2298	#x[2299]
n2
o2	#*
v2298	#x[2299]
v2299	#x[2300]
o5	#^
v2299	#x[2300]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2299	#x[2300]
n2
o2	#*
v2299	#x[2300]
v2300	#x[2301]
o5	#^
v2300	#x[2301]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2300	#x[2301]
n2
o2	#*
v2300	#x[2301]
v2301	#x[2302]
o5	#^
v2301	#x[2302]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2301	#x[2302]
n2
o2	#*
v2301	#x[2302]
v2302	#x[2303]
o5	#^
v2302	#x[2303]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2302	#x[2303]
n2
o2	#*
v2302	#x[2303]
v2303	#x[2304]
o5	#^
v2303	#x[2304]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2303	#x[2304]
n2
o2	#*
v2303	#x[2304]
v2304	#x[2305]
o5	#^
v2304	#x[2305]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2304	#x[2305]
n2
o2	#*
v2304	#x[2305]
v2305	#x[2306]
o5	#^
v2305	#x[2306]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2305	#x[2306]
n2
o2	#*
v2305	#x[2306]
v2306	#x[2307]
o5	#^
v2306	#x[2307]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2306	#x[2307]
n2
o2	#*
v2306	#x[2307]
v2307	#x[2308]
o5	#^
v2307	#x[2308]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2307	#x[2308]
n2
o2	#*
v2307	#x[2308]
v2308	#x[2309]
o5	#^
v2308	#x[2309]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2308	#x[2309]
n2
o2	#*
v2308	#x[2309]
v2309	#x[2310]
o5	#^
v2309	#x[2310]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2309	#x[2310]
n2
o2	#*
v2309	#x[2310]
v2310	#x[2311]
o5	#^
v2310	#x[2311]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2310	#x[2311]
n2
o2	#*
v2310	#x[2311]
v2311	#x[2312]
o5	#^
v2311	#x[2312]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2311	#x[2312]
n2
o2	#*
v2311	#x[2312]
v2312	#x[2313]
o5	#^
v2312	#x[2313]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2312	#x[2313]
n2
o2	#*
v2312	#x[2313]
v2313	#x[2314]
o5	#^
v2313	#x[2314]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2313	#x[2314]
n2
o2	#*
v2313	#x[2314]
v2314	#x[2315]
o5	#^
v2314	#x[2315]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2314	#x[2315]
n2
o2	#*
v2314	#x[2315]
v2315	#x[2316]
o5	#^
v2315	#x[2316]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2315	#x[2316]
n2
o2	#*
v2315	#x[2316]
v2316	#x[2317]
o5	#^
v2316	#x[2317]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2316	#x[2317]
n2
o2	#*
v2316	#x[2317]
v2317	#x[2318]
o5	#^
v2317	#x[2318]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2317	#x[2318]
n2
o2	#*
v2317	#x[2318]
v2318	#x[2319]
o5	#^
v2318	#x[2319]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2318	#x[2319]
n2
o2	#*
v2318	#x[2319]
v2319	#x[2320]
o5	#^
v2319	#x[2320]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2319	#x[2320]
n2
o2	#*
v2319	#x[2320]
v2320	#x[2321]
o5	#^
v2320	#x[2321]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2320	#x[2321]
n2
o2	#*
v2320	#x[2321]
v2321	#x[2322]
o5	#^
v2321	#x[2322]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2321	#x[2322]
n2
o2	#*
v2321	#x[2322]
v2322	#x[2323]
o5	#^
v2322	#x[2323]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2322	#x[2323]
n2
o2	#*
v2322	#x[2323]
v2323	#x[2324]
o5	#^
v2323	#x[2324]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2323	#x[2324]
n2
o2	#*
v2323	#x[2324]
v2324	#x[2325]
o5	#^
v2324	#x[2325]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2324	#x[2325]
n2
o2	#*
v2324	#x[2325]
v2325	#x[2326]
o5	#^
v2325	#x[2326]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2325	#x[2326]
n2
o2	#*
v2325	#x[2326]
v2326	#x[2327]
o5	#^
v2326	#x[2327]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2326	#x[2327]
n2
o2	#*
v2326	#x[2327]
v2327	#x[2328]
o5	#^
v2327	#x[2328]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2327	#x[2328]
n2
o2	#*
v2327	#x[2328]
v2328	#x[2329]
o5	#^
v2328	#x[2329]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2328	#x[2329]
n2
o2	#*
v2328	#x[2329]
v2329	#x[2330]
o5	#^
v2329	#x[2330]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2329	#x[2330]
n2
o2	#*
v2329	#x[2330]
v2330	#x[2331]
o5	#^
v2330	#x[2331]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2330	#x[2331]
n2
o2	#*
v2330	#x[2331]
v2331	#x[2332]
o5	#^
v2331	#x[2332]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2331	#x[2332]
n2
o2	#*
v2331	#x[2332]
v2332	#x[2333]
o5	#^
v2332	#x[2333]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2332	#x[2333]
n2
o2	#*
v2332	#x[2333]
v2333	#x[2334]
o5	#^
v2333	#x[2334]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2333	#x[2334]
n2
o2	#*
v2333	#x[2334]
v2334	#x[2335]
o5	#^
v2334	#x[2335]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2334	#x[2335]
n2
o2	#*
v2334	#x[2335]
v2335	#x[2336]
o5	#^
v2335	#x[2336]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2335	#x[2336]
n2
o2	#*
v2335	#x[2336]
v2336	#x[2337]
o5	#^
v2336	#x[2337]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2336	#x[2337]
n2
o2	#*
v2336	#x[2337]
v2337	#x[2338]
o5	#^
v2337	#x[2338]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2337	#x[2338]
n2
o2	#*
v2337	#x[2338]
v2338	#x[2339]
o5	#^
v2338	#x[2339]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2338	#x[2339]
n2
o2	#*
v2338	#x[2339]
v2339	#x[2340]
o5	#^
v2339	#x[2340]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2339	#x[2340]
n2
o2	#*
v2339	#x[2340]
v2340	#x[2341]
o5	#^
v2340	#x[2341]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2340	#x[2341]
n2
o2	#*
v2340	#x[2341]
v2341	#x[2342]
o5	#^
v2341	#x[2342]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2341	#x[2342]
n2
o2	#*
v2341	#x[2342]
v2342	#x[2343]
o5	#^
v2342	#x[2343]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2342	#x[2343]
n2
o2	#*
v2342	#x[2343]
v2343	#x[2344]
o5	#^
v2343	#x[2344]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2343	#x[2344]
n2
o2	#*
v2343	#x[2344]
v2344	#x[2345]
o5	#^
v2344	#x[2345]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2344	#x[2345]
n2
o2	#*
v2344	#x[2345]
v2345	#x[2346]
o5	#^
v2345	#x[2346]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2345	#x[2346]
n2
o2	#*
v2345	#x[2346]
v2346	#x[2347]
o5	#^
v2346	#x[2347]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2346	#x[2347]
n2
o2	#*
v2346	#x[2347]
v2347	#x[2348]
o5	#^
v2347	#x[2348]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2347	#x[2348]
n2
o2	#*
v2347	#x[2348]
v2348	#x[2349]
o5	#^
v2348	#x[2349]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2348	#x[2349]
n2
o2	#*
v2348	#x[2349]
v2349	#x[2350]
o5	#^
v2349	#x[2350]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2349	#x[2350]
n2
o2	#*
v2349	#x[2350]
v2350	#x[2351]
o5	#^
v2350	#x[2351]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2350	#x[2351]
n2
o2	#*
v2350	#x[2351]
v2351	#x[2352]
o5	#^
v2351	#x[2352]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2351	#x[2352]
n2
o2	#*
v2351	#x[2352]
v2352	#x[2353]
o5	#^
v2352	#x[2353]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2352	#x[2353]
n2
o2	#*
v2352	#x[2353]
v2353	#x[2354]
o5	#^
v2353	#x[2354]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2353	#x[2354]
n2
o2	#*
v2353	#x[2354]
v2354	#x[2355]
o5	#^
v2354	#x[2355]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2354	#x[2355]
n2
o2	#*
v2354	#x[2355]
v2355	#x[2356]
o5	#^
v2355	#x[2356]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2355	#x[2356]
n2
o2	#*
v2355	#x[2356]
v2356	#x[2357]
o5	#^
v2356	#x[2357]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2356	#x[2357]
n2
o2	#*
v2356	#x[2357]
v2357	#x[2358]
o5	#^
v2357	#x[2358]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2357	#x[2358]
n2
o2	#*
v2357	#x[2358]
v2358	#x[2359]
o5	#^
v2358	#x[2359]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2358	#x[2359]
n2
o2	#*
v2358	#x[2359]
v2359	#x[2360]
o5	#^
v2359	#x[2360]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2359	#x[2360]
n2
o2	#*
v2359	#x[2360]
v2360	#x[2361]
o5	#^
v2360	#x[2361]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2360	#x[2361]
n2
o2	#*
v2360	#x[2361]
v2361	#x[2362]
o5	#^
v2361	#x[2362]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2361	#x[2362]
n2
o2	#*
v2361	#x[2362]
v2362	#x[2363]
o5	#^
v2362	#x[2363]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2362	#x[2363]
n2
o2	#*
v2362	#x[2363]
v2363	#x[2364]
o5	#^
v2363	#x[2364]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2363	#x[2364]
n2
o2	#*
v2363	#x[2364]
v2364	#x[2365]
o5	#^
v2364	#x[2365]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2364	#x[2365]
n2
o2	#*
v2364	#x[2365]
v2365	#x[2366]
o5	#^
v2365	#x[2366]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2365	#x[2366]
n2
o2	#*
v2365	#x[2366]
v2366	#x[2367]
o5	#^
v2366	#x[2367]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2366	#x[2367]
n2
o2	#*
v2366	#x[2367]
v2367	#x[2368]
o5	#^
v2367	#x[2368]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2367	#x[2368]
n2
o2	#*
v2367	#x[2368]
v2368	#x[2369]
o5	#^
v2368	#x[2369]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2368	#x[2369]
n2
o2	#*
v2368	#x[2369]
v2369	#x[2370]
o5	#^
v2369	#x[2370]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2369	#x[2370]
n2
o2	#*
v2369	#x[2370]
v2370	#x[2371]
o5	#^
v2370	#x[2371]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2370	#x[2371]
n2
o2	#*
v2370	#x[2371]
v2371	#x[2372]
o5	#^
v2371	#x[2372]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2371	#x[2372]
n2
o2	#*
v2371	#x[2372]
v2372	#x[2373]
o5	#^
v2372	#x[2373]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2372	#x[2373]
n2
o2	#*
v2372	#x[2373]
v2373	#x[2374]
o5	#^
v2373	#x[2374]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2373	#x[2374]
n2
o2	#*
v2373	#x[2374]
v2374	#x[2375]
o5	#^
v2374	#x[2375]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2374	#x[2375]
n2
o2	#*
v2374	#x[2375]
v2375	#x[2376]
o5	#^
v2375	#x[2376]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2375	#x[2376]
n2
o2	#*
v2375	#x[2376]
v2376	#x[2377]
o5	#^
v2376	#x[2377]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2376	#x[2377]
n2
o2	#*
v2376	#x[2377]
v2377	#x[2378]
o5	#^
v2377	#x[2378]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2377	#x[2378]
n2
o2	#*
v2377	#x[2378]
v2378	#x[2379]
o5	#^
v2378	#x[2379]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2378	#x[2379]
n2
o2	#*
v2378	#x[2379]
v2379	#x[2380]
o5	#^
v2379	#x[2380]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2379	#x[2380]
n2
o2	#*
v2379	#x[2380]
v2380	#x[2381]
o5	#^
v2380	#x[2381]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2380	#x[2381]
n2
o2	#*
v2380	#x[2381]
v2381	#x[2382]
o5	#^
v2381	#x[2382]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2381	#x[2382]
n2
o2	#*
v2381	#x[2382]
v2382	#x[2383]
o5	#^
v2382	#x[2383]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2382	#x[2383]
n2
o2	#*
v2382	#x[2383]
v2383	#x[2384]
o5	#^
v2383	#x[2384]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2383	#x[2384]
n2
o2	#*
v2383	#x[2384]
v2384	#x[2385]
o5	#^
v2384	#x[2385]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2384	#x[2385]
n2
o2	#*
v2384	#x[2385]
v2385	#x[2386]
o5	#^
v2385	#x[2386]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2385	#x[2386]
n2
o2	#*
v2385	#x[2386]
v2386	#x[2387]
o5	#^
v2386	#x[2387]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2386	#x[2387]
n2
o2	#*
v2386	#x[2387]
v2387	#x[2388]
o5	#^
v2387	#x[2388]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2387	#x[2388]
n2
o2	#*
v2387	#x[2388]
v2388	#x[2389]
o5	#^
v2388	#x[2389]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2388	#x[2389]
n2
o2	#*
v2388	#x[2389]
v2389	#x[2390]
o5	#^
v2389	#x[2390]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2389	#x[2390]
n2
o2	#*
v2389	#x[2390]
v2390	#x[2391]
o5	#^
v2390	#x[2391]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2390	#x[2391]
n2
o2	#*
v2390	#x[2391]
v2391	#x[2392]
o5	#^
v2391	#x[2392]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2391	#x[2392]
n2
o2	#*
v2391	#x[2392]
v2392	#x[2393]
o5	#^
v2392	#x[2393]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2392	#x[2393]
n2
o2	#*
v2392	#x[2393]
v2393	#x[2394]
o5	#^
v2393	#x[2394]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2393	#x[2394]
n2
o2	#*
v2393	#x[2394]
v2394	#x[2395]
o5	#^
v2394	#x[2395]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2394	#x[2395]
n2
o2	#*
v2394	#x[2395]
v2395	#x[2396]
o5	#^
v2395	#x[2396]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2395	#x[2396]
n2
o2	#*
v2395	#x[2396]
v2396	#x[2397]
o5	#^
v2396	#x[2397]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2396	#x[2397]
n2
o2	#*
v2396	#x[2397]
v2397	#x[2398]
o5	#^
v2397	#x[2398]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2397	#x[2398]
n2
o2	#*
v2397	#x[2398]
v2398	#x[2399]
o5	#^
v2398	#x[2399]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2398	#x[2399]
n2
o2	#*
v2398	#x[2399]
v2399	#x[2400]
o5	#^
v2399	#x[2400]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2399	#x[2400]
n2
o2	#*
v2399	#x[2400]
v2400	#x[2401]
o5	#^
v2400	#x[2401]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2400	#x[2401]
n2
o2	#*
v2400	#x[2401]
v2401	#x[2402]
o5	#^
v2401	#x[2402]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2401	#x[2402]
n2
o2	#*
v2401	#x[2402]
v2402	#x[2403]
o5	#^
v2402	#x[2403]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2402	#x[2403]
n2
o2	#*
v2402	#x[2403]
v2403	#x[2404]
o5	#^
v2403	#x[2404]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2403	#x[2404]
n2
o2	#*
v2403	#x[2404]
v2404	#x[2405]
o5	#^
v2404	#x[2405]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2404	#x[2405]
n2
o2	#*
v2404	#x[2405]
v2405	#x[2406]
o5	#^
v2405	#x[2406]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2405	#x[2406]
n2
o2	#*
v2405	#x[2406]
v2406	#x[2407]
o5	#^
v2406	#x[2407]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2406	#x[2407]
n2
o2	#*
v2406	#x[2407]
v2407	#x[2408]
o5	#^
v2407	#x[2408]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2407	#x[2408]
n2
o2	#*
v2407	#x[2408]
v2408	#x[2409]
o5	#^
v2408	#x[2409]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2408	#x[2409]
n2
o2	#*
v2408	#x[2409]
v2409	#x[2410]
o5	#^
v2409	#x[2410]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2409	#x[2410]
n2
o2	#*
v2409	#x[2410]
v2410	#x[2411]
o5	#^
v2410	#x[2411]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2410	#x[2411]
n2
o2	#*
v2410	#x[2411]
v2411	#x[2412]
o5	#^
v2411	#x[2412]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2411	#x[2412]
n2
o2	#*
v2411	#x[2412]
v2412	#x[2413]
o5	#^
v2412	#x[2413]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2412	#x[2413]
n2
o2	#*
v2412	#x[2413]
v2413	#x[2414]
o5	#^
v2413	#x[2414]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2413	#x[2414]
n2
o2	#*
v2413	#x[2414]
v2414	#x[2415]
o5	#^
v2414	#x[2415]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2414	#x[2415]
n2
o2	#*
v2414	#x[2415]
v2415	#x[2416]
o5	#^
v2415	#x[2416]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2415	#x[2416]
n2
o2	#*
v2415	#x[2416]
v2416	#x[2417]
o5	#^
v2416	#x[2417]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2416	#x[2417]
n2
o2	#*
v2416	#x[2417]
v2417	#x[2418]
o5	#^
v2417	#x[2418]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2417	#x[2418]
n2
o2	#*
v2417	#x[2418]
v2418	#x[2419]
o5	#^
v2418	#x[2419]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2418	#x[2419]
n2
o2	#*
v2418	#x[2419]
v2419	#x[2420]
o5	#^
v2419	#x[2420]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2419	#x[2420]
n2
o2	#*
v2419	#x[2420]
v2420	#x[2421]
o5	#^
v2420	#x[2421]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2420	#x[2421]
n2
o2	#*
v2420	#x[2421]
v2421	#x[2422]
o5	#^
v2421	#x[2422]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2421	#x[2422]
n2
o2	#*
v2421	#x[2422]
v2422	#x[2423]
o5	#^
v2422	#x[2423]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2422	#x[2423]
n2
o2	#*
v2422	#x[2423]
v2423	#x[2424]
o5	#^
v2423	#x[2424]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2423	#x[2424]
n2
o2	#*
v2423	#x[2424]
v2424	#x[2425]
o5	#^
v2424	#x[2425]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2424	#x[2425]
n2
o2	#*
v2424	#x[2425]
v2425	#x[2426]
o5	#^
v2425	#x[2426]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2425	#x[2426]
n2
o2	#*
v2425	#x[2426]
v2426	#x[2427]
o5	#^
v2426	#x[2427]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2426	#x[2427]
n2
o2	#*
v2426	#x[2427]
v2427	#x[2428]
o5	#^
v2427	#x[2428]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2427	#x[2428]
n2
o2	#*
v2427	#x[2428]
v2428	#x[2429]
o5	#^
v2428	#x[2429]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2428	#x[2429]
n2
o2	#*
v2428	#x[2429]
v2429	#x[2430]
o5	#^
v2429	#x[2430]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2429	#x[2430]
n2
o2	#*
v2429	#x[2430]
v2430	#x[2431]
o5	#^
v2430	#x[2431]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2430	#x[2431]
n2
o2	#*
v2430	#x[2431]
v2431	#x[2432]
o5	#^
v2431	#x[2432]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2431	#x[2432]
n2
o2	#*
v2431	#x[2432]
v2432	#x[2433]
o5	#^
v2432	#x[2433]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2432	#x[2433]
n2
o2	#*
v2432	#x[2433]
v2433	#x[2434]
o5	#^
v2433	#x[2434]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2433	#x[2434]
n2
o2	#*
v2433	#x[2434]
v2434	#x[2435]
o5	#^
v2434	#x[2435]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2434	#x[2435]
n2
o2	#*
v2434	#x[2435]
v2435	#x[2436]
o5	#^
v2435	#x[2436]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2435	#x[2436]
n2
o2	#*
v2435	#x[2436]
v2436	#x[2437]
o5	#^
v2436	#x[2437]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2436	#x[2437]
n2
o2	#*
v2436	#x[2437]
v2437	#x[2438]
o5	#^
v2437	#x[2438]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2437	#x[2438]
n2
o2	#*
v2437	#x[2438]
v2438	#x[2439]
o5	#^
v2438	#x[2439]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2438	#x[2439]
n2
o2	#*
v2438	#x[2439]
v2439	#x[2440]
o5	#^
v2439	#x[2440]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2439	#x[2440]
n2
o2	#*
v2439	#x[2440]
v2440	#x[2441]
o5	#^
v2440	#x[2441]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2440	#x[2441]
n2
o2	#*
v2440	#x[2441]
v2441	#x[2442]
o5	#^
v2441	#x[2442]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2441	#x[2442]
n2
o2	#*
v2441	#x[2442]
v2442	#x[2443]
o5	#^
v2442	#x[2443]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2442	#x[2443]
n2
o2	#*
v2442	#x[2443]
v2443	#x[2444]
o5	#^
v2443	#x[2444]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2443	#x[2444]
n2
o2	#*
v2443	#x[2444]
v2444	#x[2445]
o5	#^
v2444	#x[2445]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2444	#x[2445]
n2
o2	#*
v2444	#x[2445]
v2445	#x[2446]
o5	#^
v2445	#x[2446]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2445	#x[2446]
n2
o2	#*
v2445	#x[2446]
v2446	#x[2447]
o5	#^
v2446	#x[2447]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2446	#x[2447]
n2
o2	#*
v2446	#x[2447]
v2447	#x[2448]
o5	#^
v2447	#x[2448]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2447	#x[2448]
n2
o2	#*
v2447	#x[2448]
v2448	#x[2449]
o5	#^
v2448	#x[2449]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2448	#x[2449]
n2
o2	#*
v2448	#x[2449]
v2449	#x[2450]
o5	#^
v2449	#x[2450]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2449	#x[2450]
n2
o2	#*
v2449	#x[2450]
v2450	#x[2451]
o5	#^
v2450	#x[2451]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2450	#x[2451]
n2
o2	#*
v2450	#x[2451]
v2451	#x[2452]
o5	#^
v2451	#x[2452]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2451	#x[2452]
n2
o2	#*
v2451	#x[2452]
v2452	#x[2453]
o5	#^
v2452	#x[2453]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2452	#x[2453]
n2
o2	#*
v2452	#x[2453]
v2453	#x[2454]
o5	#^
v2453	#x[2454]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2453	#x[2454]
n2
o2	#*
v2453	#x[2454]
v2454	#x[2455]
o5	#^
v2454	#x[2455]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2454	#x[2455]
n2
o2	#*
v2454	#x[2455]
v2455	#x[2456]
o5	#^
v2455	#x[2456]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2455	#x[2456]
n2
o2	#*
v2455	#x[2456]
v2456	#x[2457]
o5	#^
v2456	#x[2457]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2456	#x[2457]
n2
o2	#*
v2456	#x[2457]
v2457	#x[2458]
o5	#^
v2457	#x[2458]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2457	#x[2458]
n2
o2	#*
v2457	#x[2458]
v2458	#x[2459]
o5	#^
v2458	#x[2459]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2458	#x[2459]
n2
o2	#*
v2458	#x[2459]
v2459	#x[2460]
o5	#^
v2459	#x[2460]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2459	#x[2460]
n2
o2	#*
v2459	#x[2460]
v2460	#x[2461]
o5	#^
v2460	#x[2461]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2460	#x[2461]
n2
o2	#*
v2460	#x[2461]
v2461	#x[2462]
o5	#^
v2461	#x[2462]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2461	#x[2462]
n2
o2	#*
v2461	#x[2462]
v2462	#x[2463]
o5	#^
v2462	#x[2463]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2462	#x[2463]
n2
o2	#*
v2462	#x[2463]
v2463	#x[2464]
o5	#^
v2463	#x[2464]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2463	#x[2464]
n2
o2	#*
v2463	#x[2464]
v2464	#x[2465]
o5	#^
v2464	#x[2465]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2464	#x[2465]
n2
o2	#*
v2464	#x[2465]
v2465	#x[2466]
o5	#^
v2465	#x[2466]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2465	#x[2466]
n2
o2	#*
v2465	#x[2466]
v2466	#x[2467]
o5	#^
v2466	#x[2467]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2466	#x[2467]
n2
o2	#*
v2466	#x[2467]
v2467	#x[2468]
o5	#^
v2467	#x[2468]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2467	#x[2468]
n2
o2	#*
v2467	#x[2468]
v2468	#x[2469]
o5	#^
v2468	#x[2469]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2468	#x[2469]
n2
o2	#*
v2468	#x[2469]
v2469	#x[2470]
o5	#^
v2469	#x[2470]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2469	#x[2470]
n2
o2	#*
v2469	#x[2470]
v2470	#x[2471]
o5	#^
v2470	#x[2471]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2470	#x[2471]
n2
o2	#*
v2470	#x[2471]
v2471	#x[2472]
o5	#^
v2471	#x[2472]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2471	#x[2472]
n2
o2	#*
v2471	#x[2472]
v2472	#x[2473]
o5	#^
v2472	#x[2473]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2472	#x[2473]
n2
o2	#*
v2472	#x[2473]
v2473	#x[2474]
o5	#^
v2473	#x[2474]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2473	#x[2474]
n2
o2	#*
v2473	#x[2474]
v2474	#x[2475]
o5	#^
v2474	#x[2475]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2474	#x[2475]
n2
o2	#*
v2474	#x[2475]
v2475	#x[2476]
o5	#^
v2475	#x[2476]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2475	#x[2476]
n2
o2	#*
v2475	#x[2476]
v2476	#x[2477]
o5	#^
v2476	#x[2477]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2476	#x[2477]
n2
o2	#*
v2476	#x[2477]
v2477	#x[2478]
o5	#^
v2477	#x[2478]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2477	#x[2478]
n2
o2	#*
v2477	#x[2478]
v2478	#x[2479]
o5	#^
v2478	#x[2479]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2478	#x[2479]
n2
o2	#*
v2478	#x[2479]
v2479	#x[2480]
o5	#^
v2479	#x[2480]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2479	#x[2480]
n2
o2	#*
v2479	#x[2480]
v2480	#x[2481]
o5	#^
v2480	#x[2481]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2480	#x[2481]
n2
o2	#*
v2480	#x[2481]
v2481	#x[2482]
o5	#^
v2481	#x[2482]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2481	#x[2482]
n2
o2	#*
v2481	#x[2482]
v2482	#x[2483]
o5	#^
v2482	#x[2483]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2482	#x[2483]
n2
o2	#*
v2482	#x[2483]
v2483	#x[2484]
o5	#^
v2483	#x[2484]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2483	#x[2484]
n2
o2	#*
v2483	#x[2484]
v2484	#x[2485]
o5	#^
v2484	#x[2485]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2484	#x[2485]
n2
o2	#*
v2484	#x[2485]
v2485	#x[2486]
o5	#^
v2485	#x[2486]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2485	#x[2486]
n2
o2	#*
v2485	#x[2486]
v2486	#x[2487]
o5	#^
v2486	#x[2487]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2486	#x[2487]
n2
o2	#*
v2486	#x[2487]
v2487	#x[2488]
o5	#^
v2487	#x[2488]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2487	#x[2488]
n2
o2	#*
v2487	#x[2488]
v2488	#x[2489]
o5	#^
v2488	#x[2489]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2488	#x[2489]
n2
o2	#*
v2488	#x[2489]
v2489	#x[2490]
o5	#^
v2489	#x[2490]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2489	#x[2490]
n2
o2	#*
v2489	#x[2490]
v2490	#x[2491]
o5	#^
v2490	#x[2491]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2490	#x[2491]
n2
o2	#*
v2490	#x[2491]
v2491	#x[2492]
o5	#^
v2491	#x[2492]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2491	#x[2492]
n2
o2	#*
v2491	#x[2492]
v2492	#x[2493]
o5	#^
v2492	#x[2493]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2492	#x[2493]
n2
o2	#*
v2492	#x[2493]
v2493	#x[2494]
o5	#^
v2493	#x[2494]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2493	#x[2494]
n2
o2	#*
v2493	#x[2494]
v2494	#x[2495]
o5	#^
v2494	#x[2495]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2494	#x[2495]
n2
o2	#*
v2494	#x[2495]
v2495	#x[2496]
o5	#^
v2495	#x[2496]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2495	#x[2496]
n2
o2	#*
v2495	#x[2496]
v2496	#x[2497]
o5	#^
v2496	#x[2497]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2496	#x[2497]
n2
o2	#*
v2496	#x[2497]
v2497	#x[2498]
o5	#^
v2497	#x[2498]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2497	#x[2498]
n2
o2	#*
v2497	#x[2498]
v2498	#x[2499]
o5	#^
v2498	#x[2499]
n2
o2	#*
n6.666666666666667e-05
o54	# sumlist
3	# (n)
o5	#^
v2498	#x[2499]
n2
o2	#*
v2498	#x[2499]
v2499	#x[2500]
o5	#^
v2499	#x[2500]
n2
o2	#*
n0.0001
o5	#^
v2500	#u[1]
n2
o2	#*
n0.0001
o5	#^
v2501	#u[2]
n2
o2	#*
n0.0001
o5	#^
v2502	#u[3]
n2
o2	#*
n0.0001
o5	#^
v2503	#u[4]
n2
o2	#*
n0.0001
o5	#^
v2504	#u[5]
n2
o2	#*
n0.0001
o5	#^
v2505	#u[6]
n2
o2	#*
n0.0001
o5	#^
v2506	#u[7]
n2
o2	#*
n0.0001
o5	#^
v2507	#u[8]
n2
o2	#*
n0.0001
o5	#^
v2508	#u[9]
n2
o2	#*
n0.0001
o5	#^
v2509	#u[10]
n2
o2	#*
n0.0001
o5	#^
v2510	#u[11]
n2
o2	#*
n0.0001
o5	#^
v2511	#u[12]
n2
o2	#*
n0.0001
o5	#^
v2512	#u[13]
n2
o2	#*
n0.0001
o5	#^
v2513	#u[14]
n2
o2	#*
n0.0001
o5	#^
v2514	#u[15]
n2
o2	#*
n0.0001
o5	#^
v2515	#u[16]
n2
o2	#*
n0.0001
o5	#^
v2516	#u[17]
n2
o2	#*
n0.0001
o5	#^
v2517	#u[18]
n2
o2	#*
n0.0001
o5	#^
v2518	#u[19]
n2
o2	#*
n0.0001
o5	#^
v2519	#u[20]
n2
o2	#*
n0.0001
o5	#^
v2520	#u[21]
n2
o2	#*
n0.0001
o5	#^
v2521	#u[22]
n2
o2	#*
n0.0001
o5	#^
v2522	#u[23]
n2
o2	#*
n0.0001
o5	#^
v2523	#u[24]
n2
o2	#*
n0.0001
o5	#^
v2524	#u[25]
n2
o2	#*
n0.0001
o5	#^
v2525	#u[26]
n2
o2	#*
n0.0001
o5	#^
v2526	#u[27]
n2
o2	#*
n0.0001
o5	#^
v2527	#u[28]
n2
o2	#*
n0.0001
o5	#^
v2528	#u[29]
n2
o2	#*
n0.0001
o5	#^
v2529	#u[30]
n2
o2	#*
n0.0001
o5	#^
v2530	#u[31]
n2
o2	#*
n0.0001
o5	#^
v2531	#u[32]
n2
o2	#*
n0.0001
o5	#^
v2532	#u[33]
n2
o2	#*
n0.0001
o5	#^
v2533	#u[34]
n2
o2	#*
n0.0001
o5	#^
v2534	#u[35]
n2
o2	#*
n0.0001
o5	#^
v2535	#u[36]
n2
o2	#*
n0.0001
o5	#^
v2536	#u[37]
n2
o2	#*
n0.0001
o5	#^
v2537	#u[38]
n2
o2	#*
n0.0001
o5	#^
v2538	#u[39]
n2
o2	#*
n0.0001
o5	#^
v2539	#u[40]
n2
o2	#*
n0.0001
o5	#^
v2540	#u[41]
n2
o2	#*
n0.0001
o5	#^
v2541	#u[42]
n2
o2	#*
n0.0001
o5	#^
v2542	#u[43]
n2
o2	#*
n0.0001
o5	#^
v2543	#u[44]
n2
o2	#*
n0.0001
o5	#^
v2544	#u[45]
n2
o2	#*
n0.0001
o5	#^
v2545	#u[46]
n2
o2	#*
n0.0001
o5	#^
v2546	#u[47]
n2
o2	#*
n0.0001
o5	#^
v2547	#u[48]
n2
o2	#*
n0.0001
o5	#^
v2548	#u[49]
n2
o2	#*
n0.0001
o5	#^
v2549	#u[50]
n2
o2	#*
n0.0001
o5	#^
v2550	#u[51]
n2
o2	#*
n0.0001
o5	#^
v2551	#u[52]
n2
o2	#*
n0.0001
o5	#^
v2552	#u[53]
n2
o2	#*
n0.0001
o5	#^
v2553	#u[54]
n2
o2	#*
n0.0001
o5	#^
v2554	#u[55]
n2
o2	#*
n0.0001
o5	#^
v2555	#u[56]
n2
o2	#*
n0.0001
o5	#^
v2556	#u[57]
n2
o2	#*
n0.0001
o5	#^
v2557	#u[58]
n2
o2	#*
n0.0001
o5	#^
v2558	#u[59]
n2
o2	#*
n0.0001
o5	#^
v2559	#u[60]
n2
o2	#*
n0.0001
o5	#^
v2560	#u[61]
n2
o2	#*
n0.0001
o5	#^
v2561	#u[62]
n2
o2	#*
n0.0001
o5	#^
v2562	#u[63]
n2
o2	#*
n0.0001
o5	#^
v2563	#u[64]
n2
o2	#*
n0.0001
o5	#^
v2564	#u[65]
n2
o2	#*
n0.0001
o5	#^
v2565	#u[66]
n2
o2	#*
n0.0001
o5	#^
v2566	#u[67]
n2
o2	#*
n0.0001
o5	#^
v2567	#u[68]
n2
o2	#*
n0.0001
o5	#^
v2568	#u[69]
n2
o2	#*
n0.0001
o5	#^
v2569	#u[70]
n2
o2	#*
n0.0001
o5	#^
v2570	#u[71]
n2
o2	#*
n0.0001
o5	#^
v2571	#u[72]
n2
o2	#*
n0.0001
o5	#^
v2572	#u[73]
n2
o2	#*
n0.0001
o5	#^
v2573	#u[74]
n2
o2	#*
n0.0001
o5	#^
v2574	#u[75]
n2
o2	#*
n0.0001
o5	#^
v2575	#u[76]
n2
o2	#*
n0.0001
o5	#^
v2576	#u[77]
n2
o2	#*
n0.0001
o5	#^
v2577	#u[78]
n2
o2	#*
n0.0001
o5	#^
v2578	#u[79]
n2
o2	#*
n0.0001
o5	#^
v2579	#u[80]
n2
o2	#*
n0.0001
o5	#^
v2580	#u[81]
n2
o2	#*
n0.0001
o5	#^
v2581	#u[82]
n2
o2	#*
n0.0001
o5	#^
v2582	#u[83]
n2
o2	#*
n0.0001
o5	#^
v2583	#u[84]
n2
o2	#*
n0.0001
o5	#^
v2584	#u[85]
n2
o2	#*
n0.0001
o5	#^
v2585	#u[86]
n2
o2	#*
n0.0001
o5	#^
v2586	#u[87]
n2
o2	#*
n0.0001
o5	#^
v2587	#u[88]
n2
o2	#*
n0.0001
o5	#^
v2588	#u[89]
n2
o2	#*
n0.0001
o5	#^
v2589	#u[90]
n2
o2	#*
n0.0001
o5	#^
v2590	#u[91]
n2
o2	#*
n0.0001
o5	#^
v2591	#u[92]
n2
o2	#*
n0.0001
o5	#^
v2592	#u[93]
n2
o2	#*
n0.0001
o5	#^
v2593	#u[94]
n2
o2	#*
n0.0001
o5	#^
v2594	#u[95]
n2
o2	#*
n0.0001
o5	#^
v2595	#u[96]
n2
o2	#*
n0.0001
o5	#^
v2596	#u[97]
n2
o2	#*
n0.0001
o5	#^
v2597	#u[98]
n2
o2	#*
n0.0001
o5	#^
v2598	#u[99]
n2
o2	#*
n0.0001
o5	#^
v2599	#u[100]
n2
o2	#*
n0.0001
o5	#^
v2600	#u[101]
n2
o2	#*
n0.0001
o5	#^
v2601	#u[102]
n2
o2	#*
n0.0001
o5	#^
v2602	#u[103]
n2
o2	#*
n0.0001
o5	#^
v2603	#u[104]
n2
o2	#*
n0.0001
o5	#^
v2604	#u[105]
n2
o2	#*
n0.0001
o5	#^
v2605	#u[106]
n2
o2	#*
n0.0001
o5	#^
v2606	#u[107]
n2
o2	#*
n0.0001
o5	#^
v2607	#u[108]
n2
o2	#*
n0.0001
o5	#^
v2608	#u[109]
n2
o2	#*
n0.0001
o5	#^
v2609	#u[110]
n2
o2	#*
n0.0001
o5	#^
v2610	#u[111]
n2
o2	#*
n0.0001
o5	#^
v2611	#u[112]
n2
o2	#*
n0.0001
o5	#^
v2612	#u[113]
n2
o2	#*
n0.0001
o5	#^
v2613	#u[114]
n2
o2	#*
n0.0001
o5	#^
v2614	#u[115]
n2
o2	#*
n0.0001
o5	#^
v2615	#u[116]
n2
o2	#*
n0.0001
o5	#^
v2616	#u[117]
n2
o2	#*
n0.0001
o5	#^
v2617	#u[118]
n2
o2	#*
n0.0001
o5	#^
v2618	#u[119]
n2
o2	#*
n0.0001
o5	#^
v2619	#u[120]
n2
o2	#*
n0.0001
o5	#^
v2620	#u[121]
n2
o2	#*
n0.0001
o5	#^
v2621	#u[122]
n2
o2	#*
n0.0001
o5	#^
v2622	#u[123]
n2
o2	#*
n0.0001
o5	#^
v2623	#u[124]
n2
o2	#*
n0.0001
o5	#^
v2624	#u[125]
n2
o2	#*
n0.0001
o5	#^
v2625	#u[126]
n2
o2	#*
n0.0001
o5	#^
v2626	#u[127]
n2
o2	#*
n0.0001
o5	#^
v2627	#u[128]
n2
o2	#*
n0.0001
o5	#^
v2628	#u[129]
n2
o2	#*
n0.0001
o5	#^
v2629	#u[130]
n2
o2	#*
n0.0001
o5	#^
v2630	#u[131]
n2
o2	#*
n0.0001
o5	#^
v2631	#u[132]
n2
o2	#*
n0.0001
o5	#^
v2632	#u[133]
n2
o2	#*
n0.0001
o5	#^
v2633	#u[134]
n2
o2	#*
n0.0001
o5	#^
v2634	#u[135]
n2
o2	#*
n0.0001
o5	#^
v2635	#u[136]
n2
o2	#*
n0.0001
o5	#^
v2636	#u[137]
n2
o2	#*
n0.0001
o5	#^
v2637	#u[138]
n2
o2	#*
n0.0001
o5	#^
v2638	#u[139]
n2
o2	#*
n0.0001
o5	#^
v2639	#u[140]
n2
o2	#*
n0.0001
o5	#^
v2640	#u[141]
n2
o2	#*
n0.0001
o5	#^
v2641	#u[142]
n2
o2	#*
n0.0001
o5	#^
v2642	#u[143]
n2
o2	#*
n0.0001
o5	#^
v2643	#u[144]
n2
o2	#*
n0.0001
o5	#^
v2644	#u[145]
n2
o2	#*
n0.0001
o5	#^
v2645	#u[146]
n2
o2	#*
n0.0001
o5	#^
v2646	#u[147]
n2
o2	#*
n0.0001
o5	#^
v2647	#u[148]
n2
o2	#*
n0.0001
o5	#^
v2648	#u[149]
n2
o2	#*
n0.0001
o5	#^
v2649	#u[150]
n2
o2	#*
n0.0001
o5	#^
v2650	#u[151]
n2
o2	#*
n0.0001
o5	#^
v2651	#u[152]
n2
o2	#*
n0.0001
o5	#^
v2652	#u[153]
n2
o2	#*
n0.0001
o5	#^
v2653	#u[154]
n2
o2	#*
n0.0001
o5	#^
v2654	#u[155]
n2
o2	#*
n0.0001
o5	#^
v2655	#u[156]
n2
o2	#*
n0.0001
o5	#^
v2656	#u[157]
n2
o2	#*
n0.0001
o5	#^
v2657	#u[158]
n2
o2	#*
n0.0001
o5	#^
v2658	#u[159]
n2
o2	#*
n0.0001
o5	#^
v2659	#u[160]
n2
o2	#*
n0.0001
o5	#^
v2660	#u[161]
n2
o2	#*
n0.0001
o5	#^
v2661	#u[162]
n2
o2	#*
n0.0001
o5	#^
v2662	#u[163]
n2
o2	#*
n0.0001
o5	#^
v2663	#u[164]
n2
o2	#*
n0.0001
o5	#^
v2664	#u[165]
n2
o2	#*
n0.0001
o5	#^
v2665	#u[166]
n2
o2	#*
n0.0001
o5	#^
v2666	#u[167]
n2
o2	#*
n0.0001
o5	#^
v2667	#u[168]
n2
o2	#*
n0.0001
o5	#^
v2668	#u[169]
n2
o2	#*
n0.0001
o5	#^
v2669	#u[170]
n2
o2	#*
n0.0001
o5	#^
v2670	#u[171]
n2
o2	#*
n0.0001
o5	#^
v2671	#u[172]
n2
o2	#*
n0.0001
o5	#^
v2672	#u[173]
n2
o2	#*
n0.0001
o5	#^
v2673	#u[174]
n2
o2	#*
n0.0001
o5	#^
v2674	#u[175]
n2
o2	#*
n0.0001
o5	#^
v2675	#u[176]
n2
o2	#*
n0.0001
o5	#^
v2676	#u[177]
n2
o2	#*
n0.0001
o5	#^
v2677	#u[178]
n2
o2	#*
n0.0001
o5	#^
v2678	#u[179]
n2
o2	#*
n0.0001
o5	#^
v2679	#u[180]
n2
o2	#*
n0.0001
o5	#^
v2680	#u[181]
n2
o2	#*
n0.0001
o5	#^
v2681	#u[182]
n2
o2	#*
n0.0001
o5	#^
v2682	#u[183]
n2
o2	#*
n0.0001
o5	#^
v2683	#u[184]
n2
o2	#*
n0.0001
o5	#^
v2684	#u[185]
n2
o2	#*
n0.0001
o5	#^
v2685	#u[186]
n2
o2	#*
n0.0001
o5	#^
v2686	#u[187]
n2
o2	#*
n0.0001
o5	#^
v2687	#u[188]
n2
o2	#*
n0.0001
o5	#^
v2688	#u[189]
n2
o2	#*
n0.0001
o5	#^
v2689	#u[190]
n2
o2	#*
n0.0001
o5	#^
v2690	#u[191]
n2
o2	#*
n0.0001
o5	#^
v2691	#u[192]
n2
o2	#*
n0.0001
o5	#^
v2692	#u[193]
n2
o2	#*
n0.0001
o5	#^
v2693	#u[194]
n2
o2	#*
n0.0001
o5	#^
v2694	#u[195]
n2
o2	#*
n0.0001
o5	#^
v2695	#u[196]
n2
o2	#*
n0.0001
o5	#^
v2696	#u[197]
n2
o2	#*
n0.0001
o5	#^
v2697	#u[198]
n2
o2	#*
n0.0001
o5	#^
v2698	#u[199]
n2
o2	#*
n0.0001
o5	#^
v2699	#u[200]
n2
o2	#*
n0.0001
o5	#^
v2700	#u[201]
n2
o2	#*
n0.0001
o5	#^
v2701	#u[202]
n2
o2	#*
n0.0001
o5	#^
v2702	#u[203]
n2
o2	#*
n0.0001
o5	#^
v2703	#u[204]
n2
o2	#*
n0.0001
o5	#^
v2704	#u[205]
n2
o2	#*
n0.0001
o5	#^
v2705	#u[206]
n2
o2	#*
n0.0001
o5	#^
v2706	#u[207]
n2
o2	#*
n0.0001
o5	#^
v2707	#u[208]
n2
o2	#*
n0.0001
o5	#^
v2708	#u[209]
n2
o2	#*
n0.0001
o5	#^
v2709	#u[210]
n2
o2	#*
n0.0001
o5	#^
v2710	#u[211]
n2
o2	#*
n0.0001
o5	#^
v2711	#u[212]
n2
o2	#*
n0.0001
o5	#^
v2712	#u[213]
n2
o2	#*
n0.0001
o5	#^
v2713	#u[214]
n2
o2	#*
n0.0001
o5	#^
v2714	#u[215]
n2
o2	#*
n0.0001
o5	#^
v2715	#u[216]
n2
o2	#*
n0.0001
o5	#^
v2716	#u[217]
n2
o2	#*
n0.0001
o5	#^
v2717	#u[218]
n2
o2	#*
n0.0001
o5	#^
v2718	#u[219]
n2
o2	#*
n0.0001
o5	#^
v2719	#u[220]
n2
o2	#*
n0.0001
o5	#^
v2720	#u[221]
n2
o2	#*
n0.0001
o5	#^
v2721	#u[222]
n2
o2	#*
n0.0001
o5	#^
v2722	#u[223]
n2
o2	#*
n0.0001
o5	#^
v2723	#u[224]
n2
o2	#*
n0.0001
o5	#^
v2724	#u[225]
n2
o2	#*
n0.0001
o5	#^
v2725	#u[226]
n2
o2	#*
n0.0001
o5	#^
v2726	#u[227]
n2
o2	#*
n0.0001
o5	#^
v2727	#u[228]
n2
o2	#*
n0.0001
o5	#^
v2728	#u[229]
n2
o2	#*
n0.0001
o5	#^
v2729	#u[230]
n2
o2	#*
n0.0001
o5	#^
v2730	#u[231]
n2
o2	#*
n0.0001
o5	#^
v2731	#u[232]
n2
o2	#*
n0.0001
o5	#^
v2732	#u[233]
n2
o2	#*
n0.0001
o5	#^
v2733	#u[234]
n2
o2	#*
n0.0001
o5	#^
v2734	#u[235]
n2
o2	#*
n0.0001
o5	#^
v2735	#u[236]
n2
o2	#*
n0.0001
o5	#^
v2736	#u[237]
n2
o2	#*
n0.0001
o5	#^
v2737	#u[238]
n2
o2	#*
n0.0001
o5	#^
v2738	#u[239]
n2
o2	#*
n0.0001
o5	#^
v2739	#u[240]
n2
o2	#*
n0.0001
o5	#^
v2740	#u[241]
n2
o2	#*
n0.0001
o5	#^
v2741	#u[242]
n2
o2	#*
n0.0001
o5	#^
v2742	#u[243]
n2
o2	#*
n0.0001
o5	#^
v2743	#u[244]
n2
o2	#*
n0.0001
o5	#^
v2744	#u[245]
n2
o2	#*
n0.0001
o5	#^
v2745	#u[246]
n2
o2	#*
n0.0001
o5	#^
v2746	#u[247]
n2
o2	#*
n0.0001
o5	#^
v2747	#u[248]
n2
o2	#*
n0.0001
o5	#^
v2748	#u[249]
n2
o2	#*
n0.0001
o5	#^
v2749	#u[250]
n2
o2	#*
n0.0001
o5	#^
v2750	#u[251]
n2
o2	#*
n0.0001
o5	#^
v2751	#u[252]
n2
o2	#*
n0.0001
o5	#^
v2752	#u[253]
n2
o2	#*
n0.0001
o5	#^
v2753	#u[254]
n2
o2	#*
n0.0001
o5	#^
v2754	#u[255]
n2
o2	#*
n0.0001
o5	#^
v2755	#u[256]
n2
o2	#*
n0.0001
o5	#^
v2756	#u[257]
n2
o2	#*
n0.0001
o5	#^
v2757	#u[258]
n2
o2	#*
n0.0001
o5	#^
v2758	#u[259]
n2
o2	#*
n0.0001
o5	#^
v2759	#u[260]
n2
o2	#*
n0.0001
o5	#^
v2760	#u[261]
n2
o2	#*
n0.0001
o5	#^
v2761	#u[262]
n2
o2	#*
n0.0001
o5	#^
v2762	#u[263]
n2
o2	#*
n0.0001
o5	#^
v2763	#u[264]
n2
o2	#*
n0.0001
o5	#^
v2764	#u[265]
n2
o2	#*
n0.0001
o5	#^
v2765	#u[266]
n2
o2	#*
n0.0001
o5	#^
v2766	#u[267]
n2
o2	#*
n0.0001
o5	#^
v2767	#u[268]
n2
o2	#*
n0.0001
o5	#^
v2768	#u[269]
n2
o2	#*
n0.0001
o5	#^
v2769	#u[270]
n2
o2	#*
n0.0001
o5	#^
v2770	#u[271]
n2
o2	#*
n0.0001
o5	#^
v2771	#u[272]
n2
o2	#*
n0.0001
o5	#^
v2772	#u[273]
n2
o2	#*
n0.0001
o5	#^
v2773	#u[274]
n2
o2	#*
n0.0001
o5	#^
v2774	#u[275]
n2
o2	#*
n0.0001
o5	#^
v2775	#u[276]
n2
o2	#*
n0.0001
o5	#^
v2776	#u[277]
n2
o2	#*
n0.0001
o5	#^
v2777	#u[278]
n2
o2	#*
n0.0001
o5	#^
v2778	#u[279]
n2
o2	#*
n0.0001
o5	#^
v2779	#u[280]
n2
o2	#*
n0.0001
o5	#^
v2780	#u[281]
n2
o2	#*
n0.0001
o5	#^
v2781	#u[282]
n2
o2	#*
n0.0001
o5	#^
v2782	#u[283]
n2
o2	#*
n0.0001
o5	#^
v2783	#u[284]
n2
o2	#*
n0.0001
o5	#^
v2784	#u[285]
n2
o2	#*
n0.0001
o5	#^
v2785	#u[286]
n2
o2	#*
n0.0001
o5	#^
v2786	#u[287]
n2
o2	#*
n0.0001
o5	#^
v2787	#u[288]
n2
o2	#*
n0.0001
o5	#^
v2788	#u[289]
n2
o2	#*
n0.0001
o5	#^
v2789	#u[290]
n2
o2	#*
n0.0001
o5	#^
v2790	#u[291]
n2
o2	#*
n0.0001
o5	#^
v2791	#u[292]
n2
o2	#*
n0.0001
o5	#^
v2792	#u[293]
n2
o2	#*
n0.0001
o5	#^
v2793	#u[294]
n2
o2	#*
n0.0001
o5	#^
v2794	#u[295]
n2
o2	#*
n0.0001
o5	#^
v2795	#u[296]
n2
o2	#*
n0.0001
o5	#^
v2796	#u[297]
n2
o2	#*
n0.0001
o5	#^
v2797	#u[298]
n2
o2	#*
n0.0001
o5	#^
v2798	#u[299]
n2
o2	#*
n0.0001
o5	#^
v2799	#u[300]
n2
o2	#*
n0.0001
o5	#^
v2800	#u[301]
n2
o2	#*
n0.0001
o5	#^
v2801	#u[302]
n2
o2	#*
n0.0001
o5	#^
v2802	#u[303]
n2
o2	#*
n0.0001
o5	#^
v2803	#u[304]
n2
o2	#*
n0.0001
o5	#^
v2804	#u[305]
n2
o2	#*
n0.0001
o5	#^
v2805	#u[306]
n2
o2	#*
n0.0001
o5	#^
v2806	#u[307]
n2
o2	#*
n0.0001
o5	#^
v2807	#u[308]
n2
o2	#*
n0.0001
o5	#^
v2808	#u[309]
n2
o2	#*
n0.0001
o5	#^
v2809	#u[310]
n2
o2	#*
n0.0001
o5	#^
v2810	#u[311]
n2
o2	#*
n0.0001
o5	#^
v2811	#u[312]
n2
o2	#*
n0.0001
o5	#^
v2812	#u[313]
n2
o2	#*
n0.0001
o5	#^
v2813	#u[314]
n2
o2	#*
n0.0001
o5	#^
v2814	#u[315]
n2
o2	#*
n0.0001
o5	#^
v2815	#u[316]
n2
o2	#*
n0.0001
o5	#^
v2816	#u[317]
n2
o2	#*
n0.0001
o5	#^
v2817	#u[318]
n2
o2	#*
n0.0001
o5	#^
v2818	#u[319]
n2
o2	#*
n0.0001
o5	#^
v2819	#u[320]
n2
o2	#*
n0.0001
o5	#^
v2820	#u[321]
n2
o2	#*
n0.0001
o5	#^
v2821	#u[322]
n2
o2	#*
n0.0001
o5	#^
v2822	#u[323]
n2
o2	#*
n0.0001
o5	#^
v2823	#u[324]
n2
o2	#*
n0.0001
o5	#^
v2824	#u[325]
n2
o2	#*
n0.0001
o5	#^
v2825	#u[326]
n2
o2	#*
n0.0001
o5	#^
v2826	#u[327]
n2
o2	#*
n0.0001
o5	#^
v2827	#u[328]
n2
o2	#*
n0.0001
o5	#^
v2828	#u[329]
n2
o2	#*
n0.0001
o5	#^
v2829	#u[330]
n2
o2	#*
n0.0001
o5	#^
v2830	#u[331]
n2
o2	#*
n0.0001
o5	#^
v2831	#u[332]
n2
o2	#*
n0.0001
o5	#^
v2832	#u[333]
n2
o2	#*
n0.0001
o5	#^
v2833	#u[334]
n2
o2	#*
n0.0001
o5	#^
v2834	#u[335]
n2
o2	#*
n0.0001
o5	#^
v2835	#u[336]
n2
o2	#*
n0.0001
o5	#^
v2836	#u[337]
n2
o2	#*
n0.0001
o5	#^
v2837	#u[338]
n2
o2	#*
n0.0001
o5	#^
v2838	#u[339]
n2
o2	#*
n0.0001
o5	#^
v2839	#u[340]
n2
o2	#*
n0.0001
o5	#^
v2840	#u[341]
n2
o2	#*
n0.0001
o5	#^
v2841	#u[342]
n2
o2	#*
n0.0001
o5	#^
v2842	#u[343]
n2
o2	#*
n0.0001
o5	#^
v2843	#u[344]
n2
o2	#*
n0.0001
o5	#^
v2844	#u[345]
n2
o2	#*
n0.0001
o5	#^
v2845	#u[346]
n2
o2	#*
n0.0001
o5	#^
v2846	#u[347]
n2
o2	#*
n0.0001
o5	#^
v2847	#u[348]
n2
o2	#*
n0.0001
o5	#^
v2848	#u[349]
n2
o2	#*
n0.0001
o5	#^
v2849	#u[350]
n2
o2	#*
n0.0001
o5	#^
v2850	#u[351]
n2
o2	#*
n0.0001
o5	#^
v2851	#u[352]
n2
o2	#*
n0.0001
o5	#^
v2852	#u[353]
n2
o2	#*
n0.0001
o5	#^
v2853	#u[354]
n2
o2	#*
n0.0001
o5	#^
v2854	#u[355]
n2
o2	#*
n0.0001
o5	#^
v2855	#u[356]
n2
o2	#*
n0.0001
o5	#^
v2856	#u[357]
n2
o2	#*
n0.0001
o5	#^
v2857	#u[358]
n2
o2	#*
n0.0001
o5	#^
v2858	#u[359]
n2
o2	#*
n0.0001
o5	#^
v2859	#u[360]
n2
o2	#*
n0.0001
o5	#^
v2860	#u[361]
n2
o2	#*
n0.0001
o5	#^
v2861	#u[362]
n2
o2	#*
n0.0001
o5	#^
v2862	#u[363]
n2
o2	#*
n0.0001
o5	#^
v2863	#u[364]
n2
o2	#*
n0.0001
o5	#^
v2864	#u[365]
n2
o2	#*
n0.0001
o5	#^
v2865	#u[366]
n2
o2	#*
n0.0001
o5	#^
v2866	#u[367]
n2
o2	#*
n0.0001
o5	#^
v2867	#u[368]
n2
o2	#*
n0.0001
o5	#^
v2868	#u[369]
n2
o2	#*
n0.0001
o5	#^
v2869	#u[370]
n2
o2	#*
n0.0001
o5	#^
v2870	#u[371]
n2
o2	#*
n0.0001
o5	#^
v2871	#u[372]
n2
o2	#*
n0.0001
o5	#^
v2872	#u[373]
n2
o2	#*
n0.0001
o5	#^
v2873	#u[374]
n2
o2	#*
n0.0001
o5	#^
v2874	#u[375]
n2
o2	#*
n0.0001
o5	#^
v2875	#u[376]
n2
o2	#*
n0.0001
o5	#^
v2876	#u[377]
n2
o2	#*
n0.0001
o5	#^
v2877	#u[378]
n2
o2	#*
n0.0001
o5	#^
v2878	#u[379]
n2
o2	#*
n0.0001
o5	#^
v2879	#u[380]
n2
o2	#*
n0.0001
o5	#^
v2880	#u[381]
n2
o2	#*
n0.0001
o5	#^
v2881	#u[382]
n2
o2	#*
n0.0001
o5	#^
v2882	#u[383]
n2
o2	#*
n0.0001
o5	#^
v2883	#u[384]
n2
o2	#*
n0.0001
o5	#^
v2884	#u[385]
n2
o2	#*
n0.0001
o5	#^
v2885	#u[386]
n2
o2	#*
n0.0001
o5	#^
v2886	#u[387]
n2
o2	#*
n0.0001
o5	#^
v2887	#u[388]
n2
o2	#*
n0.0001
o5	#^
v2888	#u[389]
n2
o2	#*
n0.0001
o5	#^
v2889	#u[390]
n2
o2	#*
n0.0001
o5	#^
v2890	#u[391]
n2
o2	#*
n0.0001
o5	#^
v2891	#u[392]
n2
o2	#*
n0.0001
o5	#^
v2892	#u[393]
n2
o2	#*
n0.0001
o5	#^
v2893	#u[394]
n2
o2	#*
n0.0001
o5	#^
v2894	#u[395]
n2
o2	#*
n0.0001
o5	#^
v2895	#u[396]
n2
o2	#*
n0.0001
o5	#^
v2896	#u[397]
n2
o2	#*
n0.0001
o5	#^
v2897	#u[398]
n2
o2	#*
n0.0001
o5	#^
v2898	#u[399]
n2
o2	#*
n0.0001
o5	#^
v2899	#u[400]
n2
o2	#*
n0.0001
o5	#^
v2900	#u[401]
n2
o2	#*
n0.0001
o5	#^
v2901	#u[402]
n2
o2	#*
n0.0001
o5	#^
v2902	#u[403]
n2
o2	#*
n0.0001
o5	#^
v2903	#u[404]
n2
o2	#*
n0.0001
o5	#^
v2904	#u[405]
n2
o2	#*
n0.0001
o5	#^
v2905	#u[406]
n2
o2	#*
n0.0001
o5	#^
v2906	#u[407]
n2
o2	#*
n0.0001
o5	#^
v2907	#u[408]
n2
o2	#*
n0.0001
o5	#^
v2908	#u[409]
n2
o2	#*
n0.0001
o5	#^
v2909	#u[410]
n2
o2	#*
n0.0001
o5	#^
v2910	#u[411]
n2
o2	#*
n0.0001
o5	#^
v2911	#u[412]
n2
o2	#*
n0.0001
o5	#^
v2912	#u[413]
n2
o2	#*
n0.0001
o5	#^
v2913	#u[414]
n2
o2	#*
n0.0001
o5	#^
v2914	#u[415]
n2
o2	#*
n0.0001
o5	#^
v2915	#u[416]
n2
o2	#*
n0.0001
o5	#^
v2916	#u[417]
n2
o2	#*
n0.0001
o5	#^
v2917	#u[418]
n2
o2	#*
n0.0001
o5	#^
v2918	#u[419]
n2
o2	#*
n0.0001
o5	#^
v2919	#u[420]
n2
o2	#*
n0.0001
o5	#^
v2920	#u[421]
n2
o2	#*
n0.0001
o5	#^
v2921	#u[422]
n2
o2	#*
n0.0001
o5	#^
v2922	#u[423]
n2
o2	#*
n0.0001
o5	#^
v2923	#u[424]
n2
o2	#*
n0.0001
o5	#^
v2924	#u[425]
n2
o2	#*
n0.0001
o5	#^
v2925	#u[426]
n2
o2	#*
n0.0001
o5	#^
v2926	#u[427]
n2
o2	#*
n0.0001
o5	#^
v2927	#u[428]
n2
o2	#*
n0.0001
o5	#^
v2928	#u[429]
n2
o2	#*
n0.0001
o5	#^
v2929	#u[430]
n2
o2	#*
n0.0001
o5	#^
v2930	#u[431]
n2
o2	#*
n0.0001
o5	#^
v2931	#u[432]
n2
o2	#*
n0.0001
o5	#^
v2932	#u[433]
n2
o2	#*
n0.0001
o5	#^
v2933	#u[434]
n2
o2	#*
n0.0001
o5	#^
v2934	#u[435]
n2
o2	#*
n0.0001
o5	#^
v2935	#u[436]
n2
o2	#*
n0.0001
o5	#^
v2936	#u[437]
n2
o2	#*
n0.0001
o5	#^
v2937	#u[438]
n2
o2	#*
n0.0001
o5	#^
v2938	#u[439]
n2
o2	#*
n0.0001
o5	#^
v2939	#u[440]
n2
o2	#*
n0.0001
o5	#^
v2940	#u[441]
n2
o2	#*
n0.0001
o5	#^
v2941	#u[442]
n2
o2	#*
n0.0001
o5	#^
v2942	#u[443]
n2
o2	#*
n0.0001
o5	#^
v2943	#u[444]
n2
o2	#*
n0.0001
o5	#^
v2944	#u[445]
n2
o2	#*
n0.0001
o5	#^
v2945	#u[446]
n2
o2	#*
n0.0001
o5	#^
v2946	#u[447]
n2
o2	#*
n0.0001
o5	#^
v2947	#u[448]
n2
o2	#*
n0.0001
o5	#^
v2948	#u[449]
n2
o2	#*
n0.0001
o5	#^
v2949	#u[450]
n2
o2	#*
n0.0001
o5	#^
v2950	#u[451]
n2
o2	#*
n0.0001
o5	#^
v2951	#u[452]
n2
o2	#*
n0.0001
o5	#^
v2952	#u[453]
n2
o2	#*
n0.0001
o5	#^
v2953	#u[454]
n2
o2	#*
n0.0001
o5	#^
v2954	#u[455]
n2
o2	#*
n0.0001
o5	#^
v2955	#u[456]
n2
o2	#*
n0.0001
o5	#^
v2956	#u[457]
n2
o2	#*
n0.0001
o5	#^
v2957	#u[458]
n2
o2	#*
n0.0001
o5	#^
v2958	#u[459]
n2
o2	#*
n0.0001
o5	#^
v2959	#u[460]
n2
o2	#*
n0.0001
o5	#^
v2960	#u[461]
n2
o2	#*
n0.0001
o5	#^
v2961	#u[462]
n2
o2	#*
n0.0001
o5	#^
v2962	#u[463]
n2
o2	#*
n0.0001
o5	#^
v2963	#u[464]
n2
o2	#*
n0.0001
o5	#^
v2964	#u[465]
n2
o2	#*
n0.0001
o5	#^
v2965	#u[466]
n2
o2	#*
n0.0001
o5	#^
v2966	#u[467]
n2
o2	#*
n0.0001
o5	#^
v2967	#u[468]
n2
o2	#*
n0.0001
o5	#^
v2968	#u[469]
n2
o2	#*
n0.0001
o5	#^
v2969	#u[470]
n2
o2	#*
n0.0001
o5	#^
v2970	#u[471]
n2
o2	#*
n0.0001
o5	#^
v2971	#u[472]
n2
o2	#*
n0.0001
o5	#^
v2972	#u[473]
n2
o2	#*
n0.0001
o5	#^
v2973	#u[474]
n2
o2	#*
n0.0001
o5	#^
v2974	#u[475]
n2
o2	#*
n0.0001
o5	#^
v2975	#u[476]
n2
o2	#*
n0.0001
o5	#^
v2976	#u[477]
n2
o2	#*
n0.0001
o5	#^
v2977	#u[478]
n2
o2	#*
n0.0001
o5	#^
v2978	#u[479]
n2
o2	#*
n0.0001
o5	#^
v2979	#u[480]
n2
o2	#*
n0.0001
o5	#^
v2980	#u[481]
n2
o2	#*
n0.0001
o5	#^
v2981	#u[482]
n2
o2	#*
n0.0001
o5	#^
v2982	#u[483]
n2
o2	#*
n0.0001
o5	#^
v2983	#u[484]
n2
o2	#*
n0.0001
o5	#^
v2984	#u[485]
n2
o2	#*
n0.0001
o5	#^
v2985	#u[486]
n2
o2	#*
n0.0001
o5	#^
v2986	#u[487]
n2
o2	#*
n0.0001
o5	#^
v2987	#u[488]
n2
o2	#*
n0.0001
o5	#^
v2988	#u[489]
n2
o2	#*
n0.0001
o5	#^
v2989	#u[490]
n2
o2	#*
n0.0001
o5	#^
v2990	#u[491]
n2
o2	#*
n0.0001
o5	#^
v2991	#u[492]
n2
o2	#*
n0.0001
o5	#^
v2992	#u[493]
n2
o2	#*
n0.0001
o5	#^
v2993	#u[494]
n2
o2	#*
n0.0001
o5	#^
v2994	#u[495]
n2
o2	#*
n0.0001
o5	#^
v2995	#u[496]
n2
o2	#*
n0.0001
o5	#^
v2996	#u[497]
n2
o2	#*
n0.0001
o5	#^
v2997	#u[498]
n2
o2	#*
n0.0001
o5	#^
v2998	#u[499]
n2
o2	#*
n0.0001
o5	#^
v2999	#u[500]
n2
o2	#*
n0.0001
o5	#^
v3000	#u[501]
n2
o2	#*
n0.0001
o5	#^
v3001	#u[502]
n2
o2	#*
n0.0001
o5	#^
v3002	#u[503]
n2
o2	#*
n0.0001
o5	#^
v3003	#u[504]
n2
o2	#*
n0.0001
o5	#^
v3004	#u[505]
n2
o2	#*
n0.0001
o5	#^
v3005	#u[506]
n2
o2	#*
n0.0001
o5	#^
v3006	#u[507]
n2
o2	#*
n0.0001
o5	#^
v3007	#u[508]
n2
o2	#*
n0.0001
o5	#^
v3008	#u[509]
n2
o2	#*
n0.0001
o5	#^
v3009	#u[510]
n2
o2	#*
n0.0001
o5	#^
v3010	#u[511]
n2
o2	#*
n0.0001
o5	#^
v3011	#u[512]
n2
o2	#*
n0.0001
o5	#^
v3012	#u[513]
n2
o2	#*
n0.0001
o5	#^
v3013	#u[514]
n2
o2	#*
n0.0001
o5	#^
v3014	#u[515]
n2
o2	#*
n0.0001
o5	#^
v3015	#u[516]
n2
o2	#*
n0.0001
o5	#^
v3016	#u[517]
n2
o2	#*
n0.0001
o5	#^
v3017	#u[518]
n2
o2	#*
n0.0001
o5	#^
v3018	#u[519]
n2
o2	#*
n0.0001
o5	#^
v3019	#u[520]
n2
o2	#*
n0.0001
o5	#^
v3020	#u[521]
n2
o2	#*
n0.0001
o5	#^
v3021	#u[522]
n2
o2	#*
n0.0001
o5	#^
v3022	#u[523]
n2
o2	#*
n0.0001
o5	#^
v3023	#u[524]
n2
o2	#*
n0.0001
o5	#^
v3024	#u[525]
n2
o2	#*
n0.0001
o5	#^
v3025	#u[526]
n2
o2	#*
n0.0001
o5	#^
v3026	#u[527]
n2
o2	#*
n0.0001
o5	#^
v3027	#u[528]
n2
o2	#*
n0.0001
o5	#^
v3028	#u[529]
n2
o2	#*
n0.0001
o5	#^
v3029	#u[530]
n2
o2	#*
n0.0001
o5	#^
v3030	#u[531]
n2
o2	#*
n0.0001
o5	#^
v3031	#u[532]
n2
o2	#*
n0.0001
o5	#^
v3032	#u[533]
n2
o2	#*
n0.0001
o5	#^
v3033	#u[534]
n2
o2	#*
n0.0001
o5	#^
v3034	#u[535]
n2
o2	#*
n0.0001
o5	#^
v3035	#u[536]
n2
o2	#*
n0.0001
o5	#^
v3036	#u[537]
n2
o2	#*
n0.0001
o5	#^
v3037	#u[538]
n2
o2	#*
n0.0001
o5	#^
v3038	#u[539]
n2
o2	#*
n0.0001
o5	#^
v3039	#u[540]
n2
o2	#*
n0.0001
o5	#^
v3040	#u[541]
n2
o2	#*
n0.0001
o5	#^
v3041	#u[542]
n2
o2	#*
n0.0001
o5	#^
v3042	#u[543]
n2
o2	#*
n0.0001
o5	#^
v3043	#u[544]
n2
o2	#*
n0.0001
o5	#^
v3044	#u[545]
n2
o2	#*
n0.0001
o5	#^
v3045	#u[546]
n2
o2	#*
n0.0001
o5	#^
v3046	#u[547]
n2
o2	#*
n0.0001
o5	#^
v3047	#u[548]
n2
o2	#*
n0.0001
o5	#^
v3048	#u[549]
n2
o2	#*
n0.0001
o5	#^
v3049	#u[550]
n2
o2	#*
n0.0001
o5	#^
v3050	#u[551]
n2
o2	#*
n0.0001
o5	#^
v3051	#u[552]
n2
o2	#*
n0.0001
o5	#^
v3052	#u[553]
n2
o2	#*
n0.0001
o5	#^
v3053	#u[554]
n2
o2	#*
n0.0001
o5	#^
v3054	#u[555]
n2
o2	#*
n0.0001
o5	#^
v3055	#u[556]
n2
o2	#*
n0.0001
o5	#^
v3056	#u[557]
n2
o2	#*
n0.0001
o5	#^
v3057	#u[558]
n2
o2	#*
n0.0001
o5	#^
v3058	#u[559]
n2
o2	#*
n0.0001
o5	#^
v3059	#u[560]
n2
o2	#*
n0.0001
o5	#^
v3060	#u[561]
n2
o2	#*
n0.0001
o5	#^
v3061	#u[562]
n2
o2	#*
n0.0001
o5	#^
v3062	#u[563]
n2
o2	#*
n0.0001
o5	#^
v3063	#u[564]
n2
o2	#*
n0.0001
o5	#^
v3064	#u[565]
n2
o2	#*
n0.0001
o5	#^
v3065	#u[566]
n2
o2	#*
n0.0001
o5	#^
v3066	#u[567]
n2
o2	#*
n0.0001
o5	#^
v3067	#u[568]
n2
o2	#*
n0.0001
o5	#^
v3068	#u[569]
n2
o2	#*
n0.0001
o5	#^
v3069	#u[570]
n2
o2	#*
n0.0001
o5	#^
v3070	#u[571]
n2
o2	#*
n0.0001
o5	#^
v3071	#u[572]
n2
o2	#*
n0.0001
o5	#^
v3072	#u[573]
n2
o2	#*
n0.0001
o5	#^
v3073	#u[574]
n2
o2	#*
n0.0001
o5	#^
v3074	#u[575]
n2
o2	#*
n0.0001
o5	#^
v3075	#u[576]
n2
o2	#*
n0.0001
o5	#^
v3076	#u[577]
n2
o2	#*
n0.0001
o5	#^
v3077	#u[578]
n2
o2	#*
n0.0001
o5	#^
v3078	#u[579]
n2
o2	#*
n0.0001
o5	#^
v3079	#u[580]
n2
o2	#*
n0.0001
o5	#^
v3080	#u[581]
n2
o2	#*
n0.0001
o5	#^
v3081	#u[582]
n2
o2	#*
n0.0001
o5	#^
v3082	#u[583]
n2
o2	#*
n0.0001
o5	#^
v3083	#u[584]
n2
o2	#*
n0.0001
o5	#^
v3084	#u[585]
n2
o2	#*
n0.0001
o5	#^
v3085	#u[586]
n2
o2	#*
n0.0001
o5	#^
v3086	#u[587]
n2
o2	#*
n0.0001
o5	#^
v3087	#u[588]
n2
o2	#*
n0.0001
o5	#^
v3088	#u[589]
n2
o2	#*
n0.0001
o5	#^
v3089	#u[590]
n2
o2	#*
n0.0001
o5	#^
v3090	#u[591]
n2
o2	#*
n0.0001
o5	#^
v3091	#u[592]
n2
o2	#*
n0.0001
o5	#^
v3092	#u[593]
n2
o2	#*
n0.0001
o5	#^
v3093	#u[594]
n2
o2	#*
n0.0001
o5	#^
v3094	#u[595]
n2
o2	#*
n0.0001
o5	#^
v3095	#u[596]
n2
o2	#*
n0.0001
o5	#^
v3096	#u[597]
n2
o2	#*
n0.0001
o5	#^
v3097	#u[598]
n2
o2	#*
n0.0001
o5	#^
v3098	#u[599]
n2
o2	#*
n0.0001
o5	#^
v3099	#u[600]
n2
o2	#*
n0.0001
o5	#^
v3100	#u[601]
n2
o2	#*
n0.0001
o5	#^
v3101	#u[602]
n2
o2	#*
n0.0001
o5	#^
v3102	#u[603]
n2
o2	#*
n0.0001
o5	#^
v3103	#u[604]
n2
o2	#*
n0.0001
o5	#^
v3104	#u[605]
n2
o2	#*
n0.0001
o5	#^
v3105	#u[606]
n2
o2	#*
n0.0001
o5	#^
v3106	#u[607]
n2
o2	#*
n0.0001
o5	#^
v3107	#u[608]
n2
o2	#*
n0.0001
o5	#^
v3108	#u[609]
n2
o2	#*
n0.0001
o5	#^
v3109	#u[610]
n2
o2	#*
n0.0001
o5	#^
v3110	#u[611]
n2
o2	#*
n0.0001
o5	#^
v3111	#u[612]
n2
o2	#*
n0.0001
o5	#^
v3112	#u[613]
n2
o2	#*
n0.0001
o5	#^
v3113	#u[614]
n2
o2	#*
n0.0001
o5	#^
v3114	#u[615]
n2
o2	#*
n0.0001
o5	#^
v3115	#u[616]
n2
o2	#*
n0.0001
o5	#^
v3116	#u[617]
n2
o2	#*
n0.0001
o5	#^
v3117	#u[618]
n2
o2	#*
n0.0001
o5	#^
v3118	#u[619]
n2
o2	#*
n0.0001
o5	#^
v3119	#u[620]
n2
o2	#*
n0.0001
o5	#^
v3120	#u[621]
n2
o2	#*
n0.0001
o5	#^
v3121	#u[622]
n2
o2	#*
n0.0001
o5	#^
v3122	#u[623]
n2
o2	#*
n0.0001
o5	#^
v3123	#u[624]
n2
o2	#*
n0.0001
o5	#^
v3124	#u[625]
n2
o2	#*
n0.0001
o5	#^
v3125	#u[626]
n2
o2	#*
n0.0001
o5	#^
v3126	#u[627]
n2
o2	#*
n0.0001
o5	#^
v3127	#u[628]
n2
o2	#*
n0.0001
o5	#^
v3128	#u[629]
n2
o2	#*
n0.0001
o5	#^
v3129	#u[630]
n2
o2	#*
n0.0001
o5	#^
v3130	#u[631]
n2
o2	#*
n0.0001
o5	#^
v3131	#u[632]
n2
o2	#*
n0.0001
o5	#^
v3132	#u[633]
n2
o2	#*
n0.0001
o5	#^
v3133	#u[634]
n2
o2	#*
n0.0001
o5	#^
v3134	#u[635]
n2
o2	#*
n0.0001
o5	#^
v3135	#u[636]
n2
o2	#*
n0.0001
o5	#^
v3136	#u[637]
n2
o2	#*
n0.0001
o5	#^
v3137	#u[638]
n2
o2	#*
n0.0001
o5	#^
v3138	#u[639]
n2
o2	#*
n0.0001
o5	#^
v3139	#u[640]
n2
o2	#*
n0.0001
o5	#^
v3140	#u[641]
n2
o2	#*
n0.0001
o5	#^
v3141	#u[642]
n2
o2	#*
n0.0001
o5	#^
v3142	#u[643]
n2
o2	#*
n0.0001
o5	#^
v3143	#u[644]
n2
o2	#*
n0.0001
o5	#^
v3144	#u[645]
n2
o2	#*
n0.0001
o5	#^
v3145	#u[646]
n2
o2	#*
n0.0001
o5	#^
v3146	#u[647]
n2
o2	#*
n0.0001
o5	#^
v3147	#u[648]
n2
o2	#*
n0.0001
o5	#^
v3148	#u[649]
n2
o2	#*
n0.0001
o5	#^
v3149	#u[650]
n2
o2	#*
n0.0001
o5	#^
v3150	#u[651]
n2
o2	#*
n0.0001
o5	#^
v3151	#u[652]
n2
o2	#*
n0.0001
o5	#^
v3152	#u[653]
n2
o2	#*
n0.0001
o5	#^
v3153	#u[654]
n2
o2	#*
n0.0001
o5	#^
v3154	#u[655]
n2
o2	#*
n0.0001
o5	#^
v3155	#u[656]
n2
o2	#*
n0.0001
o5	#^
v3156	#u[657]
n2
o2	#*
n0.0001
o5	#^
v3157	#u[658]
n2
o2	#*
n0.0001
o5	#^
v3158	#u[659]
n2
o2	#*
n0.0001
o5	#^
v3159	#u[660]
n2
o2	#*
n0.0001
o5	#^
v3160	#u[661]
n2
o2	#*
n0.0001
o5	#^
v3161	#u[662]
n2
o2	#*
n0.0001
o5	#^
v3162	#u[663]
n2
o2	#*
n0.0001
o5	#^
v3163	#u[664]
n2
o2	#*
n0.0001
o5	#^
v3164	#u[665]
n2
o2	#*
n0.0001
o5	#^
v3165	#u[666]
n2
o2	#*
n0.0001
o5	#^
v3166	#u[667]
n2
o2	#*
n0.0001
o5	#^
v3167	#u[668]
n2
o2	#*
n0.0001
o5	#^
v3168	#u[669]
n2
o2	#*
n0.0001
o5	#^
v3169	#u[670]
n2
o2	#*
n0.0001
o5	#^
v3170	#u[671]
n2
o2	#*
n0.0001
o5	#^
v3171	#u[672]
n2
o2	#*
n0.0001
o5	#^
v3172	#u[673]
n2
o2	#*
n0.0001
o5	#^
v3173	#u[674]
n2
o2	#*
n0.0001
o5	#^
v3174	#u[675]
n2
o2	#*
n0.0001
o5	#^
v3175	#u[676]
n2
o2	#*
n0.0001
o5	#^
v3176	#u[677]
n2
o2	#*
n0.0001
o5	#^
v3177	#u[678]
n2
o2	#*
n0.0001
o5	#^
v3178	#u[679]
n2
o2	#*
n0.0001
o5	#^
v3179	#u[680]
n2
o2	#*
n0.0001
o5	#^
v3180	#u[681]
n2
o2	#*
n0.0001
o5	#^
v3181	#u[682]
n2
o2	#*
n0.0001
o5	#^
v3182	#u[683]
n2
o2	#*
n0.0001
o5	#^
v3183	#u[684]
n2
o2	#*
n0.0001
o5	#^
v3184	#u[685]
n2
o2	#*
n0.0001
o5	#^
v3185	#u[686]
n2
o2	#*
n0.0001
o5	#^
v3186	#u[687]
n2
o2	#*
n0.0001
o5	#^
v3187	#u[688]
n2
o2	#*
n0.0001
o5	#^
v3188	#u[689]
n2
o2	#*
n0.0001
o5	#^
v3189	#u[690]
n2
o2	#*
n0.0001
o5	#^
v3190	#u[691]
n2
o2	#*
n0.0001
o5	#^
v3191	#u[692]
n2
o2	#*
n0.0001
o5	#^
v3192	#u[693]
n2
o2	#*
n0.0001
o5	#^
v3193	#u[694]
n2
o2	#*
n0.0001
o5	#^
v3194	#u[695]
n2
o2	#*
n0.0001
o5	#^
v3195	#u[696]
n2
o2	#*
n0.0001
o5	#^
v3196	#u[697]
n2
o2	#*
n0.0001
o5	#^
v3197	#u[698]
n2
o2	#*
n0.0001
o5	#^
v3198	#u[699]
n2
o2	#*
n0.0001
o5	#^
v3199	#u[700]
n2
o2	#*
n0.0001
o5	#^
v3200	#u[701]
n2
o2	#*
n0.0001
o5	#^
v3201	#u[702]
n2
o2	#*
n0.0001
o5	#^
v3202	#u[703]
n2
o2	#*
n0.0001
o5	#^
v3203	#u[704]
n2
o2	#*
n0.0001
o5	#^
v3204	#u[705]
n2
o2	#*
n0.0001
o5	#^
v3205	#u[706]
n2
o2	#*
n0.0001
o5	#^
v3206	#u[707]
n2
o2	#*
n0.0001
o5	#^
v3207	#u[708]
n2
o2	#*
n0.0001
o5	#^
v3208	#u[709]
n2
o2	#*
n0.0001
o5	#^
v3209	#u[710]
n2
o2	#*
n0.0001
o5	#^
v3210	#u[711]
n2
o2	#*
n0.0001
o5	#^
v3211	#u[712]
n2
o2	#*
n0.0001
o5	#^
v3212	#u[713]
n2
o2	#*
n0.0001
o5	#^
v3213	#u[714]
n2
o2	#*
n0.0001
o5	#^
v3214	#u[715]
n2
o2	#*
n0.0001
o5	#^
v3215	#u[716]
n2
o2	#*
n0.0001
o5	#^
v3216	#u[717]
n2
o2	#*
n0.0001
o5	#^
v3217	#u[718]
n2
o2	#*
n0.0001
o5	#^
v3218	#u[719]
n2
o2	#*
n0.0001
o5	#^
v3219	#u[720]
n2
o2	#*
n0.0001
o5	#^
v3220	#u[721]
n2
o2	#*
n0.0001
o5	#^
v3221	#u[722]
n2
o2	#*
n0.0001
o5	#^
v3222	#u[723]
n2
o2	#*
n0.0001
o5	#^
v3223	#u[724]
n2
o2	#*
n0.0001
o5	#^
v3224	#u[725]
n2
o2	#*
n0.0001
o5	#^
v3225	#u[726]
n2
o2	#*
n0.0001
o5	#^
v3226	#u[727]
n2
o2	#*
n0.0001
o5	#^
v3227	#u[728]
n2
o2	#*
n0.0001
o5	#^
v3228	#u[729]
n2
o2	#*
n0.0001
o5	#^
v3229	#u[730]
n2
o2	#*
n0.0001
o5	#^
v3230	#u[731]
n2
o2	#*
n0.0001
o5	#^
v3231	#u[732]
n2
o2	#*
n0.0001
o5	#^
v3232	#u[733]
n2
o2	#*
n0.0001
o5	#^
v3233	#u[734]
n2
o2	#*
n0.0001
o5	#^
v3234	#u[735]
n2
o2	#*
n0.0001
o5	#^
v3235	#u[736]
n2
o2	#*
n0.0001
o5	#^
v3236	#u[737]
n2
o2	#*
n0.0001
o5	#^
v3237	#u[738]
n2
o2	#*
n0.0001
o5	#^
v3238	#u[739]
n2
o2	#*
n0.0001
o5	#^
v3239	#u[740]
n2
o2	#*
n0.0001
o5	#^
v3240	#u[741]
n2
o2	#*
n0.0001
o5	#^
v3241	#u[742]
n2
o2	#*
n0.0001
o5	#^
v3242	#u[743]
n2
o2	#*
n0.0001
o5	#^
v3243	#u[744]
n2
o2	#*
n0.0001
o5	#^
v3244	#u[745]
n2
o2	#*
n0.0001
o5	#^
v3245	#u[746]
n2
o2	#*
n0.0001
o5	#^
v3246	#u[747]
n2
o2	#*
n0.0001
o5	#^
v3247	#u[748]
n2
o2	#*
n0.0001
o5	#^
v3248	#u[749]
n2
o2	#*
n0.0001
o5	#^
v3249	#u[750]
n2
o2	#*
n0.0001
o5	#^
v3250	#u[751]
n2
o2	#*
n0.0001
o5	#^
v3251	#u[752]
n2
o2	#*
n0.0001
o5	#^
v3252	#u[753]
n2
o2	#*
n0.0001
o5	#^
v3253	#u[754]
n2
o2	#*
n0.0001
o5	#^
v3254	#u[755]
n2
o2	#*
n0.0001
o5	#^
v3255	#u[756]
n2
o2	#*
n0.0001
o5	#^
v3256	#u[757]
n2
o2	#*
n0.0001
o5	#^
v3257	#u[758]
n2
o2	#*
n0.0001
o5	#^
v3258	#u[759]
n2
o2	#*
n0.0001
o5	#^
v3259	#u[760]
n2
o2	#*
n0.0001
o5	#^
v3260	#u[761]
n2
o2	#*
n0.0001
o5	#^
v3261	#u[762]
n2
o2	#*
n0.0001
o5	#^
v3262	#u[763]
n2
o2	#*
n0.0001
o5	#^
v3263	#u[764]
n2
o2	#*
n0.0001
o5	#^
v3264	#u[765]
n2
o2	#*
n0.0001
o5	#^
v3265	#u[766]
n2
o2	#*
n0.0001
o5	#^
v3266	#u[767]
n2
o2	#*
n0.0001
o5	#^
v3267	#u[768]
n2
o2	#*
n0.0001
o5	#^
v3268	#u[769]
n2
o2	#*
n0.0001
o5	#^
v3269	#u[770]
n2
o2	#*
n0.0001
o5	#^
v3270	#u[771]
n2
o2	#*
n0.0001
o5	#^
v3271	#u[772]
n2
o2	#*
n0.0001
o5	#^
v3272	#u[773]
n2
o2	#*
n0.0001
o5	#^
v3273	#u[774]
n2
o2	#*
n0.0001
o5	#^
v3274	#u[775]
n2
o2	#*
n0.0001
o5	#^
v3275	#u[776]
n2
o2	#*
n0.0001
o5	#^
v3276	#u[777]
n2
o2	#*
n0.0001
o5	#^
v3277	#u[778]
n2
o2	#*
n0.0001
o5	#^
v3278	#u[779]
n2
o2	#*
n0.0001
o5	#^
v3279	#u[780]
n2
o2	#*
n0.0001
o5	#^
v3280	#u[781]
n2
o2	#*
n0.0001
o5	#^
v3281	#u[782]
n2
o2	#*
n0.0001
o5	#^
v3282	#u[783]
n2
o2	#*
n0.0001
o5	#^
v3283	#u[784]
n2
o2	#*
n0.0001
o5	#^
v3284	#u[785]
n2
o2	#*
n0.0001
o5	#^
v3285	#u[786]
n2
o2	#*
n0.0001
o5	#^
v3286	#u[787]
n2
o2	#*
n0.0001
o5	#^
v3287	#u[788]
n2
o2	#*
n0.0001
o5	#^
v3288	#u[789]
n2
o2	#*
n0.0001
o5	#^
v3289	#u[790]
n2
o2	#*
n0.0001
o5	#^
v3290	#u[791]
n2
o2	#*
n0.0001
o5	#^
v3291	#u[792]
n2
o2	#*
n0.0001
o5	#^
v3292	#u[793]
n2
o2	#*
n0.0001
o5	#^
v3293	#u[794]
n2
o2	#*
n0.0001
o5	#^
v3294	#u[795]
n2
o2	#*
n0.0001
o5	#^
v3295	#u[796]
n2
o2	#*
n0.0001
o5	#^
v3296	#u[797]
n2
o2	#*
n0.0001
o5	#^
v3297	#u[798]
n2
o2	#*
n0.0001
o5	#^
v3298	#u[799]
n2
o2	#*
n0.0001
o5	#^
v3299	#u[800]
n2
o2	#*
n0.0001
o5	#^
v3300	#u[801]
n2
o2	#*
n0.0001
o5	#^
v3301	#u[802]
n2
o2	#*
n0.0001
o5	#^
v3302	#u[803]
n2
o2	#*
n0.0001
o5	#^
v3303	#u[804]
n2
o2	#*
n0.0001
o5	#^
v3304	#u[805]
n2
o2	#*
n0.0001
o5	#^
v3305	#u[806]
n2
o2	#*
n0.0001
o5	#^
v3306	#u[807]
n2
o2	#*
n0.0001
o5	#^
v3307	#u[808]
n2
o2	#*
n0.0001
o5	#^
v3308	#u[809]
n2
o2	#*
n0.0001
o5	#^
v3309	#u[810]
n2
o2	#*
n0.0001
o5	#^
v3310	#u[811]
n2
o2	#*
n0.0001
o5	#^
v3311	#u[812]
n2
o2	#*
n0.0001
o5	#^
v3312	#u[813]
n2
o2	#*
n0.0001
o5	#^
v3313	#u[814]
n2
o2	#*
n0.0001
o5	#^
v3314	#u[815]
n2
o2	#*
n0.0001
o5	#^
v3315	#u[816]
n2
o2	#*
n0.0001
o5	#^
v3316	#u[817]
n2
o2	#*
n0.0001
o5	#^
v3317	#u[818]
n2
o2	#*
n0.0001
o5	#^
v3318	#u[819]
n2
o2	#*
n0.0001
o5	#^
v3319	#u[820]
n2
o2	#*
n0.0001
o5	#^
v3320	#u[821]
n2
o2	#*
n0.0001
o5	#^
v3321	#u[822]
n2
o2	#*
n0.0001
o5	#^
v3322	#u[823]
n2
o2	#*
n0.0001
o5	#^
v3323	#u[824]
n2
o2	#*
n0.0001
o5	#^
v3324	#u[825]
n2
o2	#*
n0.0001
o5	#^
v3325	#u[826]
n2
o2	#*
n0.0001
o5	#^
v3326	#u[827]
n2
o2	#*
n0.0001
o5	#^
v3327	#u[828]
n2
o2	#*
n0.0001
o5	#^
v3328	#u[829]
n2
o2	#*
n0.0001
o5	#^
v3329	#u[830]
n2
o2	#*
n0.0001
o5	#^
v3330	#u[831]
n2
o2	#*
n0.0001
o5	#^
v3331	#u[832]
n2
o2	#*
n0.0001
o5	#^
v3332	#u[833]
n2
o2	#*
n0.0001
o5	#^
v3333	#u[834]
n2
o2	#*
n0.0001
o5	#^
v3334	#u[835]
n2
o2	#*
n0.0001
o5	#^
v3335	#u[836]
n2
o2	#*
n0.0001
o5	#^
v3336	#u[837]
n2
o2	#*
n0.0001
o5	#^
v3337	#u[838]
n2
o2	#*
n0.0001
o5	#^
v3338	#u[839]
n2
o2	#*
n0.0001
o5	#^
v3339	#u[840]
n2
o2	#*
n0.0001
o5	#^
v3340	#u[841]
n2
o2	#*
n0.0001
o5	#^
v3341	#u[842]
n2
o2	#*
n0.0001
o5	#^
v3342	#u[843]
n2
o2	#*
n0.0001
o5	#^
v3343	#u[844]
n2
o2	#*
n0.0001
o5	#^
v3344	#u[845]
n2
o2	#*
n0.0001
o5	#^
v3345	#u[846]
n2
o2	#*
n0.0001
o5	#^
v3346	#u[847]
n2
o2	#*
n0.0001
o5	#^
v3347	#u[848]
n2
o2	#*
n0.0001
o5	#^
v3348	#u[849]
n2
o2	#*
n0.0001
o5	#^
v3349	#u[850]
n2
o2	#*
n0.0001
o5	#^
v3350	#u[851]
n2
o2	#*
n0.0001
o5	#^
v3351	#u[852]
n2
o2	#*
n0.0001
o5	#^
v3352	#u[853]
n2
o2	#*
n0.0001
o5	#^
v3353	#u[854]
n2
o2	#*
n0.0001
o5	#^
v3354	#u[855]
n2
o2	#*
n0.0001
o5	#^
v3355	#u[856]
n2
o2	#*
n0.0001
o5	#^
v3356	#u[857]
n2
o2	#*
n0.0001
o5	#^
v3357	#u[858]
n2
o2	#*
n0.0001
o5	#^
v3358	#u[859]
n2
o2	#*
n0.0001
o5	#^
v3359	#u[860]
n2
o2	#*
n0.0001
o5	#^
v3360	#u[861]
n2
o2	#*
n0.0001
o5	#^
v3361	#u[862]
n2
o2	#*
n0.0001
o5	#^
v3362	#u[863]
n2
o2	#*
n0.0001
o5	#^
v3363	#u[864]
n2
o2	#*
n0.0001
o5	#^
v3364	#u[865]
n2
o2	#*
n0.0001
o5	#^
v3365	#u[866]
n2
o2	#*
n0.0001
o5	#^
v3366	#u[867]
n2
o2	#*
n0.0001
o5	#^
v3367	#u[868]
n2
o2	#*
n0.0001
o5	#^
v3368	#u[869]
n2
o2	#*
n0.0001
o5	#^
v3369	#u[870]
n2
o2	#*
n0.0001
o5	#^
v3370	#u[871]
n2
o2	#*
n0.0001
o5	#^
v3371	#u[872]
n2
o2	#*
n0.0001
o5	#^
v3372	#u[873]
n2
o2	#*
n0.0001
o5	#^
v3373	#u[874]
n2
o2	#*
n0.0001
o5	#^
v3374	#u[875]
n2
o2	#*
n0.0001
o5	#^
v3375	#u[876]
n2
o2	#*
n0.0001
o5	#^
v3376	#u[877]
n2
o2	#*
n0.0001
o5	#^
v3377	#u[878]
n2
o2	#*
n0.0001
o5	#^
v3378	#u[879]
n2
o2	#*
n0.0001
o5	#^
v3379	#u[880]
n2
o2	#*
n0.0001
o5	#^
v3380	#u[881]
n2
o2	#*
n0.0001
o5	#^
v3381	#u[882]
n2
o2	#*
n0.0001
o5	#^
v3382	#u[883]
n2
o2	#*
n0.0001
o5	#^
v3383	#u[884]
n2
o2	#*
n0.0001
o5	#^
v3384	#u[885]
n2
o2	#*
n0.0001
o5	#^
v3385	#u[886]
n2
o2	#*
n0.0001
o5	#^
v3386	#u[887]
n2
o2	#*
n0.0001
o5	#^
v3387	#u[888]
n2
o2	#*
n0.0001
o5	#^
v3388	#u[889]
n2
o2	#*
n0.0001
o5	#^
v3389	#u[890]
n2
o2	#*
n0.0001
o5	#^
v3390	#u[891]
n2
o2	#*
n0.0001
o5	#^
v3391	#u[892]
n2
o2	#*
n0.0001
o5	#^
v3392	#u[893]
n2
o2	#*
n0.0001
o5	#^
v3393	#u[894]
n2
o2	#*
n0.0001
o5	#^
v3394	#u[895]
n2
o2	#*
n0.0001
o5	#^
v3395	#u[896]
n2
o2	#*
n0.0001
o5	#^
v3396	#u[897]
n2
o2	#*
n0.0001
o5	#^
v3397	#u[898]
n2
o2	#*
n0.0001
o5	#^
v3398	#u[899]
n2
o2	#*
n0.0001
o5	#^
v3399	#u[900]
n2
o2	#*
n0.0001
o5	#^
v3400	#u[901]
n2
o2	#*
n0.0001
o5	#^
v3401	#u[902]
n2
o2	#*
n0.0001
o5	#^
v3402	#u[903]
n2
o2	#*
n0.0001
o5	#^
v3403	#u[904]
n2
o2	#*
n0.0001
o5	#^
v3404	#u[905]
n2
o2	#*
n0.0001
o5	#^
v3405	#u[906]
n2
o2	#*
n0.0001
o5	#^
v3406	#u[907]
n2
o2	#*
n0.0001
o5	#^
v3407	#u[908]
n2
o2	#*
n0.0001
o5	#^
v3408	#u[909]
n2
o2	#*
n0.0001
o5	#^
v3409	#u[910]
n2
o2	#*
n0.0001
o5	#^
v3410	#u[911]
n2
o2	#*
n0.0001
o5	#^
v3411	#u[912]
n2
o2	#*
n0.0001
o5	#^
v3412	#u[913]
n2
o2	#*
n0.0001
o5	#^
v3413	#u[914]
n2
o2	#*
n0.0001
o5	#^
v3414	#u[915]
n2
o2	#*
n0.0001
o5	#^
v3415	#u[916]
n2
o2	#*
n0.0001
o5	#^
v3416	#u[917]
n2
o2	#*
n0.0001
o5	#^
v3417	#u[918]
n2
o2	#*
n0.0001
o5	#^
v3418	#u[919]
n2
o2	#*
n0.0001
o5	#^
v3419	#u[920]
n2
o2	#*
n0.0001
o5	#^
v3420	#u[921]
n2
o2	#*
n0.0001
o5	#^
v3421	#u[922]
n2
o2	#*
n0.0001
o5	#^
v3422	#u[923]
n2
o2	#*
n0.0001
o5	#^
v3423	#u[924]
n2
o2	#*
n0.0001
o5	#^
v3424	#u[925]
n2
o2	#*
n0.0001
o5	#^
v3425	#u[926]
n2
o2	#*
n0.0001
o5	#^
v3426	#u[927]
n2
o2	#*
n0.0001
o5	#^
v3427	#u[928]
n2
o2	#*
n0.0001
o5	#^
v3428	#u[929]
n2
o2	#*
n0.0001
o5	#^
v3429	#u[930]
n2
o2	#*
n0.0001
o5	#^
v3430	#u[931]
n2
o2	#*
n0.0001
o5	#^
v3431	#u[932]
n2
o2	#*
n0.0001
o5	#^
v3432	#u[933]
n2
o2	#*
n0.0001
o5	#^
v3433	#u[934]
n2
o2	#*
n0.0001
o5	#^
v3434	#u[935]
n2
o2	#*
n0.0001
o5	#^
v3435	#u[936]
n2
o2	#*
n0.0001
o5	#^
v3436	#u[937]
n2
o2	#*
n0.0001
o5	#^
v3437	#u[938]
n2
o2	#*
n0.0001
o5	#^
v3438	#u[939]
n2
o2	#*
n0.0001
o5	#^
v3439	#u[940]
n2
o2	#*
n0.0001
o5	#^
v3440	#u[941]
n2
o2	#*
n0.0001
o5	#^
v3441	#u[942]
n2
o2	#*
n0.0001
o5	#^
v3442	#u[943]
n2
o2	#*
n0.0001
o5	#^
v3443	#u[944]
n2
o2	#*
n0.0001
o5	#^
v3444	#u[945]
n2
o2	#*
n0.0001
o5	#^
v3445	#u[946]
n2
o2	#*
n0.0001
o5	#^
v3446	#u[947]
n2
o2	#*
n0.0001
o5	#^
v3447	#u[948]
n2
o2	#*
n0.0001
o5	#^
v3448	#u[949]
n2
o2	#*
n0.0001
o5	#^
v3449	#u[950]
n2
o2	#*
n0.0001
o5	#^
v3450	#u[951]
n2
o2	#*
n0.0001
o5	#^
v3451	#u[952]
n2
o2	#*
n0.0001
o5	#^
v3452	#u[953]
n2
o2	#*
n0.0001
o5	#^
v3453	#u[954]
n2
o2	#*
n0.0001
o5	#^
v3454	#u[955]
n2
o2	#*
n0.0001
o5	#^
v3455	#u[956]
n2
o2	#*
n0.0001
o5	#^
v3456	#u[957]
n2
o2	#*
n0.0001
o5	#^
v3457	#u[958]
n2
o2	#*
n0.0001
o5	#^
v3458	#u[959]
n2
o2	#*
n0.0001
o5	#^
v3459	#u[960]
n2
o2	#*
n0.0001
o5	#^
v3460	#u[961]
n2
o2	#*
n0.0001
o5	#^
v3461	#u[962]
n2
o2	#*
n0.0001
o5	#^
v3462	#u[963]
n2
o2	#*
n0.0001
o5	#^
v3463	#u[964]
n2
o2	#*
n0.0001
o5	#^
v3464	#u[965]
n2
o2	#*
n0.0001
o5	#^
v3465	#u[966]
n2
o2	#*
n0.0001
o5	#^
v3466	#u[967]
n2
o2	#*
n0.0001
o5	#^
v3467	#u[968]
n2
o2	#*
n0.0001
o5	#^
v3468	#u[969]
n2
o2	#*
n0.0001
o5	#^
v3469	#u[970]
n2
o2	#*
n0.0001
o5	#^
v3470	#u[971]
n2
o2	#*
n0.0001
o5	#^
v3471	#u[972]
n2
o2	#*
n0.0001
o5	#^
v3472	#u[973]
n2
o2	#*
n0.0001
o5	#^
v3473	#u[974]
n2
o2	#*
n0.0001
o5	#^
v3474	#u[975]
n2
o2	#*
n0.0001
o5	#^
v3475	#u[976]
n2
o2	#*
n0.0001
o5	#^
v3476	#u[977]
n2
o2	#*
n0.0001
o5	#^
v3477	#u[978]
n2
o2	#*
n0.0001
o5	#^
v3478	#u[979]
n2
o2	#*
n0.0001
o5	#^
v3479	#u[980]
n2
o2	#*
n0.0001
o5	#^
v3480	#u[981]
n2
o2	#*
n0.0001
o5	#^
v3481	#u[982]
n2
o2	#*
n0.0001
o5	#^
v3482	#u[983]
n2
o2	#*
n0.0001
o5	#^
v3483	#u[984]
n2
o2	#*
n0.0001
o5	#^
v3484	#u[985]
n2
o2	#*
n0.0001
o5	#^
v3485	#u[986]
n2
o2	#*
n0.0001
o5	#^
v3486	#u[987]
n2
o2	#*
n0.0001
o5	#^
v3487	#u[988]
n2
o2	#*
n0.0001
o5	#^
v3488	#u[989]
n2
o2	#*
n0.0001
o5	#^
v3489	#u[990]
n2
o2	#*
n0.0001
o5	#^
v3490	#u[991]
n2
o2	#*
n0.0001
o5	#^
v3491	#u[992]
n2
o2	#*
n0.0001
o5	#^
v3492	#u[993]
n2
o2	#*
n0.0001
o5	#^
v3493	#u[994]
n2
o2	#*
n0.0001
o5	#^
v3494	#u[995]
n2
o2	#*
n0.0001
o5	#^
v3495	#u[996]
n2
o2	#*
n0.0001
o5	#^
v3496	#u[997]
n2
o2	#*
n0.0001
o5	#^
v3497	#u[998]
n2
o2	#*
n0.0001
o5	#^
v3498	#u[999]
n2
o2	#*
n0.0001
o5	#^
v3499	#u[1000]
n2
o2	#*
n0.0001
o5	#^
v3500	#u[1001]
n2
o2	#*
n0.0001
o5	#^
v3501	#u[1002]
n2
o2	#*
n0.0001
o5	#^
v3502	#u[1003]
n2
o2	#*
n0.0001
o5	#^
v3503	#u[1004]
n2
o2	#*
n0.0001
o5	#^
v3504	#u[1005]
n2
o2	#*
n0.0001
o5	#^
v3505	#u[1006]
n2
o2	#*
n0.0001
o5	#^
v3506	#u[1007]
n2
o2	#*
n0.0001
o5	#^
v3507	#u[1008]
n2
o2	#*
n0.0001
o5	#^
v3508	#u[1009]
n2
o2	#*
n0.0001
o5	#^
v3509	#u[1010]
n2
o2	#*
n0.0001
o5	#^
v3510	#u[1011]
n2
o2	#*
n0.0001
o5	#^
v3511	#u[1012]
n2
o2	#*
n0.0001
o5	#^
v3512	#u[1013]
n2
o2	#*
n0.0001
o5	#^
v3513	#u[1014]
n2
o2	#*
n0.0001
o5	#^
v3514	#u[1015]
n2
o2	#*
n0.0001
o5	#^
v3515	#u[1016]
n2
o2	#*
n0.0001
o5	#^
v3516	#u[1017]
n2
o2	#*
n0.0001
o5	#^
v3517	#u[1018]
n2
o2	#*
n0.0001
o5	#^
v3518	#u[1019]
n2
o2	#*
n0.0001
o5	#^
v3519	#u[1020]
n2
o2	#*
n0.0001
o5	#^
v3520	#u[1021]
n2
o2	#*
n0.0001
o5	#^
v3521	#u[1022]
n2
o2	#*
n0.0001
o5	#^
v3522	#u[1023]
n2
o2	#*
n0.0001
o5	#^
v3523	#u[1024]
n2
o2	#*
n0.0001
o5	#^
v3524	#u[1025]
n2
o2	#*
n0.0001
o5	#^
v3525	#u[1026]
n2
o2	#*
n0.0001
o5	#^
v3526	#u[1027]
n2
o2	#*
n0.0001
o5	#^
v3527	#u[1028]
n2
o2	#*
n0.0001
o5	#^
v3528	#u[1029]
n2
o2	#*
n0.0001
o5	#^
v3529	#u[1030]
n2
o2	#*
n0.0001
o5	#^
v3530	#u[1031]
n2
o2	#*
n0.0001
o5	#^
v3531	#u[1032]
n2
o2	#*
n0.0001
o5	#^
v3532	#u[1033]
n2
o2	#*
n0.0001
o5	#^
v3533	#u[1034]
n2
o2	#*
n0.0001
o5	#^
v3534	#u[1035]
n2
o2	#*
n0.0001
o5	#^
v3535	#u[1036]
n2
o2	#*
n0.0001
o5	#^
v3536	#u[1037]
n2
o2	#*
n0.0001
o5	#^
v3537	#u[1038]
n2
o2	#*
n0.0001
o5	#^
v3538	#u[1039]
n2
o2	#*
n0.0001
o5	#^
v3539	#u[1040]
n2
o2	#*
n0.0001
o5	#^
v3540	#u[1041]
n2
o2	#*
n0.0001
o5	#^
v3541	#u[1042]
n2
o2	#*
n0.0001
o5	#^
v3542	#u[1043]
n2
o2	#*
n0.0001
o5	#^
v3543	#u[1044]
n2
o2	#*
n0.0001
o5	#^
v3544	#u[1045]
n2
o2	#*
n0.0001
o5	#^
v3545	#u[1046]
n2
o2	#*
n0.0001
o5	#^
v3546	#u[1047]
n2
o2	#*
n0.0001
o5	#^
v3547	#u[1048]
n2
o2	#*
n0.0001
o5	#^
v3548	#u[1049]
n2
o2	#*
n0.0001
o5	#^
v3549	#u[1050]
n2
o2	#*
n0.0001
o5	#^
v3550	#u[1051]
n2
o2	#*
n0.0001
o5	#^
v3551	#u[1052]
n2
o2	#*
n0.0001
o5	#^
v3552	#u[1053]
n2
o2	#*
n0.0001
o5	#^
v3553	#u[1054]
n2
o2	#*
n0.0001
o5	#^
v3554	#u[1055]
n2
o2	#*
n0.0001
o5	#^
v3555	#u[1056]
n2
o2	#*
n0.0001
o5	#^
v3556	#u[1057]
n2
o2	#*
n0.0001
o5	#^
v3557	#u[1058]
n2
o2	#*
n0.0001
o5	#^
v3558	#u[1059]
n2
o2	#*
n0.0001
o5	#^
v3559	#u[1060]
n2
o2	#*
n0.0001
o5	#^
v3560	#u[1061]
n2
o2	#*
n0.0001
o5	#^
v3561	#u[1062]
n2
o2	#*
n0.0001
o5	#^
v3562	#u[1063]
n2
o2	#*
n0.0001
o5	#^
v3563	#u[1064]
n2
o2	#*
n0.0001
o5	#^
v3564	#u[1065]
n2
o2	#*
n0.0001
o5	#^
v3565	#u[1066]
n2
o2	#*
n0.0001
o5	#^
v3566	#u[1067]
n2
o2	#*
n0.0001
o5	#^
v3567	#u[1068]
n2
o2	#*
n0.0001
o5	#^
v3568	#u[1069]
n2
o2	#*
n0.0001
o5	#^
v3569	#u[1070]
n2
o2	#*
n0.0001
o5	#^
v3570	#u[1071]
n2
o2	#*
n0.0001
o5	#^
v3571	#u[1072]
n2
o2	#*
n0.0001
o5	#^
v3572	#u[1073]
n2
o2	#*
n0.0001
o5	#^
v3573	#u[1074]
n2
o2	#*
n0.0001
o5	#^
v3574	#u[1075]
n2
o2	#*
n0.0001
o5	#^
v3575	#u[1076]
n2
o2	#*
n0.0001
o5	#^
v3576	#u[1077]
n2
o2	#*
n0.0001
o5	#^
v3577	#u[1078]
n2
o2	#*
n0.0001
o5	#^
v3578	#u[1079]
n2
o2	#*
n0.0001
o5	#^
v3579	#u[1080]
n2
o2	#*
n0.0001
o5	#^
v3580	#u[1081]
n2
o2	#*
n0.0001
o5	#^
v3581	#u[1082]
n2
o2	#*
n0.0001
o5	#^
v3582	#u[1083]
n2
o2	#*
n0.0001
o5	#^
v3583	#u[1084]
n2
o2	#*
n0.0001
o5	#^
v3584	#u[1085]
n2
o2	#*
n0.0001
o5	#^
v3585	#u[1086]
n2
o2	#*
n0.0001
o5	#^
v3586	#u[1087]
n2
o2	#*
n0.0001
o5	#^
v3587	#u[1088]
n2
o2	#*
n0.0001
o5	#^
v3588	#u[1089]
n2
o2	#*
n0.0001
o5	#^
v3589	#u[1090]
n2
o2	#*
n0.0001
o5	#^
v3590	#u[1091]
n2
o2	#*
n0.0001
o5	#^
v3591	#u[1092]
n2
o2	#*
n0.0001
o5	#^
v3592	#u[1093]
n2
o2	#*
n0.0001
o5	#^
v3593	#u[1094]
n2
o2	#*
n0.0001
o5	#^
v3594	#u[1095]
n2
o2	#*
n0.0001
o5	#^
v3595	#u[1096]
n2
o2	#*
n0.0001
o5	#^
v3596	#u[1097]
n2
o2	#*
n0.0001
o5	#^
v3597	#u[1098]
n2
o2	#*
n0.0001
o5	#^
v3598	#u[1099]
n2
o2	#*
n0.0001
o5	#^
v3599	#u[1100]
n2
o2	#*
n0.0001
o5	#^
v3600	#u[1101]
n2
o2	#*
n0.0001
o5	#^
v3601	#u[1102]
n2
o2	#*
n0.0001
o5	#^
v3602	#u[1103]
n2
o2	#*
n0.0001
o5	#^
v3603	#u[1104]
n2
o2	#*
n0.0001
o5	#^
v3604	#u[1105]
n2
o2	#*
n0.0001
o5	#^
v3605	#u[1106]
n2
o2	#*
n0.0001
o5	#^
v3606	#u[1107]
n2
o2	#*
n0.0001
o5	#^
v3607	#u[1108]
n2
o2	#*
n0.0001
o5	#^
v3608	#u[1109]
n2
o2	#*
n0.0001
o5	#^
v3609	#u[1110]
n2
o2	#*
n0.0001
o5	#^
v3610	#u[1111]
n2
o2	#*
n0.0001
o5	#^
v3611	#u[1112]
n2
o2	#*
n0.0001
o5	#^
v3612	#u[1113]
n2
o2	#*
n0.0001
o5	#^
v3613	#u[1114]
n2
o2	#*
n0.0001
o5	#^
v3614	#u[1115]
n2
o2	#*
n0.0001
o5	#^
v3615	#u[1116]
n2
o2	#*
n0.0001
o5	#^
v3616	#u[1117]
n2
o2	#*
n0.0001
o5	#^
v3617	#u[1118]
n2
o2	#*
n0.0001
o5	#^
v3618	#u[1119]
n2
o2	#*
n0.0001
o5	#^
v3619	#u[1120]
n2
o2	#*
n0.0001
o5	#^
v3620	#u[1121]
n2
o2	#*
n0.0001
o5	#^
v3621	#u[1122]
n2
o2	#*
n0.0001
o5	#^
v3622	#u[1123]
n2
o2	#*
n0.0001
o5	#^
v3623	#u[1124]
n2
o2	#*
n0.0001
o5	#^
v3624	#u[1125]
n2
o2	#*
n0.0001
o5	#^
v3625	#u[1126]
n2
o2	#*
n0.0001
o5	#^
v3626	#u[1127]
n2
o2	#*
n0.0001
o5	#^
v3627	#u[1128]
n2
o2	#*
n0.0001
o5	#^
v3628	#u[1129]
n2
o2	#*
n0.0001
o5	#^
v3629	#u[1130]
n2
o2	#*
n0.0001
o5	#^
v3630	#u[1131]
n2
o2	#*
n0.0001
o5	#^
v3631	#u[1132]
n2
o2	#*
n0.0001
o5	#^
v3632	#u[1133]
n2
o2	#*
n0.0001
o5	#^
v3633	#u[1134]
n2
o2	#*
n0.0001
o5	#^
v3634	#u[1135]
n2
o2	#*
n0.0001
o5	#^
v3635	#u[1136]
n2
o2	#*
n0.0001
o5	#^
v3636	#u[1137]
n2
o2	#*
n0.0001
o5	#^
v3637	#u[1138]
n2
o2	#*
n0.0001
o5	#^
v3638	#u[1139]
n2
o2	#*
n0.0001
o5	#^
v3639	#u[1140]
n2
o2	#*
n0.0001
o5	#^
v3640	#u[1141]
n2
o2	#*
n0.0001
o5	#^
v3641	#u[1142]
n2
o2	#*
n0.0001
o5	#^
v3642	#u[1143]
n2
o2	#*
n0.0001
o5	#^
v3643	#u[1144]
n2
o2	#*
n0.0001
o5	#^
v3644	#u[1145]
n2
o2	#*
n0.0001
o5	#^
v3645	#u[1146]
n2
o2	#*
n0.0001
o5	#^
v3646	#u[1147]
n2
o2	#*
n0.0001
o5	#^
v3647	#u[1148]
n2
o2	#*
n0.0001
o5	#^
v3648	#u[1149]
n2
o2	#*
n0.0001
o5	#^
v3649	#u[1150]
n2
o2	#*
n0.0001
o5	#^
v3650	#u[1151]
n2
o2	#*
n0.0001
o5	#^
v3651	#u[1152]
n2
o2	#*
n0.0001
o5	#^
v3652	#u[1153]
n2
o2	#*
n0.0001
o5	#^
v3653	#u[1154]
n2
o2	#*
n0.0001
o5	#^
v3654	#u[1155]
n2
o2	#*
n0.0001
o5	#^
v3655	#u[1156]
n2
o2	#*
n0.0001
o5	#^
v3656	#u[1157]
n2
o2	#*
n0.0001
o5	#^
v3657	#u[1158]
n2
o2	#*
n0.0001
o5	#^
v3658	#u[1159]
n2
o2	#*
n0.0001
o5	#^
v3659	#u[1160]
n2
o2	#*
n0.0001
o5	#^
v3660	#u[1161]
n2
o2	#*
n0.0001
o5	#^
v3661	#u[1162]
n2
o2	#*
n0.0001
o5	#^
v3662	#u[1163]
n2
o2	#*
n0.0001
o5	#^
v3663	#u[1164]
n2
o2	#*
n0.0001
o5	#^
v3664	#u[1165]
n2
o2	#*
n0.0001
o5	#^
v3665	#u[1166]
n2
o2	#*
n0.0001
o5	#^
v3666	#u[1167]
n2
o2	#*
n0.0001
o5	#^
v3667	#u[1168]
n2
o2	#*
n0.0001
o5	#^
v3668	#u[1169]
n2
o2	#*
n0.0001
o5	#^
v3669	#u[1170]
n2
o2	#*
n0.0001
o5	#^
v3670	#u[1171]
n2
o2	#*
n0.0001
o5	#^
v3671	#u[1172]
n2
o2	#*
n0.0001
o5	#^
v3672	#u[1173]
n2
o2	#*
n0.0001
o5	#^
v3673	#u[1174]
n2
o2	#*
n0.0001
o5	#^
v3674	#u[1175]
n2
o2	#*
n0.0001
o5	#^
v3675	#u[1176]
n2
o2	#*
n0.0001
o5	#^
v3676	#u[1177]
n2
o2	#*
n0.0001
o5	#^
v3677	#u[1178]
n2
o2	#*
n0.0001
o5	#^
v3678	#u[1179]
n2
o2	#*
n0.0001
o5	#^
v3679	#u[1180]
n2
o2	#*
n0.0001
o5	#^
v3680	#u[1181]
n2
o2	#*
n0.0001
o5	#^
v3681	#u[1182]
n2
o2	#*
n0.0001
o5	#^
v3682	#u[1183]
n2
o2	#*
n0.0001
o5	#^
v3683	#u[1184]
n2
o2	#*
n0.0001
o5	#^
v3684	#u[1185]
n2
o2	#*
n0.0001
o5	#^
v3685	#u[1186]
n2
o2	#*
n0.0001
o5	#^
v3686	#u[1187]
n2
o2	#*
n0.0001
o5	#^
v3687	#u[1188]
n2
o2	#*
n0.0001
o5	#^
v3688	#u[1189]
n2
o2	#*
n0.0001
o5	#^
v3689	#u[1190]
n2
o2	#*
n0.0001
o5	#^
v3690	#u[1191]
n2
o2	#*
n0.0001
o5	#^
v3691	#u[1192]
n2
o2	#*
n0.0001
o5	#^
v3692	#u[1193]
n2
o2	#*
n0.0001
o5	#^
v3693	#u[1194]
n2
o2	#*
n0.0001
o5	#^
v3694	#u[1195]
n2
o2	#*
n0.0001
o5	#^
v3695	#u[1196]
n2
o2	#*
n0.0001
o5	#^
v3696	#u[1197]
n2
o2	#*
n0.0001
o5	#^
v3697	#u[1198]
n2
o2	#*
n0.0001
o5	#^
v3698	#u[1199]
n2
o2	#*
n0.0001
o5	#^
v3699	#u[1200]
n2
o2	#*
n0.0001
o5	#^
v3700	#u[1201]
n2
o2	#*
n0.0001
o5	#^
v3701	#u[1202]
n2
o2	#*
n0.0001
o5	#^
v3702	#u[1203]
n2
o2	#*
n0.0001
o5	#^
v3703	#u[1204]
n2
o2	#*
n0.0001
o5	#^
v3704	#u[1205]
n2
o2	#*
n0.0001
o5	#^
v3705	#u[1206]
n2
o2	#*
n0.0001
o5	#^
v3706	#u[1207]
n2
o2	#*
n0.0001
o5	#^
v3707	#u[1208]
n2
o2	#*
n0.0001
o5	#^
v3708	#u[1209]
n2
o2	#*
n0.0001
o5	#^
v3709	#u[1210]
n2
o2	#*
n0.0001
o5	#^
v3710	#u[1211]
n2
o2	#*
n0.0001
o5	#^
v3711	#u[1212]
n2
o2	#*
n0.0001
o5	#^
v3712	#u[1213]
n2
o2	#*
n0.0001
o5	#^
v3713	#u[1214]
n2
o2	#*
n0.0001
o5	#^
v3714	#u[1215]
n2
o2	#*
n0.0001
o5	#^
v3715	#u[1216]
n2
o2	#*
n0.0001
o5	#^
v3716	#u[1217]
n2
o2	#*
n0.0001
o5	#^
v3717	#u[1218]
n2
o2	#*
n0.0001
o5	#^
v3718	#u[1219]
n2
o2	#*
n0.0001
o5	#^
v3719	#u[1220]
n2
o2	#*
n0.0001
o5	#^
v3720	#u[1221]
n2
o2	#*
n0.0001
o5	#^
v3721	#u[1222]
n2
o2	#*
n0.0001
o5	#^
v3722	#u[1223]
n2
o2	#*
n0.0001
o5	#^
v3723	#u[1224]
n2
o2	#*
n0.0001
o5	#^
v3724	#u[1225]
n2
o2	#*
n0.0001
o5	#^
v3725	#u[1226]
n2
o2	#*
n0.0001
o5	#^
v3726	#u[1227]
n2
o2	#*
n0.0001
o5	#^
v3727	#u[1228]
n2
o2	#*
n0.0001
o5	#^
v3728	#u[1229]
n2
o2	#*
n0.0001
o5	#^
v3729	#u[1230]
n2
o2	#*
n0.0001
o5	#^
v3730	#u[1231]
n2
o2	#*
n0.0001
o5	#^
v3731	#u[1232]
n2
o2	#*
n0.0001
o5	#^
v3732	#u[1233]
n2
o2	#*
n0.0001
o5	#^
v3733	#u[1234]
n2
o2	#*
n0.0001
o5	#^
v3734	#u[1235]
n2
o2	#*
n0.0001
o5	#^
v3735	#u[1236]
n2
o2	#*
n0.0001
o5	#^
v3736	#u[1237]
n2
o2	#*
n0.0001
o5	#^
v3737	#u[1238]
n2
o2	#*
n0.0001
o5	#^
v3738	#u[1239]
n2
o2	#*
n0.0001
o5	#^
v3739	#u[1240]
n2
o2	#*
n0.0001
o5	#^
v3740	#u[1241]
n2
o2	#*
n0.0001
o5	#^
v3741	#u[1242]
n2
o2	#*
n0.0001
o5	#^
v3742	#u[1243]
n2
o2	#*
n0.0001
o5	#^
v3743	#u[1244]
n2
o2	#*
n0.0001
o5	#^
v3744	#u[1245]
n2
o2	#*
n0.0001
o5	#^
v3745	#u[1246]
n2
o2	#*
n0.0001
o5	#^
v3746	#u[1247]
n2
o2	#*
n0.0001
o5	#^
v3747	#u[1248]
n2
o2	#*
n0.0001
o5	#^
v3748	#u[1249]
n2
o2	#*
n0.0001
o5	#^
v3749	#u[1250]
n2
o2	#*
n0.0001
o5	#^
v3750	#u[1251]
n2
o2	#*
n0.0001
o5	#^
v3751	#u[1252]
n2
o2	#*
n0.0001
o5	#^
v3752	#u[1253]
n2
o2	#*
n0.0001
o5	#^
v3753	#u[1254]
n2
o2	#*
n0.0001
o5	#^
v3754	#u[1255]
n2
o2	#*
n0.0001
o5	#^
v3755	#u[1256]
n2
o2	#*
n0.0001
o5	#^
v3756	#u[1257]
n2
o2	#*
n0.0001
o5	#^
v3757	#u[1258]
n2
o2	#*
n0.0001
o5	#^
v3758	#u[1259]
n2
o2	#*
n0.0001
o5	#^
v3759	#u[1260]
n2
o2	#*
n0.0001
o5	#^
v3760	#u[1261]
n2
o2	#*
n0.0001
o5	#^
v3761	#u[1262]
n2
o2	#*
n0.0001
o5	#^
v3762	#u[1263]
n2
o2	#*
n0.0001
o5	#^
v3763	#u[1264]
n2
o2	#*
n0.0001
o5	#^
v3764	#u[1265]
n2
o2	#*
n0.0001
o5	#^
v3765	#u[1266]
n2
o2	#*
n0.0001
o5	#^
v3766	#u[1267]
n2
o2	#*
n0.0001
o5	#^
v3767	#u[1268]
n2
o2	#*
n0.0001
o5	#^
v3768	#u[1269]
n2
o2	#*
n0.0001
o5	#^
v3769	#u[1270]
n2
o2	#*
n0.0001
o5	#^
v3770	#u[1271]
n2
o2	#*
n0.0001
o5	#^
v3771	#u[1272]
n2
o2	#*
n0.0001
o5	#^
v3772	#u[1273]
n2
o2	#*
n0.0001
o5	#^
v3773	#u[1274]
n2
o2	#*
n0.0001
o5	#^
v3774	#u[1275]
n2
o2	#*
n0.0001
o5	#^
v3775	#u[1276]
n2
o2	#*
n0.0001
o5	#^
v3776	#u[1277]
n2
o2	#*
n0.0001
o5	#^
v3777	#u[1278]
n2
o2	#*
n0.0001
o5	#^
v3778	#u[1279]
n2
o2	#*
n0.0001
o5	#^
v3779	#u[1280]
n2
o2	#*
n0.0001
o5	#^
v3780	#u[1281]
n2
o2	#*
n0.0001
o5	#^
v3781	#u[1282]
n2
o2	#*
n0.0001
o5	#^
v3782	#u[1283]
n2
o2	#*
n0.0001
o5	#^
v3783	#u[1284]
n2
o2	#*
n0.0001
o5	#^
v3784	#u[1285]
n2
o2	#*
n0.0001
o5	#^
v3785	#u[1286]
n2
o2	#*
n0.0001
o5	#^
v3786	#u[1287]
n2
o2	#*
n0.0001
o5	#^
v3787	#u[1288]
n2
o2	#*
n0.0001
o5	#^
v3788	#u[1289]
n2
o2	#*
n0.0001
o5	#^
v3789	#u[1290]
n2
o2	#*
n0.0001
o5	#^
v3790	#u[1291]
n2
o2	#*
n0.0001
o5	#^
v3791	#u[1292]
n2
o2	#*
n0.0001
o5	#^
v3792	#u[1293]
n2
o2	#*
n0.0001
o5	#^
v3793	#u[1294]
n2
o2	#*
n0.0001
o5	#^
v3794	#u[1295]
n2
o2	#*
n0.0001
o5	#^
v3795	#u[1296]
n2
o2	#*
n0.0001
o5	#^
v3796	#u[1297]
n2
o2	#*
n0.0001
o5	#^
v3797	#u[1298]
n2
o2	#*
n0.0001
o5	#^
v3798	#u[1299]
n2
o2	#*
n0.0001
o5	#^
v3799	#u[1300]
n2
o2	#*
n0.0001
o5	#^
v3800	#u[1301]
n2
o2	#*
n0.0001
o5	#^
v3801	#u[1302]
n2
o2	#*
n0.0001
o5	#^
v3802	#u[1303]
n2
o2	#*
n0.0001
o5	#^
v3803	#u[1304]
n2
o2	#*
n0.0001
o5	#^
v3804	#u[1305]
n2
o2	#*
n0.0001
o5	#^
v3805	#u[1306]
n2
o2	#*
n0.0001
o5	#^
v3806	#u[1307]
n2
o2	#*
n0.0001
o5	#^
v3807	#u[1308]
n2
o2	#*
n0.0001
o5	#^
v3808	#u[1309]
n2
o2	#*
n0.0001
o5	#^
v3809	#u[1310]
n2
o2	#*
n0.0001
o5	#^
v3810	#u[1311]
n2
o2	#*
n0.0001
o5	#^
v3811	#u[1312]
n2
o2	#*
n0.0001
o5	#^
v3812	#u[1313]
n2
o2	#*
n0.0001
o5	#^
v3813	#u[1314]
n2
o2	#*
n0.0001
o5	#^
v3814	#u[1315]
n2
o2	#*
n0.0001
o5	#^
v3815	#u[1316]
n2
o2	#*
n0.0001
o5	#^
v3816	#u[1317]
n2
o2	#*
n0.0001
o5	#^
v3817	#u[1318]
n2
o2	#*
n0.0001
o5	#^
v3818	#u[1319]
n2
o2	#*
n0.0001
o5	#^
v3819	#u[1320]
n2
o2	#*
n0.0001
o5	#^
v3820	#u[1321]
n2
o2	#*
n0.0001
o5	#^
v3821	#u[1322]
n2
o2	#*
n0.0001
o5	#^
v3822	#u[1323]
n2
o2	#*
n0.0001
o5	#^
v3823	#u[1324]
n2
o2	#*
n0.0001
o5	#^
v3824	#u[1325]
n2
o2	#*
n0.0001
o5	#^
v3825	#u[1326]
n2
o2	#*
n0.0001
o5	#^
v3826	#u[1327]
n2
o2	#*
n0.0001
o5	#^
v3827	#u[1328]
n2
o2	#*
n0.0001
o5	#^
v3828	#u[1329]
n2
o2	#*
n0.0001
o5	#^
v3829	#u[1330]
n2
o2	#*
n0.0001
o5	#^
v3830	#u[1331]
n2
o2	#*
n0.0001
o5	#^
v3831	#u[1332]
n2
o2	#*
n0.0001
o5	#^
v3832	#u[1333]
n2
o2	#*
n0.0001
o5	#^
v3833	#u[1334]
n2
o2	#*
n0.0001
o5	#^
v3834	#u[1335]
n2
o2	#*
n0.0001
o5	#^
v3835	#u[1336]
n2
o2	#*
n0.0001
o5	#^
v3836	#u[1337]
n2
o2	#*
n0.0001
o5	#^
v3837	#u[1338]
n2
o2	#*
n0.0001
o5	#^
v3838	#u[1339]
n2
o2	#*
n0.0001
o5	#^
v3839	#u[1340]
n2
o2	#*
n0.0001
o5	#^
v3840	#u[1341]
n2
o2	#*
n0.0001
o5	#^
v3841	#u[1342]
n2
o2	#*
n0.0001
o5	#^
v3842	#u[1343]
n2
o2	#*
n0.0001
o5	#^
v3843	#u[1344]
n2
o2	#*
n0.0001
o5	#^
v3844	#u[1345]
n2
o2	#*
n0.0001
o5	#^
v3845	#u[1346]
n2
o2	#*
n0.0001
o5	#^
v3846	#u[1347]
n2
o2	#*
n0.0001
o5	#^
v3847	#u[1348]
n2
o2	#*
n0.0001
o5	#^
v3848	#u[1349]
n2
o2	#*
n0.0001
o5	#^
v3849	#u[1350]
n2
o2	#*
n0.0001
o5	#^
v3850	#u[1351]
n2
o2	#*
n0.0001
o5	#^
v3851	#u[1352]
n2
o2	#*
n0.0001
o5	#^
v3852	#u[1353]
n2
o2	#*
n0.0001
o5	#^
v3853	#u[1354]
n2
o2	#*
n0.0001
o5	#^
v3854	#u[1355]
n2
o2	#*
n0.0001
o5	#^
v3855	#u[1356]
n2
o2	#*
n0.0001
o5	#^
v3856	#u[1357]
n2
o2	#*
n0.0001
o5	#^
v3857	#u[1358]
n2
o2	#*
n0.0001
o5	#^
v3858	#u[1359]
n2
o2	#*
n0.0001
o5	#^
v3859	#u[1360]
n2
o2	#*
n0.0001
o5	#^
v3860	#u[1361]
n2
o2	#*
n0.0001
o5	#^
v3861	#u[1362]
n2
o2	#*
n0.0001
o5	#^
v3862	#u[1363]
n2
o2	#*
n0.0001
o5	#^
v3863	#u[1364]
n2
o2	#*
n0.0001
o5	#^
v3864	#u[1365]
n2
o2	#*
n0.0001
o5	#^
v3865	#u[1366]
n2
o2	#*
n0.0001
o5	#^
v3866	#u[1367]
n2
o2	#*
n0.0001
o5	#^
v3867	#u[1368]
n2
o2	#*
n0.0001
o5	#^
v3868	#u[1369]
n2
o2	#*
n0.0001
o5	#^
v3869	#u[1370]
n2
o2	#*
n0.0001
o5	#^
v3870	#u[1371]
n2
o2	#*
n0.0001
o5	#^
v3871	#u[1372]
n2
o2	#*
n0.0001
o5	#^
v3872	#u[1373]
n2
o2	#*
n0.0001
o5	#^
v3873	#u[1374]
n2
o2	#*
n0.0001
o5	#^
v3874	#u[1375]
n2
o2	#*
n0.0001
o5	#^
v3875	#u[1376]
n2
o2	#*
n0.0001
o5	#^
v3876	#u[1377]
n2
o2	#*
n0.0001
o5	#^
v3877	#u[1378]
n2
o2	#*
n0.0001
o5	#^
v3878	#u[1379]
n2
o2	#*
n0.0001
o5	#^
v3879	#u[1380]
n2
o2	#*
n0.0001
o5	#^
v3880	#u[1381]
n2
o2	#*
n0.0001
o5	#^
v3881	#u[1382]
n2
o2	#*
n0.0001
o5	#^
v3882	#u[1383]
n2
o2	#*
n0.0001
o5	#^
v3883	#u[1384]
n2
o2	#*
n0.0001
o5	#^
v3884	#u[1385]
n2
o2	#*
n0.0001
o5	#^
v3885	#u[1386]
n2
o2	#*
n0.0001
o5	#^
v3886	#u[1387]
n2
o2	#*
n0.0001
o5	#^
v3887	#u[1388]
n2
o2	#*
n0.0001
o5	#^
v3888	#u[1389]
n2
o2	#*
n0.0001
o5	#^
v3889	#u[1390]
n2
o2	#*
n0.0001
o5	#^
v3890	#u[1391]
n2
o2	#*
n0.0001
o5	#^
v3891	#u[1392]
n2
o2	#*
n0.0001
o5	#^
v3892	#u[1393]
n2
o2	#*
n0.0001
o5	#^
v3893	#u[1394]
n2
o2	#*
n0.0001
o5	#^
v3894	#u[1395]
n2
o2	#*
n0.0001
o5	#^
v3895	#u[1396]
n2
o2	#*
n0.0001
o5	#^
v3896	#u[1397]
n2
o2	#*
n0.0001
o5	#^
v3897	#u[1398]
n2
o2	#*
n0.0001
o5	#^
v3898	#u[1399]
n2
o2	#*
n0.0001
o5	#^
v3899	#u[1400]
n2
o2	#*
n0.0001
o5	#^
v3900	#u[1401]
n2
o2	#*
n0.0001
o5	#^
v3901	#u[1402]
n2
o2	#*
n0.0001
o5	#^
v3902	#u[1403]
n2
o2	#*
n0.0001
o5	#^
v3903	#u[1404]
n2
o2	#*
n0.0001
o5	#^
v3904	#u[1405]
n2
o2	#*
n0.0001
o5	#^
v3905	#u[1406]
n2
o2	#*
n0.0001
o5	#^
v3906	#u[1407]
n2
o2	#*
n0.0001
o5	#^
v3907	#u[1408]
n2
o2	#*
n0.0001
o5	#^
v3908	#u[1409]
n2
o2	#*
n0.0001
o5	#^
v3909	#u[1410]
n2
o2	#*
n0.0001
o5	#^
v3910	#u[1411]
n2
o2	#*
n0.0001
o5	#^
v3911	#u[1412]
n2
o2	#*
n0.0001
o5	#^
v3912	#u[1413]
n2
o2	#*
n0.0001
o5	#^
v3913	#u[1414]
n2
o2	#*
n0.0001
o5	#^
v3914	#u[1415]
n2
o2	#*
n0.0001
o5	#^
v3915	#u[1416]
n2
o2	#*
n0.0001
o5	#^
v3916	#u[1417]
n2
o2	#*
n0.0001
o5	#^
v3917	#u[1418]
n2
o2	#*
n0.0001
o5	#^
v3918	#u[1419]
n2
o2	#*
n0.0001
o5	#^
v3919	#u[1420]
n2
o2	#*
n0.0001
o5	#^
v3920	#u[1421]
n2
o2	#*
n0.0001
o5	#^
v3921	#u[1422]
n2
o2	#*
n0.0001
o5	#^
v3922	#u[1423]
n2
o2	#*
n0.0001
o5	#^
v3923	#u[1424]
n2
o2	#*
n0.0001
o5	#^
v3924	#u[1425]
n2
o2	#*
n0.0001
o5	#^
v3925	#u[1426]
n2
o2	#*
n0.0001
o5	#^
v3926	#u[1427]
n2
o2	#*
n0.0001
o5	#^
v3927	#u[1428]
n2
o2	#*
n0.0001
o5	#^
v3928	#u[1429]
n2
o2	#*
n0.0001
o5	#^
v3929	#u[1430]
n2
o2	#*
n0.0001
o5	#^
v3930	#u[1431]
n2
o2	#*
n0.0001
o5	#^
v3931	#u[1432]
n2
o2	#*
n0.0001
o5	#^
v3932	#u[1433]
n2
o2	#*
n0.0001
o5	#^
v3933	#u[1434]
n2
o2	#*
n0.0001
o5	#^
v3934	#u[1435]
n2
o2	#*
n0.0001
o5	#^
v3935	#u[1436]
n2
o2	#*
n0.0001
o5	#^
v3936	#u[1437]
n2
o2	#*
n0.0001
o5	#^
v3937	#u[1438]
n2
o2	#*
n0.0001
o5	#^
v3938	#u[1439]
n2
o2	#*
n0.0001
o5	#^
v3939	#u[1440]
n2
o2	#*
n0.0001
o5	#^
v3940	#u[1441]
n2
o2	#*
n0.0001
o5	#^
v3941	#u[1442]
n2
o2	#*
n0.0001
o5	#^
v3942	#u[1443]
n2
o2	#*
n0.0001
o5	#^
v3943	#u[1444]
n2
o2	#*
n0.0001
o5	#^
v3944	#u[1445]
n2
o2	#*
n0.0001
o5	#^
v3945	#u[1446]
n2
o2	#*
n0.0001
o5	#^
v3946	#u[1447]
n2
o2	#*
n0.0001
o5	#^
v3947	#u[1448]
n2
o2	#*
n0.0001
o5	#^
v3948	#u[1449]
n2
o2	#*
n0.0001
o5	#^
v3949	#u[1450]
n2
o2	#*
n0.0001
o5	#^
v3950	#u[1451]
n2
o2	#*
n0.0001
o5	#^
v3951	#u[1452]
n2
o2	#*
n0.0001
o5	#^
v3952	#u[1453]
n2
o2	#*
n0.0001
o5	#^
v3953	#u[1454]
n2
o2	#*
n0.0001
o5	#^
v3954	#u[1455]
n2
o2	#*
n0.0001
o5	#^
v3955	#u[1456]
n2
o2	#*
n0.0001
o5	#^
v3956	#u[1457]
n2
o2	#*
n0.0001
o5	#^
v3957	#u[1458]
n2
o2	#*
n0.0001
o5	#^
v3958	#u[1459]
n2
o2	#*
n0.0001
o5	#^
v3959	#u[1460]
n2
o2	#*
n0.0001
o5	#^
v3960	#u[1461]
n2
o2	#*
n0.0001
o5	#^
v3961	#u[1462]
n2
o2	#*
n0.0001
o5	#^
v3962	#u[1463]
n2
o2	#*
n0.0001
o5	#^
v3963	#u[1464]
n2
o2	#*
n0.0001
o5	#^
v3964	#u[1465]
n2
o2	#*
n0.0001
o5	#^
v3965	#u[1466]
n2
o2	#*
n0.0001
o5	#^
v3966	#u[1467]
n2
o2	#*
n0.0001
o5	#^
v3967	#u[1468]
n2
o2	#*
n0.0001
o5	#^
v3968	#u[1469]
n2
o2	#*
n0.0001
o5	#^
v3969	#u[1470]
n2
o2	#*
n0.0001
o5	#^
v3970	#u[1471]
n2
o2	#*
n0.0001
o5	#^
v3971	#u[1472]
n2
o2	#*
n0.0001
o5	#^
v3972	#u[1473]
n2
o2	#*
n0.0001
o5	#^
v3973	#u[1474]
n2
o2	#*
n0.0001
o5	#^
v3974	#u[1475]
n2
o2	#*
n0.0001
o5	#^
v3975	#u[1476]
n2
o2	#*
n0.0001
o5	#^
v3976	#u[1477]
n2
o2	#*
n0.0001
o5	#^
v3977	#u[1478]
n2
o2	#*
n0.0001
o5	#^
v3978	#u[1479]
n2
o2	#*
n0.0001
o5	#^
v3979	#u[1480]
n2
o2	#*
n0.0001
o5	#^
v3980	#u[1481]
n2
o2	#*
n0.0001
o5	#^
v3981	#u[1482]
n2
o2	#*
n0.0001
o5	#^
v3982	#u[1483]
n2
o2	#*
n0.0001
o5	#^
v3983	#u[1484]
n2
o2	#*
n0.0001
o5	#^
v3984	#u[1485]
n2
o2	#*
n0.0001
o5	#^
v3985	#u[1486]
n2
o2	#*
n0.0001
o5	#^
v3986	#u[1487]
n2
o2	#*
n0.0001
o5	#^
v3987	#u[1488]
n2
o2	#*
n0.0001
o5	#^
v3988	#u[1489]
n2
o2	#*
n0.0001
o5	#^
v3989	#u[1490]
n2
o2	#*
n0.0001
o5	#^
v3990	#u[1491]
n2
o2	#*
n0.0001
o5	#^
v3991	#u[1492]
n2
o2	#*
n0.0001
o5	#^
v3992	#u[1493]
n2
o2	#*
n0.0001
o5	#^
v3993	#u[1494]
n2
o2	#*
n0.0001
o5	#^
v3994	#u[1495]
n2
o2	#*
n0.0001
o5	#^
v3995	#u[1496]
n2
o2	#*
n0.0001
o5	#^
v3996	#u[1497]
n2
o2	#*
n0.0001
o5	#^
v3997	#u[1498]
n2
o2	#*
n0.0001
o5	#^
v3998	#u[1499]
n2
o2	#*
n0.0001
o5	#^
v3999	#u[1500]
n2
o2	#*
n0.0001
o5	#^
v4000	#u[1501]
n2
o2	#*
n0.0001
o5	#^
v4001	#u[1502]
n2
o2	#*
n0.0001
o5	#^
v4002	#u[1503]
n2
o2	#*
n0.0001
o5	#^
v4003	#u[1504]
n2
o2	#*
n0.0001
o5	#^
v4004	#u[1505]
n2
o2	#*
n0.0001
o5	#^
v4005	#u[1506]
n2
o2	#*
n0.0001
o5	#^
v4006	#u[1507]
n2
o2	#*
n0.0001
o5	#^
v4007	#u[1508]
n2
o2	#*
n0.0001
o5	#^
v4008	#u[1509]
n2
o2	#*
n0.0001
o5	#^
v4009	#u[1510]
n2
o2	#*
n0.0001
o5	#^
v4010	#u[1511]
n2
o2	#*
n0.0001
o5	#^
v4011	#u[1512]
n2
o2	#*
n0.0001
o5	#^
v4012	#u[1513]
n2
o2	#*
n0.0001
o5	#^
v4013	#u[1514]
n2
o2	#*
n0.0001
o5	#^
v4014	#u[1515]
n2
o2	#*
n0.0001
o5	#^
v4015	#u[1516]
n2
o2	#*
n0.0001
o5	#^
v4016	#u[1517]
n2
o2	#*
n0.0001
o5	#^
v4017	#u[1518]
n2
o2	#*
n0.0001
o5	#^
v4018	#u[1519]
n2
o2	#*
n0.0001
o5	#^
v4019	#u[1520]
n2
o2	#*
n0.0001
o5	#^
v4020	#u[1521]
n2
o2	#*
n0.0001
o5	#^
v4021	#u[1522]
n2
o2	#*
n0.0001
o5	#^
v4022	#u[1523]
n2
o2	#*
n0.0001
o5	#^
v4023	#u[1524]
n2
o2	#*
n0.0001
o5	#^
v4024	#u[1525]
n2
o2	#*
n0.0001
o5	#^
v4025	#u[1526]
n2
o2	#*
n0.0001
o5	#^
v4026	#u[1527]
n2
o2	#*
n0.0001
o5	#^
v4027	#u[1528]
n2
o2	#*
n0.0001
o5	#^
v4028	#u[1529]
n2
o2	#*
n0.0001
o5	#^
v4029	#u[1530]
n2
o2	#*
n0.0001
o5	#^
v4030	#u[1531]
n2
o2	#*
n0.0001
o5	#^
v4031	#u[1532]
n2
o2	#*
n0.0001
o5	#^
v4032	#u[1533]
n2
o2	#*
n0.0001
o5	#^
v4033	#u[1534]
n2
o2	#*
n0.0001
o5	#^
v4034	#u[1535]
n2
o2	#*
n0.0001
o5	#^
v4035	#u[1536]
n2
o2	#*
n0.0001
o5	#^
v4036	#u[1537]
n2
o2	#*
n0.0001
o5	#^
v4037	#u[1538]
n2
o2	#*
n0.0001
o5	#^
v4038	#u[1539]
n2
o2	#*
n0.0001
o5	#^
v4039	#u[1540]
n2
o2	#*
n0.0001
o5	#^
v4040	#u[1541]
n2
o2	#*
n0.0001
o5	#^
v4041	#u[1542]
n2
o2	#*
n0.0001
o5	#^
v4042	#u[1543]
n2
o2	#*
n0.0001
o5	#^
v4043	#u[1544]
n2
o2	#*
n0.0001
o5	#^
v4044	#u[1545]
n2
o2	#*
n0.0001
o5	#^
v4045	#u[1546]
n2
o2	#*
n0.0001
o5	#^
v4046	#u[1547]
n2
o2	#*
n0.0001
o5	#^
v4047	#u[1548]
n2
o2	#*
n0.0001
o5	#^
v4048	#u[1549]
n2
o2	#*
n0.0001
o5	#^
v4049	#u[1550]
n2
o2	#*
n0.0001
o5	#^
v4050	#u[1551]
n2
o2	#*
n0.0001
o5	#^
v4051	#u[1552]
n2
o2	#*
n0.0001
o5	#^
v4052	#u[1553]
n2
o2	#*
n0.0001
o5	#^
v4053	#u[1554]
n2
o2	#*
n0.0001
o5	#^
v4054	#u[1555]
n2
o2	#*
n0.0001
o5	#^
v4055	#u[1556]
n2
o2	#*
n0.0001
o5	#^
v4056	#u[1557]
n2
o2	#*
n0.0001
o5	#^
v4057	#u[1558]
n2
o2	#*
n0.0001
o5	#^
v4058	#u[1559]
n2
o2	#*
n0.0001
o5	#^
v4059	#u[1560]
n2
o2	#*
n0.0001
o5	#^
v4060	#u[1561]
n2
o2	#*
n0.0001
o5	#^
v4061	#u[1562]
n2
o2	#*
n0.0001
o5	#^
v4062	#u[1563]
n2
o2	#*
n0.0001
o5	#^
v4063	#u[1564]
n2
o2	#*
n0.0001
o5	#^
v4064	#u[1565]
n2
o2	#*
n0.0001
o5	#^
v4065	#u[1566]
n2
o2	#*
n0.0001
o5	#^
v4066	#u[1567]
n2
o2	#*
n0.0001
o5	#^
v4067	#u[1568]
n2
o2	#*
n0.0001
o5	#^
v4068	#u[1569]
n2
o2	#*
n0.0001
o5	#^
v4069	#u[1570]
n2
o2	#*
n0.0001
o5	#^
v4070	#u[1571]
n2
o2	#*
n0.0001
o5	#^
v4071	#u[1572]
n2
o2	#*
n0.0001
o5	#^
v4072	#u[1573]
n2
o2	#*
n0.0001
o5	#^
v4073	#u[1574]
n2
o2	#*
n0.0001
o5	#^
v4074	#u[1575]
n2
o2	#*
n0.0001
o5	#^
v4075	#u[1576]
n2
o2	#*
n0.0001
o5	#^
v4076	#u[1577]
n2
o2	#*
n0.0001
o5	#^
v4077	#u[1578]
n2
o2	#*
n0.0001
o5	#^
v4078	#u[1579]
n2
o2	#*
n0.0001
o5	#^
v4079	#u[1580]
n2
o2	#*
n0.0001
o5	#^
v4080	#u[1581]
n2
o2	#*
n0.0001
o5	#^
v4081	#u[1582]
n2
o2	#*
n0.0001
o5	#^
v4082	#u[1583]
n2
o2	#*
n0.0001
o5	#^
v4083	#u[1584]
n2
o2	#*
n0.0001
o5	#^
v4084	#u[1585]
n2
o2	#*
n0.0001
o5	#^
v4085	#u[1586]
n2
o2	#*
n0.0001
o5	#^
v4086	#u[1587]
n2
o2	#*
n0.0001
o5	#^
v4087	#u[1588]
n2
o2	#*
n0.0001
o5	#^
v4088	#u[1589]
n2
o2	#*
n0.0001
o5	#^
v4089	#u[1590]
n2
o2	#*
n0.0001
o5	#^
v4090	#u[1591]
n2
o2	#*
n0.0001
o5	#^
v4091	#u[1592]
n2
o2	#*
n0.0001
o5	#^
v4092	#u[1593]
n2
o2	#*
n0.0001
o5	#^
v4093	#u[1594]
n2
o2	#*
n0.0001
o5	#^
v4094	#u[1595]
n2
o2	#*
n0.0001
o5	#^
v4095	#u[1596]
n2
o2	#*
n0.0001
o5	#^
v4096	#u[1597]
n2
o2	#*
n0.0001
o5	#^
v4097	#u[1598]
n2
o2	#*
n0.0001
o5	#^
v4098	#u[1599]
n2
o2	#*
n0.0001
o5	#^
v4099	#u[1600]
n2
o2	#*
n0.0001
o5	#^
v4100	#u[1601]
n2
o2	#*
n0.0001
o5	#^
v4101	#u[1602]
n2
o2	#*
n0.0001
o5	#^
v4102	#u[1603]
n2
o2	#*
n0.0001
o5	#^
v4103	#u[1604]
n2
o2	#*
n0.0001
o5	#^
v4104	#u[1605]
n2
o2	#*
n0.0001
o5	#^
v4105	#u[1606]
n2
o2	#*
n0.0001
o5	#^
v4106	#u[1607]
n2
o2	#*
n0.0001
o5	#^
v4107	#u[1608]
n2
o2	#*
n0.0001
o5	#^
v4108	#u[1609]
n2
o2	#*
n0.0001
o5	#^
v4109	#u[1610]
n2
o2	#*
n0.0001
o5	#^
v4110	#u[1611]
n2
o2	#*
n0.0001
o5	#^
v4111	#u[1612]
n2
o2	#*
n0.0001
o5	#^
v4112	#u[1613]
n2
o2	#*
n0.0001
o5	#^
v4113	#u[1614]
n2
o2	#*
n0.0001
o5	#^
v4114	#u[1615]
n2
o2	#*
n0.0001
o5	#^
v4115	#u[1616]
n2
o2	#*
n0.0001
o5	#^
v4116	#u[1617]
n2
o2	#*
n0.0001
o5	#^
v4117	#u[1618]
n2
o2	#*
n0.0001
o5	#^
v4118	#u[1619]
n2
o2	#*
n0.0001
o5	#^
v4119	#u[1620]
n2
o2	#*
n0.0001
o5	#^
v4120	#u[1621]
n2
o2	#*
n0.0001
o5	#^
v4121	#u[1622]
n2
o2	#*
n0.0001
o5	#^
v4122	#u[1623]
n2
o2	#*
n0.0001
o5	#^
v4123	#u[1624]
n2
o2	#*
n0.0001
o5	#^
v4124	#u[1625]
n2
o2	#*
n0.0001
o5	#^
v4125	#u[1626]
n2
o2	#*
n0.0001
o5	#^
v4126	#u[1627]
n2
o2	#*
n0.0001
o5	#^
v4127	#u[1628]
n2
o2	#*
n0.0001
o5	#^
v4128	#u[1629]
n2
o2	#*
n0.0001
o5	#^
v4129	#u[1630]
n2
o2	#*
n0.0001
o5	#^
v4130	#u[1631]
n2
o2	#*
n0.0001
o5	#^
v4131	#u[1632]
n2
o2	#*
n0.0001
o5	#^
v4132	#u[1633]
n2
o2	#*
n0.0001
o5	#^
v4133	#u[1634]
n2
o2	#*
n0.0001
o5	#^
v4134	#u[1635]
n2
o2	#*
n0.0001
o5	#^
v4135	#u[1636]
n2
o2	#*
n0.0001
o5	#^
v4136	#u[1637]
n2
o2	#*
n0.0001
o5	#^
v4137	#u[1638]
n2
o2	#*
n0.0001
o5	#^
v4138	#u[1639]
n2
o2	#*
n0.0001
o5	#^
v4139	#u[1640]
n2
o2	#*
n0.0001
o5	#^
v4140	#u[1641]
n2
o2	#*
n0.0001
o5	#^
v4141	#u[1642]
n2
o2	#*
n0.0001
o5	#^
v4142	#u[1643]
n2
o2	#*
n0.0001
o5	#^
v4143	#u[1644]
n2
o2	#*
n0.0001
o5	#^
v4144	#u[1645]
n2
o2	#*
n0.0001
o5	#^
v4145	#u[1646]
n2
o2	#*
n0.0001
o5	#^
v4146	#u[1647]
n2
o2	#*
n0.0001
o5	#^
v4147	#u[1648]
n2
o2	#*
n0.0001
o5	#^
v4148	#u[1649]
n2
o2	#*
n0.0001
o5	#^
v4149	#u[1650]
n2
o2	#*
n0.0001
o5	#^
v4150	#u[1651]
n2
o2	#*
n0.0001
o5	#^
v4151	#u[1652]
n2
o2	#*
n0.0001
o5	#^
v4152	#u[1653]
n2
o2	#*
n0.0001
o5	#^
v4153	#u[1654]
n2
o2	#*
n0.0001
o5	#^
v4154	#u[1655]
n2
o2	#*
n0.0001
o5	#^
v4155	#u[1656]
n2
o2	#*
n0.0001
o5	#^
v4156	#u[1657]
n2
o2	#*
n0.0001
o5	#^
v4157	#u[1658]
n2
o2	#*
n0.0001
o5	#^
v4158	#u[1659]
n2
o2	#*
n0.0001
o5	#^
v4159	#u[1660]
n2
o2	#*
n0.0001
o5	#^
v4160	#u[1661]
n2
o2	#*
n0.0001
o5	#^
v4161	#u[1662]
n2
o2	#*
n0.0001
o5	#^
v4162	#u[1663]
n2
o2	#*
n0.0001
o5	#^
v4163	#u[1664]
n2
o2	#*
n0.0001
o5	#^
v4164	#u[1665]
n2
o2	#*
n0.0001
o5	#^
v4165	#u[1666]
n2
o2	#*
n0.0001
o5	#^
v4166	#u[1667]
n2
o2	#*
n0.0001
o5	#^
v4167	#u[1668]
n2
o2	#*
n0.0001
o5	#^
v4168	#u[1669]
n2
o2	#*
n0.0001
o5	#^
v4169	#u[1670]
n2
o2	#*
n0.0001
o5	#^
v4170	#u[1671]
n2
o2	#*
n0.0001
o5	#^
v4171	#u[1672]
n2
o2	#*
n0.0001
o5	#^
v4172	#u[1673]
n2
o2	#*
n0.0001
o5	#^
v4173	#u[1674]
n2
o2	#*
n0.0001
o5	#^
v4174	#u[1675]
n2
o2	#*
n0.0001
o5	#^
v4175	#u[1676]
n2
o2	#*
n0.0001
o5	#^
v4176	#u[1677]
n2
o2	#*
n0.0001
o5	#^
v4177	#u[1678]
n2
o2	#*
n0.0001
o5	#^
v4178	#u[1679]
n2
o2	#*
n0.0001
o5	#^
v4179	#u[1680]
n2
o2	#*
n0.0001
o5	#^
v4180	#u[1681]
n2
o2	#*
n0.0001
o5	#^
v4181	#u[1682]
n2
o2	#*
n0.0001
o5	#^
v4182	#u[1683]
n2
o2	#*
n0.0001
o5	#^
v4183	#u[1684]
n2
o2	#*
n0.0001
o5	#^
v4184	#u[1685]
n2
o2	#*
n0.0001
o5	#^
v4185	#u[1686]
n2
o2	#*
n0.0001
o5	#^
v4186	#u[1687]
n2
o2	#*
n0.0001
o5	#^
v4187	#u[1688]
n2
o2	#*
n0.0001
o5	#^
v4188	#u[1689]
n2
o2	#*
n0.0001
o5	#^
v4189	#u[1690]
n2
o2	#*
n0.0001
o5	#^
v4190	#u[1691]
n2
o2	#*
n0.0001
o5	#^
v4191	#u[1692]
n2
o2	#*
n0.0001
o5	#^
v4192	#u[1693]
n2
o2	#*
n0.0001
o5	#^
v4193	#u[1694]
n2
o2	#*
n0.0001
o5	#^
v4194	#u[1695]
n2
o2	#*
n0.0001
o5	#^
v4195	#u[1696]
n2
o2	#*
n0.0001
o5	#^
v4196	#u[1697]
n2
o2	#*
n0.0001
o5	#^
v4197	#u[1698]
n2
o2	#*
n0.0001
o5	#^
v4198	#u[1699]
n2
o2	#*
n0.0001
o5	#^
v4199	#u[1700]
n2
o2	#*
n0.0001
o5	#^
v4200	#u[1701]
n2
o2	#*
n0.0001
o5	#^
v4201	#u[1702]
n2
o2	#*
n0.0001
o5	#^
v4202	#u[1703]
n2
o2	#*
n0.0001
o5	#^
v4203	#u[1704]
n2
o2	#*
n0.0001
o5	#^
v4204	#u[1705]
n2
o2	#*
n0.0001
o5	#^
v4205	#u[1706]
n2
o2	#*
n0.0001
o5	#^
v4206	#u[1707]
n2
o2	#*
n0.0001
o5	#^
v4207	#u[1708]
n2
o2	#*
n0.0001
o5	#^
v4208	#u[1709]
n2
o2	#*
n0.0001
o5	#^
v4209	#u[1710]
n2
o2	#*
n0.0001
o5	#^
v4210	#u[1711]
n2
o2	#*
n0.0001
o5	#^
v4211	#u[1712]
n2
o2	#*
n0.0001
o5	#^
v4212	#u[1713]
n2
o2	#*
n0.0001
o5	#^
v4213	#u[1714]
n2
o2	#*
n0.0001
o5	#^
v4214	#u[1715]
n2
o2	#*
n0.0001
o5	#^
v4215	#u[1716]
n2
o2	#*
n0.0001
o5	#^
v4216	#u[1717]
n2
o2	#*
n0.0001
o5	#^
v4217	#u[1718]
n2
o2	#*
n0.0001
o5	#^
v4218	#u[1719]
n2
o2	#*
n0.0001
o5	#^
v4219	#u[1720]
n2
o2	#*
n0.0001
o5	#^
v4220	#u[1721]
n2
o2	#*
n0.0001
o5	#^
v4221	#u[1722]
n2
o2	#*
n0.0001
o5	#^
v4222	#u[1723]
n2
o2	#*
n0.0001
o5	#^
v4223	#u[1724]
n2
o2	#*
n0.0001
o5	#^
v4224	#u[1725]
n2
o2	#*
n0.0001
o5	#^
v4225	#u[1726]
n2
o2	#*
n0.0001
o5	#^
v4226	#u[1727]
n2
o2	#*
n0.0001
o5	#^
v4227	#u[1728]
n2
o2	#*
n0.0001
o5	#^
v4228	#u[1729]
n2
o2	#*
n0.0001
o5	#^
v4229	#u[1730]
n2
o2	#*
n0.0001
o5	#^
v4230	#u[1731]
n2
o2	#*
n0.0001
o5	#^
v4231	#u[1732]
n2
o2	#*
n0.0001
o5	#^
v4232	#u[1733]
n2
o2	#*
n0.0001
o5	#^
v4233	#u[1734]
n2
o2	#*
n0.0001
o5	#^
v4234	#u[1735]
n2
o2	#*
n0.0001
o5	#^
v4235	#u[1736]
n2
o2	#*
n0.0001
o5	#^
v4236	#u[1737]
n2
o2	#*
n0.0001
o5	#^
v4237	#u[1738]
n2
o2	#*
n0.0001
o5	#^
v4238	#u[1739]
n2
o2	#*
n0.0001
o5	#^
v4239	#u[1740]
n2
o2	#*
n0.0001
o5	#^
v4240	#u[1741]
n2
o2	#*
n0.0001
o5	#^
v4241	#u[1742]
n2
o2	#*
n0.0001
o5	#^
v4242	#u[1743]
n2
o2	#*
n0.0001
o5	#^
v4243	#u[1744]
n2
o2	#*
n0.0001
o5	#^
v4244	#u[1745]
n2
o2	#*
n0.0001
o5	#^
v4245	#u[1746]
n2
o2	#*
n0.0001
o5	#^
v4246	#u[1747]
n2
o2	#*
n0.0001
o5	#^
v4247	#u[1748]
n2
o2	#*
n0.0001
o5	#^
v4248	#u[1749]
n2
o2	#*
n0.0001
o5	#^
v4249	#u[1750]
n2
o2	#*
n0.0001
o5	#^
v4250	#u[1751]
n2
o2	#*
n0.0001
o5	#^
v4251	#u[1752]
n2
o2	#*
n0.0001
o5	#^
v4252	#u[1753]
n2
o2	#*
n0.0001
o5	#^
v4253	#u[1754]
n2
o2	#*
n0.0001
o5	#^
v4254	#u[1755]
n2
o2	#*
n0.0001
o5	#^
v4255	#u[1756]
n2
o2	#*
n0.0001
o5	#^
v4256	#u[1757]
n2
o2	#*
n0.0001
o5	#^
v4257	#u[1758]
n2
o2	#*
n0.0001
o5	#^
v4258	#u[1759]
n2
o2	#*
n0.0001
o5	#^
v4259	#u[1760]
n2
o2	#*
n0.0001
o5	#^
v4260	#u[1761]
n2
o2	#*
n0.0001
o5	#^
v4261	#u[1762]
n2
o2	#*
n0.0001
o5	#^
v4262	#u[1763]
n2
o2	#*
n0.0001
o5	#^
v4263	#u[1764]
n2
o2	#*
n0.0001
o5	#^
v4264	#u[1765]
n2
o2	#*
n0.0001
o5	#^
v4265	#u[1766]
n2
o2	#*
n0.0001
o5	#^
v4266	#u[1767]
n2
o2	#*
n0.0001
o5	#^
v4267	#u[1768]
n2
o2	#*
n0.0001
o5	#^
v4268	#u[1769]
n2
o2	#*
n0.0001
o5	#^
v4269	#u[1770]
n2
o2	#*
n0.0001
o5	#^
v4270	#u[1771]
n2
o2	#*
n0.0001
o5	#^
v4271	#u[1772]
n2
o2	#*
n0.0001
o5	#^
v4272	#u[1773]
n2
o2	#*
n0.0001
o5	#^
v4273	#u[1774]
n2
o2	#*
n0.0001
o5	#^
v4274	#u[1775]
n2
o2	#*
n0.0001
o5	#^
v4275	#u[1776]
n2
o2	#*
n0.0001
o5	#^
v4276	#u[1777]
n2
o2	#*
n0.0001
o5	#^
v4277	#u[1778]
n2
o2	#*
n0.0001
o5	#^
v4278	#u[1779]
n2
o2	#*
n0.0001
o5	#^
v4279	#u[1780]
n2
o2	#*
n0.0001
o5	#^
v4280	#u[1781]
n2
o2	#*
n0.0001
o5	#^
v4281	#u[1782]
n2
o2	#*
n0.0001
o5	#^
v4282	#u[1783]
n2
o2	#*
n0.0001
o5	#^
v4283	#u[1784]
n2
o2	#*
n0.0001
o5	#^
v4284	#u[1785]
n2
o2	#*
n0.0001
o5	#^
v4285	#u[1786]
n2
o2	#*
n0.0001
o5	#^
v4286	#u[1787]
n2
o2	#*
n0.0001
o5	#^
v4287	#u[1788]
n2
o2	#*
n0.0001
o5	#^
v4288	#u[1789]
n2
o2	#*
n0.0001
o5	#^
v4289	#u[1790]
n2
o2	#*
n0.0001
o5	#^
v4290	#u[1791]
n2
o2	#*
n0.0001
o5	#^
v4291	#u[1792]
n2
o2	#*
n0.0001
o5	#^
v4292	#u[1793]
n2
o2	#*
n0.0001
o5	#^
v4293	#u[1794]
n2
o2	#*
n0.0001
o5	#^
v4294	#u[1795]
n2
o2	#*
n0.0001
o5	#^
v4295	#u[1796]
n2
o2	#*
n0.0001
o5	#^
v4296	#u[1797]
n2
o2	#*
n0.0001
o5	#^
v4297	#u[1798]
n2
o2	#*
n0.0001
o5	#^
v4298	#u[1799]
n2
o2	#*
n0.0001
o5	#^
v4299	#u[1800]
n2
o2	#*
n0.0001
o5	#^
v4300	#u[1801]
n2
o2	#*
n0.0001
o5	#^
v4301	#u[1802]
n2
o2	#*
n0.0001
o5	#^
v4302	#u[1803]
n2
o2	#*
n0.0001
o5	#^
v4303	#u[1804]
n2
o2	#*
n0.0001
o5	#^
v4304	#u[1805]
n2
o2	#*
n0.0001
o5	#^
v4305	#u[1806]
n2
o2	#*
n0.0001
o5	#^
v4306	#u[1807]
n2
o2	#*
n0.0001
o5	#^
v4307	#u[1808]
n2
o2	#*
n0.0001
o5	#^
v4308	#u[1809]
n2
o2	#*
n0.0001
o5	#^
v4309	#u[1810]
n2
o2	#*
n0.0001
o5	#^
v4310	#u[1811]
n2
o2	#*
n0.0001
o5	#^
v4311	#u[1812]
n2
o2	#*
n0.0001
o5	#^
v4312	#u[1813]
n2
o2	#*
n0.0001
o5	#^
v4313	#u[1814]
n2
o2	#*
n0.0001
o5	#^
v4314	#u[1815]
n2
o2	#*
n0.0001
o5	#^
v4315	#u[1816]
n2
o2	#*
n0.0001
o5	#^
v4316	#u[1817]
n2
o2	#*
n0.0001
o5	#^
v4317	#u[1818]
n2
o2	#*
n0.0001
o5	#^
v4318	#u[1819]
n2
o2	#*
n0.0001
o5	#^
v4319	#u[1820]
n2
o2	#*
n0.0001
o5	#^
v4320	#u[1821]
n2
o2	#*
n0.0001
o5	#^
v4321	#u[1822]
n2
o2	#*
n0.0001
o5	#^
v4322	#u[1823]
n2
o2	#*
n0.0001
o5	#^
v4323	#u[1824]
n2
o2	#*
n0.0001
o5	#^
v4324	#u[1825]
n2
o2	#*
n0.0001
o5	#^
v4325	#u[1826]
n2
o2	#*
n0.0001
o5	#^
v4326	#u[1827]
n2
o2	#*
n0.0001
o5	#^
v4327	#u[1828]
n2
o2	#*
n0.0001
o5	#^
v4328	#u[1829]
n2
o2	#*
n0.0001
o5	#^
v4329	#u[1830]
n2
o2	#*
n0.0001
o5	#^
v4330	#u[1831]
n2
o2	#*
n0.0001
o5	#^
v4331	#u[1832]
n2
o2	#*
n0.0001
o5	#^
v4332	#u[1833]
n2
o2	#*
n0.0001
o5	#^
v4333	#u[1834]
n2
o2	#*
n0.0001
o5	#^
v4334	#u[1835]
n2
o2	#*
n0.0001
o5	#^
v4335	#u[1836]
n2
o2	#*
n0.0001
o5	#^
v4336	#u[1837]
n2
o2	#*
n0.0001
o5	#^
v4337	#u[1838]
n2
o2	#*
n0.0001
o5	#^
v4338	#u[1839]
n2
o2	#*
n0.0001
o5	#^
v4339	#u[1840]
n2
o2	#*
n0.0001
o5	#^
v4340	#u[1841]
n2
o2	#*
n0.0001
o5	#^
v4341	#u[1842]
n2
o2	#*
n0.0001
o5	#^
v4342	#u[1843]
n2
o2	#*
n0.0001
o5	#^
v4343	#u[1844]
n2
o2	#*
n0.0001
o5	#^
v4344	#u[1845]
n2
o2	#*
n0.0001
o5	#^
v4345	#u[1846]
n2
o2	#*
n0.0001
o5	#^
v4346	#u[1847]
n2
o2	#*
n0.0001
o5	#^
v4347	#u[1848]
n2
o2	#*
n0.0001
o5	#^
v4348	#u[1849]
n2
o2	#*
n0.0001
o5	#^
v4349	#u[1850]
n2
o2	#*
n0.0001
o5	#^
v4350	#u[1851]
n2
o2	#*
n0.0001
o5	#^
v4351	#u[1852]
n2
o2	#*
n0.0001
o5	#^
v4352	#u[1853]
n2
o2	#*
n0.0001
o5	#^
v4353	#u[1854]
n2
o2	#*
n0.0001
o5	#^
v4354	#u[1855]
n2
o2	#*
n0.0001
o5	#^
v4355	#u[1856]
n2
o2	#*
n0.0001
o5	#^
v4356	#u[1857]
n2
o2	#*
n0.0001
o5	#^
v4357	#u[1858]
n2
o2	#*
n0.0001
o5	#^
v4358	#u[1859]
n2
o2	#*
n0.0001
o5	#^
v4359	#u[1860]
n2
o2	#*
n0.0001
o5	#^
v4360	#u[1861]
n2
o2	#*
n0.0001
o5	#^
v4361	#u[1862]
n2
o2	#*
n0.0001
o5	#^
v4362	#u[1863]
n2
o2	#*
n0.0001
o5	#^
v4363	#u[1864]
n2
o2	#*
n0.0001
o5	#^
v4364	#u[1865]
n2
o2	#*
n0.0001
o5	#^
v4365	#u[1866]
n2
o2	#*
n0.0001
o5	#^
v4366	#u[1867]
n2
o2	#*
n0.0001
o5	#^
v4367	#u[1868]
n2
o2	#*
n0.0001
o5	#^
v4368	#u[1869]
n2
o2	#*
n0.0001
o5	#^
v4369	#u[1870]
n2
o2	#*
n0.0001
o5	#^
v4370	#u[1871]
n2
o2	#*
n0.0001
o5	#^
v4371	#u[1872]
n2
o2	#*
n0.0001
o5	#^
v4372	#u[1873]
n2
o2	#*
n0.0001
o5	#^
v4373	#u[1874]
n2
o2	#*
n0.0001
o5	#^
v4374	#u[1875]
n2
o2	#*
n0.0001
o5	#^
v4375	#u[1876]
n2
o2	#*
n0.0001
o5	#^
v4376	#u[1877]
n2
o2	#*
n0.0001
o5	#^
v4377	#u[1878]
n2
o2	#*
n0.0001
o5	#^
v4378	#u[1879]
n2
o2	#*
n0.0001
o5	#^
v4379	#u[1880]
n2
o2	#*
n0.0001
o5	#^
v4380	#u[1881]
n2
o2	#*
n0.0001
o5	#^
v4381	#u[1882]
n2
o2	#*
n0.0001
o5	#^
v4382	#u[1883]
n2
o2	#*
n0.0001
o5	#^
v4383	#u[1884]
n2
o2	#*
n0.0001
o5	#^
v4384	#u[1885]
n2
o2	#*
n0.0001
o5	#^
v4385	#u[1886]
n2
o2	#*
n0.0001
o5	#^
v4386	#u[1887]
n2
o2	#*
n0.0001
o5	#^
v4387	#u[1888]
n2
o2	#*
n0.0001
o5	#^
v4388	#u[1889]
n2
o2	#*
n0.0001
o5	#^
v4389	#u[1890]
n2
o2	#*
n0.0001
o5	#^
v4390	#u[1891]
n2
o2	#*
n0.0001
o5	#^
v4391	#u[1892]
n2
o2	#*
n0.0001
o5	#^
v4392	#u[1893]
n2
o2	#*
n0.0001
o5	#^
v4393	#u[1894]
n2
o2	#*
n0.0001
o5	#^
v4394	#u[1895]
n2
o2	#*
n0.0001
o5	#^
v4395	#u[1896]
n2
o2	#*
n0.0001
o5	#^
v4396	#u[1897]
n2
o2	#*
n0.0001
o5	#^
v4397	#u[1898]
n2
o2	#*
n0.0001
o5	#^
v4398	#u[1899]
n2
o2	#*
n0.0001
o5	#^
v4399	#u[1900]
n2
o2	#*
n0.0001
o5	#^
v4400	#u[1901]
n2
o2	#*
n0.0001
o5	#^
v4401	#u[1902]
n2
o2	#*
n0.0001
o5	#^
v4402	#u[1903]
n2
o2	#*
n0.0001
o5	#^
v4403	#u[1904]
n2
o2	#*
n0.0001
o5	#^
v4404	#u[1905]
n2
o2	#*
n0.0001
o5	#^
v4405	#u[1906]
n2
o2	#*
n0.0001
o5	#^
v4406	#u[1907]
n2
o2	#*
n0.0001
o5	#^
v4407	#u[1908]
n2
o2	#*
n0.0001
o5	#^
v4408	#u[1909]
n2
o2	#*
n0.0001
o5	#^
v4409	#u[1910]
n2
o2	#*
n0.0001
o5	#^
v4410	#u[1911]
n2
o2	#*
n0.0001
o5	#^
v4411	#u[1912]
n2
o2	#*
n0.0001
o5	#^
v4412	#u[1913]
n2
o2	#*
n0.0001
o5	#^
v4413	#u[1914]
n2
o2	#*
n0.0001
o5	#^
v4414	#u[1915]
n2
o2	#*
n0.0001
o5	#^
v4415	#u[1916]
n2
o2	#*
n0.0001
o5	#^
v4416	#u[1917]
n2
o2	#*
n0.0001
o5	#^
v4417	#u[1918]
n2
o2	#*
n0.0001
o5	#^
v4418	#u[1919]
n2
o2	#*
n0.0001
o5	#^
v4419	#u[1920]
n2
o2	#*
n0.0001
o5	#^
v4420	#u[1921]
n2
o2	#*
n0.0001
o5	#^
v4421	#u[1922]
n2
o2	#*
n0.0001
o5	#^
v4422	#u[1923]
n2
o2	#*
n0.0001
o5	#^
v4423	#u[1924]
n2
o2	#*
n0.0001
o5	#^
v4424	#u[1925]
n2
o2	#*
n0.0001
o5	#^
v4425	#u[1926]
n2
o2	#*
n0.0001
o5	#^
v4426	#u[1927]
n2
o2	#*
n0.0001
o5	#^
v4427	#u[1928]
n2
o2	#*
n0.0001
o5	#^
v4428	#u[1929]
n2
o2	#*
n0.0001
o5	#^
v4429	#u[1930]
n2
o2	#*
n0.0001
o5	#^
v4430	#u[1931]
n2
o2	#*
n0.0001
o5	#^
v4431	#u[1932]
n2
o2	#*
n0.0001
o5	#^
v4432	#u[1933]
n2
o2	#*
n0.0001
o5	#^
v4433	#u[1934]
n2
o2	#*
n0.0001
o5	#^
v4434	#u[1935]
n2
o2	#*
n0.0001
o5	#^
v4435	#u[1936]
n2
o2	#*
n0.0001
o5	#^
v4436	#u[1937]
n2
o2	#*
n0.0001
o5	#^
v4437	#u[1938]
n2
o2	#*
n0.0001
o5	#^
v4438	#u[1939]
n2
o2	#*
n0.0001
o5	#^
v4439	#u[1940]
n2
o2	#*
n0.0001
o5	#^
v4440	#u[1941]
n2
o2	#*
n0.0001
o5	#^
v4441	#u[1942]
n2
o2	#*
n0.0001
o5	#^
v4442	#u[1943]
n2
o2	#*
n0.0001
o5	#^
v4443	#u[1944]
n2
o2	#*
n0.0001
o5	#^
v4444	#u[1945]
n2
o2	#*
n0.0001
o5	#^
v4445	#u[1946]
n2
o2	#*
n0.0001
o5	#^
v4446	#u[1947]
n2
o2	#*
n0.0001
o5	#^
v4447	#u[1948]
n2
o2	#*
n0.0001
o5	#^
v4448	#u[1949]
n2
o2	#*
n0.0001
o5	#^
v4449	#u[1950]
n2
o2	#*
n0.0001
o5	#^
v4450	#u[1951]
n2
o2	#*
n0.0001
o5	#^
v4451	#u[1952]
n2
o2	#*
n0.0001
o5	#^
v4452	#u[1953]
n2
o2	#*
n0.0001
o5	#^
v4453	#u[1954]
n2
o2	#*
n0.0001
o5	#^
v4454	#u[1955]
n2
o2	#*
n0.0001
o5	#^
v4455	#u[1956]
n2
o2	#*
n0.0001
o5	#^
v4456	#u[1957]
n2
o2	#*
n0.0001
o5	#^
v4457	#u[1958]
n2
o2	#*
n0.0001
o5	#^
v4458	#u[1959]
n2
o2	#*
n0.0001
o5	#^
v4459	#u[1960]
n2
o2	#*
n0.0001
o5	#^
v4460	#u[1961]
n2
o2	#*
n0.0001
o5	#^
v4461	#u[1962]
n2
o2	#*
n0.0001
o5	#^
v4462	#u[1963]
n2
o2	#*
n0.0001
o5	#^
v4463	#u[1964]
n2
o2	#*
n0.0001
o5	#^
v4464	#u[1965]
n2
o2	#*
n0.0001
o5	#^
v4465	#u[1966]
n2
o2	#*
n0.0001
o5	#^
v4466	#u[1967]
n2
o2	#*
n0.0001
o5	#^
v4467	#u[1968]
n2
o2	#*
n0.0001
o5	#^
v4468	#u[1969]
n2
o2	#*
n0.0001
o5	#^
v4469	#u[1970]
n2
o2	#*
n0.0001
o5	#^
v4470	#u[1971]
n2
o2	#*
n0.0001
o5	#^
v4471	#u[1972]
n2
o2	#*
n0.0001
o5	#^
v4472	#u[1973]
n2
o2	#*
n0.0001
o5	#^
v4473	#u[1974]
n2
o2	#*
n0.0001
o5	#^
v4474	#u[1975]
n2
o2	#*
n0.0001
o5	#^
v4475	#u[1976]
n2
o2	#*
n0.0001
o5	#^
v4476	#u[1977]
n2
o2	#*
n0.0001
o5	#^
v4477	#u[1978]
n2
o2	#*
n0.0001
o5	#^
v4478	#u[1979]
n2
o2	#*
n0.0001
o5	#^
v4479	#u[1980]
n2
o2	#*
n0.0001
o5	#^
v4480	#u[1981]
n2
o2	#*
n0.0001
o5	#^
v4481	#u[1982]
n2
o2	#*
n0.0001
o5	#^
v4482	#u[1983]
n2
o2	#*
n0.0001
o5	#^
v4483	#u[1984]
n2
o2	#*
n0.0001
o5	#^
v4484	#u[1985]
n2
o2	#*
n0.0001
o5	#^
v4485	#u[1986]
n2
o2	#*
n0.0001
o5	#^
v4486	#u[1987]
n2
o2	#*
n0.0001
o5	#^
v4487	#u[1988]
n2
o2	#*
n0.0001
o5	#^
v4488	#u[1989]
n2
o2	#*
n0.0001
o5	#^
v4489	#u[1990]
n2
o2	#*
n0.0001
o5	#^
v4490	#u[1991]
n2
o2	#*
n0.0001
o5	#^
v4491	#u[1992]
n2
o2	#*
n0.0001
o5	#^
v4492	#u[1993]
n2
o2	#*
n0.0001
o5	#^
v4493	#u[1994]
n2
o2	#*
n0.0001
o5	#^
v4494	#u[1995]
n2
o2	#*
n0.0001
o5	#^
v4495	#u[1996]
n2
o2	#*
n0.0001
o5	#^
v4496	#u[1997]
n2
o2	#*
n0.0001
o5	#^
v4497	#u[1998]
n2
o2	#*
n0.0001
o5	#^
v4498	#u[1999]
n2
o2	#*
n0.0001
o5	#^
v4499	#u[2000]
n2
o2	#*
n0.0001
o5	#^
v4500	#u[2001]
n2
o2	#*
n0.0001
o5	#^
v4501	#u[2002]
n2
o2	#*
n0.0001
o5	#^
v4502	#u[2003]
n2
o2	#*
n0.0001
o5	#^
v4503	#u[2004]
n2
o2	#*
n0.0001
o5	#^
v4504	#u[2005]
n2
o2	#*
n0.0001
o5	#^
v4505	#u[2006]
n2
o2	#*
n0.0001
o5	#^
v4506	#u[2007]
n2
o2	#*
n0.0001
o5	#^
v4507	#u[2008]
n2
o2	#*
n0.0001
o5	#^
v4508	#u[2009]
n2
o2	#*
n0.0001
o5	#^
v4509	#u[2010]
n2
o2	#*
n0.0001
o5	#^
v4510	#u[2011]
n2
o2	#*
n0.0001
o5	#^
v4511	#u[2012]
n2
o2	#*
n0.0001
o5	#^
v4512	#u[2013]
n2
o2	#*
n0.0001
o5	#^
v4513	#u[2014]
n2
o2	#*
n0.0001
o5	#^
v4514	#u[2015]
n2
o2	#*
n0.0001
o5	#^
v4515	#u[2016]
n2
o2	#*
n0.0001
o5	#^
v4516	#u[2017]
n2
o2	#*
n0.0001
o5	#^
v4517	#u[2018]
n2
o2	#*
n0.0001
o5	#^
v4518	#u[2019]
n2
o2	#*
n0.0001
o5	#^
v4519	#u[2020]
n2
o2	#*
n0.0001
o5	#^
v4520	#u[2021]
n2
o2	#*
n0.0001
o5	#^
v4521	#u[2022]
n2
o2	#*
n0.0001
o5	#^
v4522	#u[2023]
n2
o2	#*
n0.0001
o5	#^
v4523	#u[2024]
n2
o2	#*
n0.0001
o5	#^
v4524	#u[2025]
n2
o2	#*
n0.0001
o5	#^
v4525	#u[2026]
n2
o2	#*
n0.0001
o5	#^
v4526	#u[2027]
n2
o2	#*
n0.0001
o5	#^
v4527	#u[2028]
n2
o2	#*
n0.0001
o5	#^
v4528	#u[2029]
n2
o2	#*
n0.0001
o5	#^
v4529	#u[2030]
n2
o2	#*
n0.0001
o5	#^
v4530	#u[2031]
n2
o2	#*
n0.0001
o5	#^
v4531	#u[2032]
n2
o2	#*
n0.0001
o5	#^
v4532	#u[2033]
n2
o2	#*
n0.0001
o5	#^
v4533	#u[2034]
n2
o2	#*
n0.0001
o5	#^
v4534	#u[2035]
n2
o2	#*
n0.0001
o5	#^
v4535	#u[2036]
n2
o2	#*
n0.0001
o5	#^
v4536	#u[2037]
n2
o2	#*
n0.0001
o5	#^
v4537	#u[2038]
n2
o2	#*
n0.0001
o5	#^
v4538	#u[2039]
n2
o2	#*
n0.0001
o5	#^
v4539	#u[2040]
n2
o2	#*
n0.0001
o5	#^
v4540	#u[2041]
n2
o2	#*
n0.0001
o5	#^
v4541	#u[2042]
n2
o2	#*
n0.0001
o5	#^
v4542	#u[2043]
n2
o2	#*
n0.0001
o5	#^
v4543	#u[2044]
n2
o2	#*
n0.0001
o5	#^
v4544	#u[2045]
n2
o2	#*
n0.0001
o5	#^
v4545	#u[2046]
n2
o2	#*
n0.0001
o5	#^
v4546	#u[2047]
n2
o2	#*
n0.0001
o5	#^
v4547	#u[2048]
n2
o2	#*
n0.0001
o5	#^
v4548	#u[2049]
n2
o2	#*
n0.0001
o5	#^
v4549	#u[2050]
n2
o2	#*
n0.0001
o5	#^
v4550	#u[2051]
n2
o2	#*
n0.0001
o5	#^
v4551	#u[2052]
n2
o2	#*
n0.0001
o5	#^
v4552	#u[2053]
n2
o2	#*
n0.0001
o5	#^
v4553	#u[2054]
n2
o2	#*
n0.0001
o5	#^
v4554	#u[2055]
n2
o2	#*
n0.0001
o5	#^
v4555	#u[2056]
n2
o2	#*
n0.0001
o5	#^
v4556	#u[2057]
n2
o2	#*
n0.0001
o5	#^
v4557	#u[2058]
n2
o2	#*
n0.0001
o5	#^
v4558	#u[2059]
n2
o2	#*
n0.0001
o5	#^
v4559	#u[2060]
n2
o2	#*
n0.0001
o5	#^
v4560	#u[2061]
n2
o2	#*
n0.0001
o5	#^
v4561	#u[2062]
n2
o2	#*
n0.0001
o5	#^
v4562	#u[2063]
n2
o2	#*
n0.0001
o5	#^
v4563	#u[2064]
n2
o2	#*
n0.0001
o5	#^
v4564	#u[2065]
n2
o2	#*
n0.0001
o5	#^
v4565	#u[2066]
n2
o2	#*
n0.0001
o5	#^
v4566	#u[2067]
n2
o2	#*
n0.0001
o5	#^
v4567	#u[2068]
n2
o2	#*
n0.0001
o5	#^
v4568	#u[2069]
n2
o2	#*
n0.0001
o5	#^
v4569	#u[2070]
n2
o2	#*
n0.0001
o5	#^
v4570	#u[2071]
n2
o2	#*
n0.0001
o5	#^
v4571	#u[2072]
n2
o2	#*
n0.0001
o5	#^
v4572	#u[2073]
n2
o2	#*
n0.0001
o5	#^
v4573	#u[2074]
n2
o2	#*
n0.0001
o5	#^
v4574	#u[2075]
n2
o2	#*
n0.0001
o5	#^
v4575	#u[2076]
n2
o2	#*
n0.0001
o5	#^
v4576	#u[2077]
n2
o2	#*
n0.0001
o5	#^
v4577	#u[2078]
n2
o2	#*
n0.0001
o5	#^
v4578	#u[2079]
n2
o2	#*
n0.0001
o5	#^
v4579	#u[2080]
n2
o2	#*
n0.0001
o5	#^
v4580	#u[2081]
n2
o2	#*
n0.0001
o5	#^
v4581	#u[2082]
n2
o2	#*
n0.0001
o5	#^
v4582	#u[2083]
n2
o2	#*
n0.0001
o5	#^
v4583	#u[2084]
n2
o2	#*
n0.0001
o5	#^
v4584	#u[2085]
n2
o2	#*
n0.0001
o5	#^
v4585	#u[2086]
n2
o2	#*
n0.0001
o5	#^
v4586	#u[2087]
n2
o2	#*
n0.0001
o5	#^
v4587	#u[2088]
n2
o2	#*
n0.0001
o5	#^
v4588	#u[2089]
n2
o2	#*
n0.0001
o5	#^
v4589	#u[2090]
n2
o2	#*
n0.0001
o5	#^
v4590	#u[2091]
n2
o2	#*
n0.0001
o5	#^
v4591	#u[2092]
n2
o2	#*
n0.0001
o5	#^
v4592	#u[2093]
n2
o2	#*
n0.0001
o5	#^
v4593	#u[2094]
n2
o2	#*
n0.0001
o5	#^
v4594	#u[2095]
n2
o2	#*
n0.0001
o5	#^
v4595	#u[2096]
n2
o2	#*
n0.0001
o5	#^
v4596	#u[2097]
n2
o2	#*
n0.0001
o5	#^
v4597	#u[2098]
n2
o2	#*
n0.0001
o5	#^
v4598	#u[2099]
n2
o2	#*
n0.0001
o5	#^
v4599	#u[2100]
n2
o2	#*
n0.0001
o5	#^
v4600	#u[2101]
n2
o2	#*
n0.0001
o5	#^
v4601	#u[2102]
n2
o2	#*
n0.0001
o5	#^
v4602	#u[2103]
n2
o2	#*
n0.0001
o5	#^
v4603	#u[2104]
n2
o2	#*
n0.0001
o5	#^
v4604	#u[2105]
n2
o2	#*
n0.0001
o5	#^
v4605	#u[2106]
n2
o2	#*
n0.0001
o5	#^
v4606	#u[2107]
n2
o2	#*
n0.0001
o5	#^
v4607	#u[2108]
n2
o2	#*
n0.0001
o5	#^
v4608	#u[2109]
n2
o2	#*
n0.0001
o5	#^
v4609	#u[2110]
n2
o2	#*
n0.0001
o5	#^
v4610	#u[2111]
n2
o2	#*
n0.0001
o5	#^
v4611	#u[2112]
n2
o2	#*
n0.0001
o5	#^
v4612	#u[2113]
n2
o2	#*
n0.0001
o5	#^
v4613	#u[2114]
n2
o2	#*
n0.0001
o5	#^
v4614	#u[2115]
n2
o2	#*
n0.0001
o5	#^
v4615	#u[2116]
n2
o2	#*
n0.0001
o5	#^
v4616	#u[2117]
n2
o2	#*
n0.0001
o5	#^
v4617	#u[2118]
n2
o2	#*
n0.0001
o5	#^
v4618	#u[2119]
n2
o2	#*
n0.0001
o5	#^
v4619	#u[2120]
n2
o2	#*
n0.0001
o5	#^
v4620	#u[2121]
n2
o2	#*
n0.0001
o5	#^
v4621	#u[2122]
n2
o2	#*
n0.0001
o5	#^
v4622	#u[2123]
n2
o2	#*
n0.0001
o5	#^
v4623	#u[2124]
n2
o2	#*
n0.0001
o5	#^
v4624	#u[2125]
n2
o2	#*
n0.0001
o5	#^
v4625	#u[2126]
n2
o2	#*
n0.0001
o5	#^
v4626	#u[2127]
n2
o2	#*
n0.0001
o5	#^
v4627	#u[2128]
n2
o2	#*
n0.0001
o5	#^
v4628	#u[2129]
n2
o2	#*
n0.0001
o5	#^
v4629	#u[2130]
n2
o2	#*
n0.0001
o5	#^
v4630	#u[2131]
n2
o2	#*
n0.0001
o5	#^
v4631	#u[2132]
n2
o2	#*
n0.0001
o5	#^
v4632	#u[2133]
n2
o2	#*
n0.0001
o5	#^
v4633	#u[2134]
n2
o2	#*
n0.0001
o5	#^
v4634	#u[2135]
n2
o2	#*
n0.0001
o5	#^
v4635	#u[2136]
n2
o2	#*
n0.0001
o5	#^
v4636	#u[2137]
n2
o2	#*
n0.0001
o5	#^
v4637	#u[2138]
n2
o2	#*
n0.0001
o5	#^
v4638	#u[2139]
n2
o2	#*
n0.0001
o5	#^
v4639	#u[2140]
n2
o2	#*
n0.0001
o5	#^
v4640	#u[2141]
n2
o2	#*
n0.0001
o5	#^
v4641	#u[2142]
n2
o2	#*
n0.0001
o5	#^
v4642	#u[2143]
n2
o2	#*
n0.0001
o5	#^
v4643	#u[2144]
n2
o2	#*
n0.0001
o5	#^
v4644	#u[2145]
n2
o2	#*
n0.0001
o5	#^
v4645	#u[2146]
n2
o2	#*
n0.0001
o5	#^
v4646	#u[2147]
n2
o2	#*
n0.0001
o5	#^
v4647	#u[2148]
n2
o2	#*
n0.0001
o5	#^
v4648	#u[2149]
n2
o2	#*
n0.0001
o5	#^
v4649	#u[2150]
n2
o2	#*
n0.0001
o5	#^
v4650	#u[2151]
n2
o2	#*
n0.0001
o5	#^
v4651	#u[2152]
n2
o2	#*
n0.0001
o5	#^
v4652	#u[2153]
n2
o2	#*
n0.0001
o5	#^
v4653	#u[2154]
n2
o2	#*
n0.0001
o5	#^
v4654	#u[2155]
n2
o2	#*
n0.0001
o5	#^
v4655	#u[2156]
n2
o2	#*
n0.0001
o5	#^
v4656	#u[2157]
n2
o2	#*
n0.0001
o5	#^
v4657	#u[2158]
n2
o2	#*
n0.0001
o5	#^
v4658	#u[2159]
n2
o2	#*
n0.0001
o5	#^
v4659	#u[2160]
n2
o2	#*
n0.0001
o5	#^
v4660	#u[2161]
n2
o2	#*
n0.0001
o5	#^
v4661	#u[2162]
n2
o2	#*
n0.0001
o5	#^
v4662	#u[2163]
n2
o2	#*
n0.0001
o5	#^
v4663	#u[2164]
n2
o2	#*
n0.0001
o5	#^
v4664	#u[2165]
n2
o2	#*
n0.0001
o5	#^
v4665	#u[2166]
n2
o2	#*
n0.0001
o5	#^
v4666	#u[2167]
n2
o2	#*
n0.0001
o5	#^
v4667	#u[2168]
n2
o2	#*
n0.0001
o5	#^
v4668	#u[2169]
n2
o2	#*
n0.0001
o5	#^
v4669	#u[2170]
n2
o2	#*
n0.0001
o5	#^
v4670	#u[2171]
n2
o2	#*
n0.0001
o5	#^
v4671	#u[2172]
n2
o2	#*
n0.0001
o5	#^
v4672	#u[2173]
n2
o2	#*
n0.0001
o5	#^
v4673	#u[2174]
n2
o2	#*
n0.0001
o5	#^
v4674	#u[2175]
n2
o2	#*
n0.0001
o5	#^
v4675	#u[2176]
n2
o2	#*
n0.0001
o5	#^
v4676	#u[2177]
n2
o2	#*
n0.0001
o5	#^
v4677	#u[2178]
n2
o2	#*
n0.0001
o5	#^
v4678	#u[2179]
n2
o2	#*
n0.0001
o5	#^
v4679	#u[2180]
n2
o2	#*
n0.0001
o5	#^
v4680	#u[2181]
n2
o2	#*
n0.0001
o5	#^
v4681	#u[2182]
n2
o2	#*
n0.0001
o5	#^
v4682	#u[2183]
n2
o2	#*
n0.0001
o5	#^
v4683	#u[2184]
n2
o2	#*
n0.0001
o5	#^
v4684	#u[2185]
n2
o2	#*
n0.0001
o5	#^
v4685	#u[2186]
n2
o2	#*
n0.0001
o5	#^
v4686	#u[2187]
n2
o2	#*
n0.0001
o5	#^
v4687	#u[2188]
n2
o2	#*
n0.0001
o5	#^
v4688	#u[2189]
n2
o2	#*
n0.0001
o5	#^
v4689	#u[2190]
n2
o2	#*
n0.0001
o5	#^
v4690	#u[2191]
n2
o2	#*
n0.0001
o5	#^
v4691	#u[2192]
n2
o2	#*
n0.0001
o5	#^
v4692	#u[2193]
n2
o2	#*
n0.0001
o5	#^
v4693	#u[2194]
n2
o2	#*
n0.0001
o5	#^
v4694	#u[2195]
n2
o2	#*
n0.0001
o5	#^
v4695	#u[2196]
n2
o2	#*
n0.0001
o5	#^
v4696	#u[2197]
n2
o2	#*
n0.0001
o5	#^
v4697	#u[2198]
n2
o2	#*
n0.0001
o5	#^
v4698	#u[2199]
n2
o2	#*
n0.0001
o5	#^
v4699	#u[2200]
n2
o2	#*
n0.0001
o5	#^
v4700	#u[2201]
n2
o2	#*
n0.0001
o5	#^
v4701	#u[2202]
n2
o2	#*
n0.0001
o5	#^
v4702	#u[2203]
n2
o2	#*
n0.0001
o5	#^
v4703	#u[2204]
n2
o2	#*
n0.0001
o5	#^
v4704	#u[2205]
n2
o2	#*
n0.0001
o5	#^
v4705	#u[2206]
n2
o2	#*
n0.0001
o5	#^
v4706	#u[2207]
n2
o2	#*
n0.0001
o5	#^
v4707	#u[2208]
n2
o2	#*
n0.0001
o5	#^
v4708	#u[2209]
n2
o2	#*
n0.0001
o5	#^
v4709	#u[2210]
n2
o2	#*
n0.0001
o5	#^
v4710	#u[2211]
n2
o2	#*
n0.0001
o5	#^
v4711	#u[2212]
n2
o2	#*
n0.0001
o5	#^
v4712	#u[2213]
n2
o2	#*
n0.0001
o5	#^
v4713	#u[2214]
n2
o2	#*
n0.0001
o5	#^
v4714	#u[2215]
n2
o2	#*
n0.0001
o5	#^
v4715	#u[2216]
n2
o2	#*
n0.0001
o5	#^
v4716	#u[2217]
n2
o2	#*
n0.0001
o5	#^
v4717	#u[2218]
n2
o2	#*
n0.0001
o5	#^
v4718	#u[2219]
n2
o2	#*
n0.0001
o5	#^
v4719	#u[2220]
n2
o2	#*
n0.0001
o5	#^
v4720	#u[2221]
n2
o2	#*
n0.0001
o5	#^
v4721	#u[2222]
n2
o2	#*
n0.0001
o5	#^
v4722	#u[2223]
n2
o2	#*
n0.0001
o5	#^
v4723	#u[2224]
n2
o2	#*
n0.0001
o5	#^
v4724	#u[2225]
n2
o2	#*
n0.0001
o5	#^
v4725	#u[2226]
n2
o2	#*
n0.0001
o5	#^
v4726	#u[2227]
n2
o2	#*
n0.0001
o5	#^
v4727	#u[2228]
n2
o2	#*
n0.0001
o5	#^
v4728	#u[2229]
n2
o2	#*
n0.0001
o5	#^
v4729	#u[2230]
n2
o2	#*
n0.0001
o5	#^
v4730	#u[2231]
n2
o2	#*
n0.0001
o5	#^
v4731	#u[2232]
n2
o2	#*
n0.0001
o5	#^
v4732	#u[2233]
n2
o2	#*
n0.0001
o5	#^
v4733	#u[2234]
n2
o2	#*
n0.0001
o5	#^
v4734	#u[2235]
n2
o2	#*
n0.0001
o5	#^
v4735	#u[2236]
n2
o2	#*
n0.0001
o5	#^
v4736	#u[2237]
n2
o2	#*
n0.0001
o5	#^
v4737	#u[2238]
n2
o2	#*
n0.0001
o5	#^
v4738	#u[2239]
n2
o2	#*
n0.0001
o5	#^
v4739	#u[2240]
n2
o2	#*
n0.0001
o5	#^
v4740	#u[2241]
n2
o2	#*
n0.0001
o5	#^
v4741	#u[2242]
n2
o2	#*
n0.0001
o5	#^
v4742	#u[2243]
n2
o2	#*
n0.0001
o5	#^
v4743	#u[2244]
n2
o2	#*
n0.0001
o5	#^
v4744	#u[2245]
n2
o2	#*
n0.0001
o5	#^
v4745	#u[2246]
n2
o2	#*
n0.0001
o5	#^
v4746	#u[2247]
n2
o2	#*
n0.0001
o5	#^
v4747	#u[2248]
n2
o2	#*
n0.0001
o5	#^
v4748	#u[2249]
n2
o2	#*
n0.0001
o5	#^
v4749	#u[2250]
n2
o2	#*
n0.0001
o5	#^
v4750	#u[2251]
n2
o2	#*
n0.0001
o5	#^
v4751	#u[2252]
n2
o2	#*
n0.0001
o5	#^
v4752	#u[2253]
n2
o2	#*
n0.0001
o5	#^
v4753	#u[2254]
n2
o2	#*
n0.0001
o5	#^
v4754	#u[2255]
n2
o2	#*
n0.0001
o5	#^
v4755	#u[2256]
n2
o2	#*
n0.0001
o5	#^
v4756	#u[2257]
n2
o2	#*
n0.0001
o5	#^
v4757	#u[2258]
n2
o2	#*
n0.0001
o5	#^
v4758	#u[2259]
n2
o2	#*
n0.0001
o5	#^
v4759	#u[2260]
n2
o2	#*
n0.0001
o5	#^
v4760	#u[2261]
n2
o2	#*
n0.0001
o5	#^
v4761	#u[2262]
n2
o2	#*
n0.0001
o5	#^
v4762	#u[2263]
n2
o2	#*
n0.0001
o5	#^
v4763	#u[2264]
n2
o2	#*
n0.0001
o5	#^
v4764	#u[2265]
n2
o2	#*
n0.0001
o5	#^
v4765	#u[2266]
n2
o2	#*
n0.0001
o5	#^
v4766	#u[2267]
n2
o2	#*
n0.0001
o5	#^
v4767	#u[2268]
n2
o2	#*
n0.0001
o5	#^
v4768	#u[2269]
n2
o2	#*
n0.0001
o5	#^
v4769	#u[2270]
n2
o2	#*
n0.0001
o5	#^
v4770	#u[2271]
n2
o2	#*
n0.0001
o5	#^
v4771	#u[2272]
n2
o2	#*
n0.0001
o5	#^
v4772	#u[2273]
n2
o2	#*
n0.0001
o5	#^
v4773	#u[2274]
n2
o2	#*
n0.0001
o5	#^
v4774	#u[2275]
n2
o2	#*
n0.0001
o5	#^
v4775	#u[2276]
n2
o2	#*
n0.0001
o5	#^
v4776	#u[2277]
n2
o2	#*
n0.0001
o5	#^
v4777	#u[2278]
n2
o2	#*
n0.0001
o5	#^
v4778	#u[2279]
n2
o2	#*
n0.0001
o5	#^
v4779	#u[2280]
n2
o2	#*
n0.0001
o5	#^
v4780	#u[2281]
n2
o2	#*
n0.0001
o5	#^
v4781	#u[2282]
n2
o2	#*
n0.0001
o5	#^
v4782	#u[2283]
n2
o2	#*
n0.0001
o5	#^
v4783	#u[2284]
n2
o2	#*
n0.0001
o5	#^
v4784	#u[2285]
n2
o2	#*
n0.0001
o5	#^
v4785	#u[2286]
n2
o2	#*
n0.0001
o5	#^
v4786	#u[2287]
n2
o2	#*
n0.0001
o5	#^
v4787	#u[2288]
n2
o2	#*
n0.0001
o5	#^
v4788	#u[2289]
n2
o2	#*
n0.0001
o5	#^
v4789	#u[2290]
n2
o2	#*
n0.0001
o5	#^
v4790	#u[2291]
n2
o2	#*
n0.0001
o5	#^
v4791	#u[2292]
n2
o2	#*
n0.0001
o5	#^
v4792	#u[2293]
n2
o2	#*
n0.0001
o5	#^
v4793	#u[2294]
n2
o2	#*
n0.0001
o5	#^
v4794	#u[2295]
n2
o2	#*
n0.0001
o5	#^
v4795	#u[2296]
n2
o2	#*
n0.0001
o5	#^
v4796	#u[2297]
n2
o2	#*
n0.0001
o5	#^
v4797	#u[2298]
n2
o2	#*
n0.0001
o5	#^
v4798	#u[2299]
n2
o2	#*
n0.0001
o5	#^
v4799	#u[2300]
n2
o2	#*
n0.0001
o5	#^
v4800	#u[2301]
n2
o2	#*
n0.0001
o5	#^
v4801	#u[2302]
n2
o2	#*
n0.0001
o5	#^
v4802	#u[2303]
n2
o2	#*
n0.0001
o5	#^
v4803	#u[2304]
n2
o2	#*
n0.0001
o5	#^
v4804	#u[2305]
n2
o2	#*
n0.0001
o5	#^
v4805	#u[2306]
n2
o2	#*
n0.0001
o5	#^
v4806	#u[2307]
n2
o2	#*
n0.0001
o5	#^
v4807	#u[2308]
n2
o2	#*
n0.0001
o5	#^
v4808	#u[2309]
n2
o2	#*
n0.0001
o5	#^
v4809	#u[2310]
n2
o2	#*
n0.0001
o5	#^
v4810	#u[2311]
n2
o2	#*
n0.0001
o5	#^
v4811	#u[2312]
n2
o2	#*
n0.0001
o5	#^
v4812	#u[2313]
n2
o2	#*
n0.0001
o5	#^
v4813	#u[2314]
n2
o2	#*
n0.0001
o5	#^
v4814	#u[2315]
n2
o2	#*
n0.0001
o5	#^
v4815	#u[2316]
n2
o2	#*
n0.0001
o5	#^
v4816	#u[2317]
n2
o2	#*
n0.0001
o5	#^
v4817	#u[2318]
n2
o2	#*
n0.0001
o5	#^
v4818	#u[2319]
n2
o2	#*
n0.0001
o5	#^
v4819	#u[2320]
n2
o2	#*
n0.0001
o5	#^
v4820	#u[2321]
n2
o2	#*
n0.0001
o5	#^
v4821	#u[2322]
n2
o2	#*
n0.0001
o5	#^
v4822	#u[2323]
n2
o2	#*
n0.0001
o5	#^
v4823	#u[2324]
n2
o2	#*
n0.0001
o5	#^
v4824	#u[2325]
n2
o2	#*
n0.0001
o5	#^
v4825	#u[2326]
n2
o2	#*
n0.0001
o5	#^
v4826	#u[2327]
n2
o2	#*
n0.0001
o5	#^
v4827	#u[2328]
n2
o2	#*
n0.0001
o5	#^
v4828	#u[2329]
n2
o2	#*
n0.0001
o5	#^
v4829	#u[2330]
n2
o2	#*
n0.0001
o5	#^
v4830	#u[2331]
n2
o2	#*
n0.0001
o5	#^
v4831	#u[2332]
n2
o2	#*
n0.0001
o5	#^
v4832	#u[2333]
n2
o2	#*
n0.0001
o5	#^
v4833	#u[2334]
n2
o2	#*
n0.0001
o5	#^
v4834	#u[2335]
n2
o2	#*
n0.0001
o5	#^
v4835	#u[2336]
n2
o2	#*
n0.0001
o5	#^
v4836	#u[2337]
n2
o2	#*
n0.0001
o5	#^
v4837	#u[2338]
n2
o2	#*
n0.0001
o5	#^
v4838	#u[2339]
n2
o2	#*
n0.0001
o5	#^
v4839	#u[2340]
n2
o2	#*
n0.0001
o5	#^
v4840	#u[2341]
n2
o2	#*
n0.0001
o5	#^
v4841	#u[2342]
n2
o2	#*
n0.0001
o5	#^
v4842	#u[2343]
n2
o2	#*
n0.0001
o5	#^
v4843	#u[2344]
n2
o2	#*
n0.0001
o5	#^
v4844	#u[2345]
n2
o2	#*
n0.0001
o5	#^
v4845	#u[2346]
n2
o2	#*
n0.0001
o5	#^
v4846	#u[2347]
n2
o2	#*
n0.0001
o5	#^
v4847	#u[2348]
n2
o2	#*
n0.0001
o5	#^
v4848	#u[2349]
n2
o2	#*
n0.0001
o5	#^
v4849	#u[2350]
n2
o2	#*
n0.0001
o5	#^
v4850	#u[2351]
n2
o2	#*
n0.0001
o5	#^
v4851	#u[2352]
n2
o2	#*
n0.0001
o5	#^
v4852	#u[2353]
n2
o2	#*
n0.0001
o5	#^
v4853	#u[2354]
n2
o2	#*
n0.0001
o5	#^
v4854	#u[2355]
n2
o2	#*
n0.0001
o5	#^
v4855	#u[2356]
n2
o2	#*
n0.0001
o5	#^
v4856	#u[2357]
n2
o2	#*
n0.0001
o5	#^
v4857	#u[2358]
n2
o2	#*
n0.0001
o5	#^
v4858	#u[2359]
n2
o2	#*
n0.0001
o5	#^
v4859	#u[2360]
n2
o2	#*
n0.0001
o5	#^
v4860	#u[2361]
n2
o2	#*
n0.0001
o5	#^
v4861	#u[2362]
n2
o2	#*
n0.0001
o5	#^
v4862	#u[2363]
n2
o2	#*
n0.0001
o5	#^
v4863	#u[2364]
n2
o2	#*
n0.0001
o5	#^
v4864	#u[2365]
n2
o2	#*
n0.0001
o5	#^
v4865	#u[2366]
n2
o2	#*
n0.0001
o5	#^
v4866	#u[2367]
n2
o2	#*
n0.0001
o5	#^
v4867	#u[2368]
n2
o2	#*
n0.0001
o5	#^
v4868	#u[2369]
n2
o2	#*
n0.0001
o5	#^
v4869	#u[2370]
n2
o2	#*
n0.0001
o5	#^
v4870	#u[2371]
n2
o2	#*
n0.0001
o5	#^
v4871	#u[2372]
n2
o2	#*
n0.0001
o5	#^
v4872	#u[2373]
n2
o2	#*
n0.0001
o5	#^
v4873	#u[2374]
n2
o2	#*
n0.0001
o5	#^
v4874	#u[2375]
n2
o2	#*
n0.0001
o5	#^
v4875	#u[2376]
n2
o2	#*
n0.0001
o5	#^
v4876	#u[2377]
n2
o2	#*
n0.0001
o5	#^
v4877	#u[2378]
n2
o2	#*
n0.0001
o5	#^
v4878	#u[2379]
n2
o2	#*
n0.0001
o5	#^
v4879	#u[2380]
n2
o2	#*
n0.0001
o5	#^
v4880	#u[2381]
n2
o2	#*
n0.0001
o5	#^
v4881	#u[2382]
n2
o2	#*
n0.0001
o5	#^
v4882	#u[2383]
n2
o2	#*
n0.0001
o5	#^
v4883	#u[2384]
n2
o2	#*
n0.0001
o5	#^
v4884	#u[2385]
n2
o2	#*
n0.0001
o5	#^
v4885	#u[2386]
n2
o2	#*
n0.0001
o5	#^
v4886	#u[2387]
n2
o2	#*
n0.0001
o5	#^
v4887	#u[2388]
n2
o2	#*
n0.0001
o5	#^
v4888	#u[2389]
n2
o2	#*
n0.0001
o5	#^
v4889	#u[2390]
n2
o2	#*
n0.0001
o5	#^
v4890	#u[2391]
n2
o2	#*
n0.0001
o5	#^
v4891	#u[2392]
n2
o2	#*
n0.0001
o5	#^
v4892	#u[2393]
n2
o2	#*
n0.0001
o5	#^
v4893	#u[2394]
n2
o2	#*
n0.0001
o5	#^
v4894	#u[2395]
n2
o2	#*
n0.0001
o5	#^
v4895	#u[2396]
n2
o2	#*
n0.0001
o5	#^
v4896	#u[2397]
n2
o2	#*
n0.0001
o5	#^
v4897	#u[2398]
n2
o2	#*
n0.0001
o5	#^
v4898	#u[2399]
n2
o2	#*
n0.0001
o5	#^
v4899	#u[2400]
n2
o2	#*
n0.0001
o5	#^
v4900	#u[2401]
n2
o2	#*
n0.0001
o5	#^
v4901	#u[2402]
n2
o2	#*
n0.0001
o5	#^
v4902	#u[2403]
n2
o2	#*
n0.0001
o5	#^
v4903	#u[2404]
n2
o2	#*
n0.0001
o5	#^
v4904	#u[2405]
n2
o2	#*
n0.0001
o5	#^
v4905	#u[2406]
n2
o2	#*
n0.0001
o5	#^
v4906	#u[2407]
n2
o2	#*
n0.0001
o5	#^
v4907	#u[2408]
n2
o2	#*
n0.0001
o5	#^
v4908	#u[2409]
n2
o2	#*
n0.0001
o5	#^
v4909	#u[2410]
n2
o2	#*
n0.0001
o5	#^
v4910	#u[2411]
n2
o2	#*
n0.0001
o5	#^
v4911	#u[2412]
n2
o2	#*
n0.0001
o5	#^
v4912	#u[2413]
n2
o2	#*
n0.0001
o5	#^
v4913	#u[2414]
n2
o2	#*
n0.0001
o5	#^
v4914	#u[2415]
n2
o2	#*
n0.0001
o5	#^
v4915	#u[2416]
n2
o2	#*
n0.0001
o5	#^
v4916	#u[2417]
n2
o2	#*
n0.0001
o5	#^
v4917	#u[2418]
n2
o2	#*
n0.0001
o5	#^
v4918	#u[2419]
n2
o2	#*
n0.0001
o5	#^
v4919	#u[2420]
n2
o2	#*
n0.0001
o5	#^
v4920	#u[2421]
n2
o2	#*
n0.0001
o5	#^
v4921	#u[2422]
n2
o2	#*
n0.0001
o5	#^
v4922	#u[2423]
n2
o2	#*
n0.0001
o5	#^
v4923	#u[2424]
n2
o2	#*
n0.0001
o5	#^
v4924	#u[2425]
n2
o2	#*
n0.0001
o5	#^
v4925	#u[2426]
n2
o2	#*
n0.0001
o5	#^
v4926	#u[2427]
n2
o2	#*
n0.0001
o5	#^
v4927	#u[2428]
n2
o2	#*
n0.0001
o5	#^
v4928	#u[2429]
n2
o2	#*
n0.0001
o5	#^
v4929	#u[2430]
n2
o2	#*
n0.0001
o5	#^
v4930	#u[2431]
n2
o2	#*
n0.0001
o5	#^
v4931	#u[2432]
n2
o2	#*
n0.0001
o5	#^
v4932	#u[2433]
n2
o2	#*
n0.0001
o5	#^
v4933	#u[2434]
n2
o2	#*
n0.0001
o5	#^
v4934	#u[2435]
n2
o2	#*
n0.0001
o5	#^
v4935	#u[2436]
n2
o2	#*
n0.0001
o5	#^
v4936	#u[2437]
n2
o2	#*
n0.0001
o5	#^
v4937	#u[2438]
n2
o2	#*
n0.0001
o5	#^
v4938	#u[2439]
n2
o2	#*
n0.0001
o5	#^
v4939	#u[2440]
n2
o2	#*
n0.0001
o5	#^
v4940	#u[2441]
n2
o2	#*
n0.0001
o5	#^
v4941	#u[2442]
n2
o2	#*
n0.0001
o5	#^
v4942	#u[2443]
n2
o2	#*
n0.0001
o5	#^
v4943	#u[2444]
n2
o2	#*
n0.0001
o5	#^
v4944	#u[2445]
n2
o2	#*
n0.0001
o5	#^
v4945	#u[2446]
n2
o2	#*
n0.0001
o5	#^
v4946	#u[2447]
n2
o2	#*
n0.0001
o5	#^
v4947	#u[2448]
n2
o2	#*
n0.0001
o5	#^
v4948	#u[2449]
n2
o2	#*
n0.0001
o5	#^
v4949	#u[2450]
n2
o2	#*
n0.0001
o5	#^
v4950	#u[2451]
n2
o2	#*
n0.0001
o5	#^
v4951	#u[2452]
n2
o2	#*
n0.0001
o5	#^
v4952	#u[2453]
n2
o2	#*
n0.0001
o5	#^
v4953	#u[2454]
n2
o2	#*
n0.0001
o5	#^
v4954	#u[2455]
n2
o2	#*
n0.0001
o5	#^
v4955	#u[2456]
n2
o2	#*
n0.0001
o5	#^
v4956	#u[2457]
n2
o2	#*
n0.0001
o5	#^
v4957	#u[2458]
n2
o2	#*
n0.0001
o5	#^
v4958	#u[2459]
n2
o2	#*
n0.0001
o5	#^
v4959	#u[2460]
n2
o2	#*
n0.0001
o5	#^
v4960	#u[2461]
n2
o2	#*
n0.0001
o5	#^
v4961	#u[2462]
n2
o2	#*
n0.0001
o5	#^
v4962	#u[2463]
n2
o2	#*
n0.0001
o5	#^
v4963	#u[2464]
n2
o2	#*
n0.0001
o5	#^
v4964	#u[2465]
n2
o2	#*
n0.0001
o5	#^
v4965	#u[2466]
n2
o2	#*
n0.0001
o5	#^
v4966	#u[2467]
n2
o2	#*
n0.0001
o5	#^
v4967	#u[2468]
n2
o2	#*
n0.0001
o5	#^
v4968	#u[2469]
n2
o2	#*
n0.0001
o5	#^
v4969	#u[2470]
n2
o2	#*
n0.0001
o5	#^
v4970	#u[2471]
n2
o2	#*
n0.0001
o5	#^
v4971	#u[2472]
n2
o2	#*
n0.0001
o5	#^
v4972	#u[2473]
n2
o2	#*
n0.0001
o5	#^
v4973	#u[2474]
n2
o2	#*
n0.0001
o5	#^
v4974	#u[2475]
n2
o2	#*
n0.0001
o5	#^
v4975	#u[2476]
n2
o2	#*
n0.0001
o5	#^
v4976	#u[2477]
n2
o2	#*
n0.0001
o5	#^
v4977	#u[2478]
n2
o2	#*
n0.0001
o5	#^
v4978	#u[2479]
n2
o2	#*
n0.0001
o5	#^
v4979	#u[2480]
n2
o2	#*
n0.0001
o5	#^
v4980	#u[2481]
n2
o2	#*
n0.0001
o5	#^
v4981	#u[2482]
n2
o2	#*
n0.0001
o5	#^
v4982	#u[2483]
n2
o2	#*
n0.0001
o5	#^
v4983	#u[2484]
n2
o2	#*
n0.0001
o5	#^
v4984	#u[2485]
n2
o2	#*
n0.0001
o5	#^
v4985	#u[2486]
n2
o2	#*
n0.0001
o5	#^
v4986	#u[2487]
n2
o2	#*
n0.0001
o5	#^
v4987	#u[2488]
n2
o2	#*
n0.0001
o5	#^
v4988	#u[2489]
n2
o2	#*
n0.0001
o5	#^
v4989	#u[2490]
n2
o2	#*
n0.0001
o5	#^
v4990	#u[2491]
n2
o2	#*
n0.0001
o5	#^
v4991	#u[2492]
n2
o2	#*
n0.0001
o5	#^
v4992	#u[2493]
n2
o2	#*
n0.0001
o5	#^
v4993	#u[2494]
n2
o2	#*
n0.0001
o5	#^
v4994	#u[2495]
n2
o2	#*
n0.0001
o5	#^
v4995	#u[2496]
n2
o2	#*
n0.0001
o5	#^
v4996	#u[2497]
n2
o2	#*
n0.0001
o5	#^
v4997	#u[2498]
n2
o2	#*
n0.0001
o5	#^
v4998	#u[2499]
n2
o2	#*
n0.0001
o5	#^
v4999	#u[2500]
n2
n6.666666666666667e-05
x5000	# initial guess
0 0.0	#x[1]
1 0.0	#x[2]
2 0.0	#x[3]
3 0.0	#x[4]
4 0.0	#x[5]
5 0.0	#x[6]
6 0.0	#x[7]
7 0.0	#x[8]
8 0.0	#x[9]
9 0.0	#x[10]
10 0.0	#x[11]
11 0.0	#x[12]
12 0.0	#x[13]
13 0.0	#x[14]
14 0.0	#x[15]
15 0.0	#x[16]
16 0.0	#x[17]
17 0.0	#x[18]
18 0.0	#x[19]
19 0.0	#x[20]
20 0.0	#x[21]
21 0.0	#x[22]
22 0.0	#x[23]
23 0.0	#x[24]
24 0.0	#x[25]
25 0.0	#x[26]
26 0.0	#x[27]
27 0.0	#x[28]
28 0.0	#x[29]
29 0.0	#x[30]
30 0.0	#x[31]
31 0.0	#x[32]
32 0.0	#x[33]
33 0.0	#x[34]
34 0.0	#x[35]
35 0.0	#x[36]
36 0.0	#x[37]
37 0.0	#x[38]
38 0.0	#x[39]
39 0.0	#x[40]
40 0.0	#x[41]
41 0.0	#x[42]
42 0.0	#x[43]
43 0.0	#x[44]
44 0.0	#x[45]
45 0.0	#x[46]
46 0.0	#x[47]
47 0.0	#x[48]
48 0.0	#x[49]
49 0.0	#x[50]
50 0.0	#x[51]
51 0.0	#x[52]
52 0.0	#x[53]
53 0.0	#x[54]
54 0.0	#x[55]
55 0.0	#x[56]
56 0.0	#x[57]
57 0.0	#x[58]
58 0.0	#x[59]
59 0.0	#x[60]
60 0.0	#x[61]
61 0.0	#x[62]
62 0.0	#x[63]
63 0.0	#x[64]
64 0.0	#x[65]
65 0.0	#x[66]
66 0.0	#x[67]
67 0.0	#x[68]
68 0.0	#x[69]
69 0.0	#x[70]
70 0.0	#x[71]
71 0.0	#x[72]
72 0.0	#x[73]
73 0.0	#x[74]
74 0.0	#x[75]
75 0.0	#x[76]
76 0.0	#x[77]
77 0.0	#x[78]
78 0.0	#x[79]
79 0.0	#x[80]
80 0.0	#x[81]
81 0.0	#x[82]
82 0.0	#x[83]
83 0.0	#x[84]
84 0.0	#x[85]
85 0.0	#x[86]
86 0.0	#x[87]
87 0.0	#x[88]
88 0.0	#x[89]
89 0.0	#x[90]
90 0.0	#x[91]
91 0.0	#x[92]
92 0.0	#x[93]
93 0.0	#x[94]
94 0.0	#x[95]
95 0.0	#x[96]
96 0.0	#x[97]
97 0.0	#x[98]
98 0.0	#x[99]
99 0.0	#x[100]
100 0.0	#x[101]
101 0.0	#x[102]
102 0.0	#x[103]
103 0.0	#x[104]
104 0.0	#x[105]
105 0.0	#x[106]
106 0.0	#x[107]
107 0.0	#x[108]
108 0.0	#x[109]
109 0.0	#x[110]
110 0.0	#x[111]
111 0.0	#x[112]
112 0.0	#x[113]
113 0.0	#x[114]
114 0.0	#x[115]
115 0.0	#x[116]
116 0.0	#x[117]
117 0.0	#x[118]
118 0.0	#x[119]
119 0.0	#x[120]
120 0.0	#x[121]
121 0.0	#x[122]
122 0.0	#x[123]
123 0.0	#x[124]
124 0.0	#x[125]
125 0.0	#x[126]
126 0.0	#x[127]
127 0.0	#x[128]
128 0.0	#x[129]
129 0.0	#x[130]
130 0.0	#x[131]
131 0.0	#x[132]
132 0.0	#x[133]
133 0.0	#x[134]
134 0.0	#x[135]
135 0.0	#x[136]
136 0.0	#x[137]
137 0.0	#x[138]
138 0.0	#x[139]
139 0.0	#x[140]
140 0.0	#x[141]
141 0.0	#x[142]
142 0.0	#x[143]
143 0.0	#x[144]
144 0.0	#x[145]
145 0.0	#x[146]
146 0.0	#x[147]
147 0.0	#x[148]
148 0.0	#x[149]
149 0.0	#x[150]
150 0.0	#x[151]
151 0.0	#x[152]
152 0.0	#x[153]
153 0.0	#x[154]
154 0.0	#x[155]
155 0.0	#x[156]
156 0.0	#x[157]
157 0.0	#x[158]
158 0.0	#x[159]
159 0.0	#x[160]
160 0.0	#x[161]
161 0.0	#x[162]
162 0.0	#x[163]
163 0.0	#x[164]
164 0.0	#x[165]
165 0.0	#x[166]
166 0.0	#x[167]
167 0.0	#x[168]
168 0.0	#x[169]
169 0.0	#x[170]
170 0.0	#x[171]
171 0.0	#x[172]
172 0.0	#x[173]
173 0.0	#x[174]
174 0.0	#x[175]
175 0.0	#x[176]
176 0.0	#x[177]
177 0.0	#x[178]
178 0.0	#x[179]
179 0.0	#x[180]
180 0.0	#x[181]
181 0.0	#x[182]
182 0.0	#x[183]
183 0.0	#x[184]
184 0.0	#x[185]
185 0.0	#x[186]
186 0.0	#x[187]
187 0.0	#x[188]
188 0.0	#x[189]
189 0.0	#x[190]
190 0.0	#x[191]
191 0.0	#x[192]
192 0.0	#x[193]
193 0.0	#x[194]
194 0.0	#x[195]
195 0.0	#x[196]
196 0.0	#x[197]
197 0.0	#x[198]
198 0.0	#x[199]
199 0.0	#x[200]
200 0.0	#x[201]
201 0.0	#x[202]
202 0.0	#x[203]
203 0.0	#x[204]
204 0.0	#x[205]
205 0.0	#x[206]
206 0.0	#x[207]
207 0.0	#x[208]
208 0.0	#x[209]
209 0.0	#x[210]
210 0.0	#x[211]
211 0.0	#x[212]
212 0.0	#x[213]
213 0.0	#x[214]
214 0.0	#x[215]
215 0.0	#x[216]
216 0.0	#x[217]
217 0.0	#x[218]
218 0.0	#x[219]
219 0.0	#x[220]
220 0.0	#x[221]
221 0.0	#x[222]
222 0.0	#x[223]
223 0.0	#x[224]
224 0.0	#x[225]
225 0.0	#x[226]
226 0.0	#x[227]
227 0.0	#x[228]
228 0.0	#x[229]
229 0.0	#x[230]
230 0.0	#x[231]
231 0.0	#x[232]
232 0.0	#x[233]
233 0.0	#x[234]
234 0.0	#x[235]
235 0.0	#x[236]
236 0.0	#x[237]
237 0.0	#x[238]
238 0.0	#x[239]
239 0.0	#x[240]
240 0.0	#x[241]
241 0.0	#x[242]
242 0.0	#x[243]
243 0.0	#x[244]
244 0.0	#x[245]
245 0.0	#x[246]
246 0.0	#x[247]
247 0.0	#x[248]
248 0.0	#x[249]
249 0.0	#x[250]
250 0.0	#x[251]
251 0.0	#x[252]
252 0.0	#x[253]
253 0.0	#x[254]
254 0.0	#x[255]
255 0.0	#x[256]
256 0.0	#x[257]
257 0.0	#x[258]
258 0.0	#x[259]
259 0.0	#x[260]
260 0.0	#x[261]
261 0.0	#x[262]
262 0.0	#x[263]
263 0.0	#x[264]
264 0.0	#x[265]
265 0.0	#x[266]
266 0.0	#x[267]
267 0.0	#x[268]
268 0.0	#x[269]
269 0.0	#x[270]
270 0.0	#x[271]
271 0.0	#x[272]
272 0.0	#x[273]
273 0.0	#x[274]
274 0.0	#x[275]
275 0.0	#x[276]
276 0.0	#x[277]
277 0.0	#x[278]
278 0.0	#x[279]
279 0.0	#x[280]
280 0.0	#x[281]
281 0.0	#x[282]
282 0.0	#x[283]
283 0.0	#x[284]
284 0.0	#x[285]
285 0.0	#x[286]
286 0.0	#x[287]
287 0.0	#x[288]
288 0.0	#x[289]
289 0.0	#x[290]
290 0.0	#x[291]
291 0.0	#x[292]
292 0.0	#x[293]
293 0.0	#x[294]
294 0.0	#x[295]
295 0.0	#x[296]
296 0.0	#x[297]
297 0.0	#x[298]
298 0.0	#x[299]
299 0.0	#x[300]
300 0.0	#x[301]
301 0.0	#x[302]
302 0.0	#x[303]
303 0.0	#x[304]
304 0.0	#x[305]
305 0.0	#x[306]
306 0.0	#x[307]
307 0.0	#x[308]
308 0.0	#x[309]
309 0.0	#x[310]
310 0.0	#x[311]
311 0.0	#x[312]
312 0.0	#x[313]
313 0.0	#x[314]
314 0.0	#x[315]
315 0.0	#x[316]
316 0.0	#x[317]
317 0.0	#x[318]
318 0.0	#x[319]
319 0.0	#x[320]
320 0.0	#x[321]
321 0.0	#x[322]
322 0.0	#x[323]
323 0.0	#x[324]
324 0.0	#x[325]
325 0.0	#x[326]
326 0.0	#x[327]
327 0.0	#x[328]
328 0.0	#x[329]
329 0.0	#x[330]
330 0.0	#x[331]
331 0.0	#x[332]
332 0.0	#x[333]
333 0.0	#x[334]
334 0.0	#x[335]
335 0.0	#x[336]
336 0.0	#x[337]
337 0.0	#x[338]
338 0.0	#x[339]
339 0.0	#x[340]
340 0.0	#x[341]
341 0.0	#x[342]
342 0.0	#x[343]
343 0.0	#x[344]
344 0.0	#x[345]
345 0.0	#x[346]
346 0.0	#x[347]
347 0.0	#x[348]
348 0.0	#x[349]
349 0.0	#x[350]
350 0.0	#x[351]
351 0.0	#x[352]
352 0.0	#x[353]
353 0.0	#x[354]
354 0.0	#x[355]
355 0.0	#x[356]
356 0.0	#x[357]
357 0.0	#x[358]
358 0.0	#x[359]
359 0.0	#x[360]
360 0.0	#x[361]
361 0.0	#x[362]
362 0.0	#x[363]
363 0.0	#x[364]
364 0.0	#x[365]
365 0.0	#x[366]
366 0.0	#x[367]
367 0.0	#x[368]
368 0.0	#x[369]
369 0.0	#x[370]
370 0.0	#x[371]
371 0.0	#x[372]
372 0.0	#x[373]
373 0.0	#x[374]
374 0.0	#x[375]
375 0.0	#x[376]
376 0.0	#x[377]
377 0.0	#x[378]
378 0.0	#x[379]
379 0.0	#x[380]
380 0.0	#x[381]
381 0.0	#x[382]
382 0.0	#x[383]
383 0.0	#x[384]
384 0.0	#x[385]
385 0.0	#x[386]
386 0.0	#x[387]
387 0.0	#x[388]
388 0.0	#x[389]
389 0.0	#x[390]
390 0.0	#x[391]
391 0.0	#x[392]
392 0.0	#x[393]
393 0.0	#x[394]
394 0.0	#x[395]
395 0.0	#x[396]
396 0.0	#x[397]
397 0.0	#x[398]
398 0.0	#x[399]
399 0.0	#x[400]
400 0.0	#x[401]
401 0.0	#x[402]
402 0.0	#x[403]
403 0.0	#x[404]
404 0.0	#x[405]
405 0.0	#x[406]
406 0.0	#x[407]
407 0.0	#x[408]
408 0.0	#x[409]
409 0.0	#x[410]
410 0.0	#x[411]
411 0.0	#x[412]
412 0.0	#x[413]
413 0.0	#x[414]
414 0.0	#x[415]
415 0.0	#x[416]
416 0.0	#x[417]
417 0.0	#x[418]
418 0.0	#x[419]
419 0.0	#x[420]
420 0.0	#x[421]
421 0.0	#x[422]
422 0.0	#x[423]
423 0.0	#x[424]
424 0.0	#x[425]
425 0.0	#x[426]
426 0.0	#x[427]
427 0.0	#x[428]
428 0.0	#x[429]
429 0.0	#x[430]
430 0.0	#x[431]
431 0.0	#x[432]
432 0.0	#x[433]
433 0.0	#x[434]
434 0.0	#x[435]
435 0.0	#x[436]
436 0.0	#x[437]
437 0.0	#x[438]
438 0.0	#x[439]
439 0.0	#x[440]
440 0.0	#x[441]
441 0.0	#x[442]
442 0.0	#x[443]
443 0.0	#x[444]
444 0.0	#x[445]
445 0.0	#x[446]
446 0.0	#x[447]
447 0.0	#x[448]
448 0.0	#x[449]
449 0.0	#x[450]
450 0.0	#x[451]
451 0.0	#x[452]
452 0.0	#x[453]
453 0.0	#x[454]
454 0.0	#x[455]
455 0.0	#x[456]
456 0.0	#x[457]
457 0.0	#x[458]
458 0.0	#x[459]
459 0.0	#x[460]
460 0.0	#x[461]
461 0.0	#x[462]
462 0.0	#x[463]
463 0.0	#x[464]
464 0.0	#x[465]
465 0.0	#x[466]
466 0.0	#x[467]
467 0.0	#x[468]
468 0.0	#x[469]
469 0.0	#x[470]
470 0.0	#x[471]
471 0.0	#x[472]
472 0.0	#x[473]
473 0.0	#x[474]
474 0.0	#x[475]
475 0.0	#x[476]
476 0.0	#x[477]
477 0.0	#x[478]
478 0.0	#x[479]
479 0.0	#x[480]
480 0.0	#x[481]
481 0.0	#x[482]
482 0.0	#x[483]
483 0.0	#x[484]
484 0.0	#x[485]
485 0.0	#x[486]
486 0.0	#x[487]
487 0.0	#x[488]
488 0.0	#x[489]
489 0.0	#x[490]
490 0.0	#x[491]
491 0.0	#x[492]
492 0.0	#x[493]
493 0.0	#x[494]
494 0.0	#x[495]
495 0.0	#x[496]
496 0.0	#x[497]
497 0.0	#x[498]
498 0.0	#x[499]
499 0.0	#x[500]
500 0.0	#x[501]
501 0.0	#x[502]
502 0.0	#x[503]
503 0.0	#x[504]
504 0.0	#x[505]
505 0.0	#x[506]
506 0.0	#x[507]
507 0.0	#x[508]
508 0.0	#x[509]
509 0.0	#x[510]
510 0.0	#x[511]
511 0.0	#x[512]
512 0.0	#x[513]
513 0.0	#x[514]
514 0.0	#x[515]
515 0.0	#x[516]
516 0.0	#x[517]
517 0.0	#x[518]
518 0.0	#x[519]
519 0.0	#x[520]
520 0.0	#x[521]
521 0.0	#x[522]
522 0.0	#x[523]
523 0.0	#x[524]
524 0.0	#x[525]
525 0.0	#x[526]
526 0.0	#x[527]
527 0.0	#x[528]
528 0.0	#x[529]
529 0.0	#x[530]
530 0.0	#x[531]
531 0.0	#x[532]
532 0.0	#x[533]
533 0.0	#x[534]
534 0.0	#x[535]
535 0.0	#x[536]
536 0.0	#x[537]
537 0.0	#x[538]
538 0.0	#x[539]
539 0.0	#x[540]
540 0.0	#x[541]
541 0.0	#x[542]
542 0.0	#x[543]
543 0.0	#x[544]
544 0.0	#x[545]
545 0.0	#x[546]
546 0.0	#x[547]
547 0.0	#x[548]
548 0.0	#x[549]
549 0.0	#x[550]
550 0.0	#x[551]
551 0.0	#x[552]
552 0.0	#x[553]
553 0.0	#x[554]
554 0.0	#x[555]
555 0.0	#x[556]
556 0.0	#x[557]
557 0.0	#x[558]
558 0.0	#x[559]
559 0.0	#x[560]
560 0.0	#x[561]
561 0.0	#x[562]
562 0.0	#x[563]
563 0.0	#x[564]
564 0.0	#x[565]
565 0.0	#x[566]
566 0.0	#x[567]
567 0.0	#x[568]
568 0.0	#x[569]
569 0.0	#x[570]
570 0.0	#x[571]
571 0.0	#x[572]
572 0.0	#x[573]
573 0.0	#x[574]
574 0.0	#x[575]
575 0.0	#x[576]
576 0.0	#x[577]
577 0.0	#x[578]
578 0.0	#x[579]
579 0.0	#x[580]
580 0.0	#x[581]
581 0.0	#x[582]
582 0.0	#x[583]
583 0.0	#x[584]
584 0.0	#x[585]
585 0.0	#x[586]
586 0.0	#x[587]
587 0.0	#x[588]
588 0.0	#x[589]
589 0.0	#x[590]
590 0.0	#x[591]
591 0.0	#x[592]
592 0.0	#x[593]
593 0.0	#x[594]
594 0.0	#x[595]
595 0.0	#x[596]
596 0.0	#x[597]
597 0.0	#x[598]
598 0.0	#x[599]
599 0.0	#x[600]
600 0.0	#x[601]
601 0.0	#x[602]
602 0.0	#x[603]
603 0.0	#x[604]
604 0.0	#x[605]
605 0.0	#x[606]
606 0.0	#x[607]
607 0.0	#x[608]
608 0.0	#x[609]
609 0.0	#x[610]
610 0.0	#x[611]
611 0.0	#x[612]
612 0.0	#x[613]
613 0.0	#x[614]
614 0.0	#x[615]
615 0.0	#x[616]
616 0.0	#x[617]
617 0.0	#x[618]
618 0.0	#x[619]
619 0.0	#x[620]
620 0.0	#x[621]
621 0.0	#x[622]
622 0.0	#x[623]
623 0.0	#x[624]
624 0.0	#x[625]
625 0.0	#x[626]
626 0.0	#x[627]
627 0.0	#x[628]
628 0.0	#x[629]
629 0.0	#x[630]
630 0.0	#x[631]
631 0.0	#x[632]
632 0.0	#x[633]
633 0.0	#x[634]
634 0.0	#x[635]
635 0.0	#x[636]
636 0.0	#x[637]
637 0.0	#x[638]
638 0.0	#x[639]
639 0.0	#x[640]
640 0.0	#x[641]
641 0.0	#x[642]
642 0.0	#x[643]
643 0.0	#x[644]
644 0.0	#x[645]
645 0.0	#x[646]
646 0.0	#x[647]
647 0.0	#x[648]
648 0.0	#x[649]
649 0.0	#x[650]
650 0.0	#x[651]
651 0.0	#x[652]
652 0.0	#x[653]
653 0.0	#x[654]
654 0.0	#x[655]
655 0.0	#x[656]
656 0.0	#x[657]
657 0.0	#x[658]
658 0.0	#x[659]
659 0.0	#x[660]
660 0.0	#x[661]
661 0.0	#x[662]
662 0.0	#x[663]
663 0.0	#x[664]
664 0.0	#x[665]
665 0.0	#x[666]
666 0.0	#x[667]
667 0.0	#x[668]
668 0.0	#x[669]
669 0.0	#x[670]
670 0.0	#x[671]
671 0.0	#x[672]
672 0.0	#x[673]
673 0.0	#x[674]
674 0.0	#x[675]
675 0.0	#x[676]
676 0.0	#x[677]
677 0.0	#x[678]
678 0.0	#x[679]
679 0.0	#x[680]
680 0.0	#x[681]
681 0.0	#x[682]
682 0.0	#x[683]
683 0.0	#x[684]
684 0.0	#x[685]
685 0.0	#x[686]
686 0.0	#x[687]
687 0.0	#x[688]
688 0.0	#x[689]
689 0.0	#x[690]
690 0.0	#x[691]
691 0.0	#x[692]
692 0.0	#x[693]
693 0.0	#x[694]
694 0.0	#x[695]
695 0.0	#x[696]
696 0.0	#x[697]
697 0.0	#x[698]
698 0.0	#x[699]
699 0.0	#x[700]
700 0.0	#x[701]
701 0.0	#x[702]
702 0.0	#x[703]
703 0.0	#x[704]
704 0.0	#x[705]
705 0.0	#x[706]
706 0.0	#x[707]
707 0.0	#x[708]
708 0.0	#x[709]
709 0.0	#x[710]
710 0.0	#x[711]
711 0.0	#x[712]
712 0.0	#x[713]
713 0.0	#x[714]
714 0.0	#x[715]
715 0.0	#x[716]
716 0.0	#x[717]
717 0.0	#x[718]
718 0.0	#x[719]
719 0.0	#x[720]
720 0.0	#x[721]
721 0.0	#x[722]
722 0.0	#x[723]
723 0.0	#x[724]
724 0.0	#x[725]
725 0.0	#x[726]
726 0.0	#x[727]
727 0.0	#x[728]
728 0.0	#x[729]
729 0.0	#x[730]
730 0.0	#x[731]
731 0.0	#x[732]
732 0.0	#x[733]
733 0.0	#x[734]
734 0.0	#x[735]
735 0.0	#x[736]
736 0.0	#x[737]
737 0.0	#x[738]
738 0.0	#x[739]
739 0.0	#x[740]
740 0.0	#x[741]
741 0.0	#x[742]
742 0.0	#x[743]
743 0.0	#x[744]
744 0.0	#x[745]
745 0.0	#x[746]
746 0.0	#x[747]
747 0.0	#x[748]
748 0.0	#x[749]
749 0.0	#x[750]
750 0.0	#x[751]
751 0.0	#x[752]
752 0.0	#x[753]
753 0.0	#x[754]
754 0.0	#x[755]
755 0.0	#x[756]
756 0.0	#x[757]
757 0.0	#x[758]
758 0.0	#x[759]
759 0.0	#x[760]
760 0.0	#x[761]
761 0.0	#x[762]
762 0.0	#x[763]
763 0.0	#x[764]
764 0.0	#x[765]
765 0.0	#x[766]
766 0.0	#x[767]
767 0.0	#x[768]
768 0.0	#x[769]
769 0.0	#x[770]
770 0.0	#x[771]
771 0.0	#x[772]
772 0.0	#x[773]
773 0.0	#x[774]
774 0.0	#x[775]
775 0.0	#x[776]
776 0.0	#x[777]
777 0.0	#x[778]
778 0.0	#x[779]
779 0.0	#x[780]
780 0.0	#x[781]
781 0.0	#x[782]
782 0.0	#x[783]
783 0.0	#x[784]
784 0.0	#x[785]
785 0.0	#x[786]
786 0.0	#x[787]
787 0.0	#x[788]
788 0.0	#x[789]
789 0.0	#x[790]
790 0.0	#x[791]
791 0.0	#x[792]
792 0.0	#x[793]
793 0.0	#x[794]
794 0.0	#x[795]
795 0.0	#x[796]
796 0.0	#x[797]
797 0.0	#x[798]
798 0.0	#x[799]
799 0.0	#x[800]
800 0.0	#x[801]
801 0.0	#x[802]
802 0.0	#x[803]
803 0.0	#x[804]
804 0.0	#x[805]
805 0.0	#x[806]
806 0.0	#x[807]
807 0.0	#x[808]
808 0.0	#x[809]
809 0.0	#x[810]
810 0.0	#x[811]
811 0.0	#x[812]
812 0.0	#x[813]
813 0.0	#x[814]
814 0.0	#x[815]
815 0.0	#x[816]
816 0.0	#x[817]
817 0.0	#x[818]
818 0.0	#x[819]
819 0.0	#x[820]
820 0.0	#x[821]
821 0.0	#x[822]
822 0.0	#x[823]
823 0.0	#x[824]
824 0.0	#x[825]
825 0.0	#x[826]
826 0.0	#x[827]
827 0.0	#x[828]
828 0.0	#x[829]
829 0.0	#x[830]
830 0.0	#x[831]
831 0.0	#x[832]
832 0.0	#x[833]
833 0.0	#x[834]
834 0.0	#x[835]
835 0.0	#x[836]
836 0.0	#x[837]
837 0.0	#x[838]
838 0.0	#x[839]
839 0.0	#x[840]
840 0.0	#x[841]
841 0.0	#x[842]
842 0.0	#x[843]
843 0.0	#x[844]
844 0.0	#x[845]
845 0.0	#x[846]
846 0.0	#x[847]
847 0.0	#x[848]
848 0.0	#x[849]
849 0.0	#x[850]
850 0.0	#x[851]
851 0.0	#x[852]
852 0.0	#x[853]
853 0.0	#x[854]
854 0.0	#x[855]
855 0.0	#x[856]
856 0.0	#x[857]
857 0.0	#x[858]
858 0.0	#x[859]
859 0.0	#x[860]
860 0.0	#x[861]
861 0.0	#x[862]
862 0.0	#x[863]
863 0.0	#x[864]
864 0.0	#x[865]
865 0.0	#x[866]
866 0.0	#x[867]
867 0.0	#x[868]
868 0.0	#x[869]
869 0.0	#x[870]
870 0.0	#x[871]
871 0.0	#x[872]
872 0.0	#x[873]
873 0.0	#x[874]
874 0.0	#x[875]
875 0.0	#x[876]
876 0.0	#x[877]
877 0.0	#x[878]
878 0.0	#x[879]
879 0.0	#x[880]
880 0.0	#x[881]
881 0.0	#x[882]
882 0.0	#x[883]
883 0.0	#x[884]
884 0.0	#x[885]
885 0.0	#x[886]
886 0.0	#x[887]
887 0.0	#x[888]
888 0.0	#x[889]
889 0.0	#x[890]
890 0.0	#x[891]
891 0.0	#x[892]
892 0.0	#x[893]
893 0.0	#x[894]
894 0.0	#x[895]
895 0.0	#x[896]
896 0.0	#x[897]
897 0.0	#x[898]
898 0.0	#x[899]
899 0.0	#x[900]
900 0.0	#x[901]
901 0.0	#x[902]
902 0.0	#x[903]
903 0.0	#x[904]
904 0.0	#x[905]
905 0.0	#x[906]
906 0.0	#x[907]
907 0.0	#x[908]
908 0.0	#x[909]
909 0.0	#x[910]
910 0.0	#x[911]
911 0.0	#x[912]
912 0.0	#x[913]
913 0.0	#x[914]
914 0.0	#x[915]
915 0.0	#x[916]
916 0.0	#x[917]
917 0.0	#x[918]
918 0.0	#x[919]
919 0.0	#x[920]
920 0.0	#x[921]
921 0.0	#x[922]
922 0.0	#x[923]
923 0.0	#x[924]
924 0.0	#x[925]
925 0.0	#x[926]
926 0.0	#x[927]
927 0.0	#x[928]
928 0.0	#x[929]
929 0.0	#x[930]
930 0.0	#x[931]
931 0.0	#x[932]
932 0.0	#x[933]
933 0.0	#x[934]
934 0.0	#x[935]
935 0.0	#x[936]
936 0.0	#x[937]
937 0.0	#x[938]
938 0.0	#x[939]
939 0.0	#x[940]
940 0.0	#x[941]
941 0.0	#x[942]
942 0.0	#x[943]
943 0.0	#x[944]
944 0.0	#x[945]
945 0.0	#x[946]
946 0.0	#x[947]
947 0.0	#x[948]
948 0.0	#x[949]
949 0.0	#x[950]
950 0.0	#x[951]
951 0.0	#x[952]
952 0.0	#x[953]
953 0.0	#x[954]
954 0.0	#x[955]
955 0.0	#x[956]
956 0.0	#x[957]
957 0.0	#x[958]
958 0.0	#x[959]
959 0.0	#x[960]
960 0.0	#x[961]
961 0.0	#x[962]
962 0.0	#x[963]
963 0.0	#x[964]
964 0.0	#x[965]
965 0.0	#x[966]
966 0.0	#x[967]
967 0.0	#x[968]
968 0.0	#x[969]
969 0.0	#x[970]
970 0.0	#x[971]
971 0.0	#x[972]
972 0.0	#x[973]
973 0.0	#x[974]
974 0.0	#x[975]
975 0.0	#x[976]
976 0.0	#x[977]
977 0.0	#x[978]
978 0.0	#x[979]
979 0.0	#x[980]
980 0.0	#x[981]
981 0.0	#x[982]
982 0.0	#x[983]
983 0.0	#x[984]
984 0.0	#x[985]
985 0.0	#x[986]
986 0.0	#x[987]
987 0.0	#x[988]
988 0.0	#x[989]
989 0.0	#x[990]
990 0.0	#x[991]
991 0.0	#x[992]
992 0.0	#x[993]
993 0.0	#x[994]
994 0.0	#x[995]
995 0.0	#x[996]
996 0.0	#x[997]
997 0.0	#x[998]
998 0.0	#x[999]
999 0.0	#x[1000]
1000 0.0	#x[1001]
1001 0.0	#x[1002]
1002 0.0	#x[1003]
1003 0.0	#x[1004]
1004 0.0	#x[1005]
1005 0.0	#x[1006]
1006 0.0	#x[1007]
1007 0.0	#x[1008]
1008 0.0	#x[1009]
1009 0.0	#x[1010]
1010 0.0	#x[1011]
1011 0.0	#x[1012]
1012 0.0	#x[1013]
1013 0.0	#x[1014]
1014 0.0	#x[1015]
1015 0.0	#x[1016]
1016 0.0	#x[1017]
1017 0.0	#x[1018]
1018 0.0	#x[1019]
1019 0.0	#x[1020]
1020 0.0	#x[1021]
1021 0.0	#x[1022]
1022 0.0	#x[1023]
1023 0.0	#x[1024]
1024 0.0	#x[1025]
1025 0.0	#x[1026]
1026 0.0	#x[1027]
1027 0.0	#x[1028]
1028 0.0	#x[1029]
1029 0.0	#x[1030]
1030 0.0	#x[1031]
1031 0.0	#x[1032]
1032 0.0	#x[1033]
1033 0.0	#x[1034]
1034 0.0	#x[1035]
1035 0.0	#x[1036]
1036 0.0	#x[1037]
1037 0.0	#x[1038]
1038 0.0	#x[1039]
1039 0.0	#x[1040]
1040 0.0	#x[1041]
1041 0.0	#x[1042]
1042 0.0	#x[1043]
1043 0.0	#x[1044]
1044 0.0	#x[1045]
1045 0.0	#x[1046]
1046 0.0	#x[1047]
1047 0.0	#x[1048]
1048 0.0	#x[1049]
1049 0.0	#x[1050]
1050 0.0	#x[1051]
1051 0.0	#x[1052]
1052 0.0	#x[1053]
1053 0.0	#x[1054]
1054 0.0	#x[1055]
1055 0.0	#x[1056]
1056 0.0	#x[1057]
1057 0.0	#x[1058]
1058 0.0	#x[1059]
1059 0.0	#x[1060]
1060 0.0	#x[1061]
1061 0.0	#x[1062]
1062 0.0	#x[1063]
1063 0.0	#x[1064]
1064 0.0	#x[1065]
1065 0.0	#x[1066]
1066 0.0	#x[1067]
1067 0.0	#x[1068]
1068 0.0	#x[1069]
1069 0.0	#x[1070]
1070 0.0	#x[1071]
1071 0.0	#x[1072]
1072 0.0	#x[1073]
1073 0.0	#x[1074]
1074 0.0	#x[1075]
1075 0.0	#x[1076]
1076 0.0	#x[1077]
1077 0.0	#x[1078]
1078 0.0	#x[1079]
1079 0.0	#x[1080]
1080 0.0	#x[1081]
1081 0.0	#x[1082]
1082 0.0	#x[1083]
1083 0.0	#x[1084]
1084 0.0	#x[1085]
1085 0.0	#x[1086]
1086 0.0	#x[1087]
1087 0.0	#x[1088]
1088 0.0	#x[1089]
1089 0.0	#x[1090]
1090 0.0	#x[1091]
1091 0.0	#x[1092]
1092 0.0	#x[1093]
1093 0.0	#x[1094]
1094 0.0	#x[1095]
1095 0.0	#x[1096]
1096 0.0	#x[1097]
1097 0.0	#x[1098]
1098 0.0	#x[1099]
1099 0.0	#x[1100]
1100 0.0	#x[1101]
1101 0.0	#x[1102]
1102 0.0	#x[1103]
1103 0.0	#x[1104]
1104 0.0	#x[1105]
1105 0.0	#x[1106]
1106 0.0	#x[1107]
1107 0.0	#x[1108]
1108 0.0	#x[1109]
1109 0.0	#x[1110]
1110 0.0	#x[1111]
1111 0.0	#x[1112]
1112 0.0	#x[1113]
1113 0.0	#x[1114]
1114 0.0	#x[1115]
1115 0.0	#x[1116]
1116 0.0	#x[1117]
1117 0.0	#x[1118]
1118 0.0	#x[1119]
1119 0.0	#x[1120]
1120 0.0	#x[1121]
1121 0.0	#x[1122]
1122 0.0	#x[1123]
1123 0.0	#x[1124]
1124 0.0	#x[1125]
1125 0.0	#x[1126]
1126 0.0	#x[1127]
1127 0.0	#x[1128]
1128 0.0	#x[1129]
1129 0.0	#x[1130]
1130 0.0	#x[1131]
1131 0.0	#x[1132]
1132 0.0	#x[1133]
1133 0.0	#x[1134]
1134 0.0	#x[1135]
1135 0.0	#x[1136]
1136 0.0	#x[1137]
1137 0.0	#x[1138]
1138 0.0	#x[1139]
1139 0.0	#x[1140]
1140 0.0	#x[1141]
1141 0.0	#x[1142]
1142 0.0	#x[1143]
1143 0.0	#x[1144]
1144 0.0	#x[1145]
1145 0.0	#x[1146]
1146 0.0	#x[1147]
1147 0.0	#x[1148]
1148 0.0	#x[1149]
1149 0.0	#x[1150]
1150 0.0	#x[1151]
1151 0.0	#x[1152]
1152 0.0	#x[1153]
1153 0.0	#x[1154]
1154 0.0	#x[1155]
1155 0.0	#x[1156]
1156 0.0	#x[1157]
1157 0.0	#x[1158]
1158 0.0	#x[1159]
1159 0.0	#x[1160]
1160 0.0	#x[1161]
1161 0.0	#x[1162]
1162 0.0	#x[1163]
1163 0.0	#x[1164]
1164 0.0	#x[1165]
1165 0.0	#x[1166]
1166 0.0	#x[1167]
1167 0.0	#x[1168]
1168 0.0	#x[1169]
1169 0.0	#x[1170]
1170 0.0	#x[1171]
1171 0.0	#x[1172]
1172 0.0	#x[1173]
1173 0.0	#x[1174]
1174 0.0	#x[1175]
1175 0.0	#x[1176]
1176 0.0	#x[1177]
1177 0.0	#x[1178]
1178 0.0	#x[1179]
1179 0.0	#x[1180]
1180 0.0	#x[1181]
1181 0.0	#x[1182]
1182 0.0	#x[1183]
1183 0.0	#x[1184]
1184 0.0	#x[1185]
1185 0.0	#x[1186]
1186 0.0	#x[1187]
1187 0.0	#x[1188]
1188 0.0	#x[1189]
1189 0.0	#x[1190]
1190 0.0	#x[1191]
1191 0.0	#x[1192]
1192 0.0	#x[1193]
1193 0.0	#x[1194]
1194 0.0	#x[1195]
1195 0.0	#x[1196]
1196 0.0	#x[1197]
1197 0.0	#x[1198]
1198 0.0	#x[1199]
1199 0.0	#x[1200]
1200 0.0	#x[1201]
1201 0.0	#x[1202]
1202 0.0	#x[1203]
1203 0.0	#x[1204]
1204 0.0	#x[1205]
1205 0.0	#x[1206]
1206 0.0	#x[1207]
1207 0.0	#x[1208]
1208 0.0	#x[1209]
1209 0.0	#x[1210]
1210 0.0	#x[1211]
1211 0.0	#x[1212]
1212 0.0	#x[1213]
1213 0.0	#x[1214]
1214 0.0	#x[1215]
1215 0.0	#x[1216]
1216 0.0	#x[1217]
1217 0.0	#x[1218]
1218 0.0	#x[1219]
1219 0.0	#x[1220]
1220 0.0	#x[1221]
1221 0.0	#x[1222]
1222 0.0	#x[1223]
1223 0.0	#x[1224]
1224 0.0	#x[1225]
1225 0.0	#x[1226]
1226 0.0	#x[1227]
1227 0.0	#x[1228]
1228 0.0	#x[1229]
1229 0.0	#x[1230]
1230 0.0	#x[1231]
1231 0.0	#x[1232]
1232 0.0	#x[1233]
1233 0.0	#x[1234]
1234 0.0	#x[1235]
1235 0.0	#x[1236]
1236 0.0	#x[1237]
1237 0.0	#x[1238]
1238 0.0	#x[1239]
1239 0.0	#x[1240]
1240 0.0	#x[1241]
1241 0.0	#x[1242]
1242 0.0	#x[1243]
1243 0.0	#x[1244]
1244 0.0	#x[1245]
1245 0.0	#x[1246]
1246 0.0	#x[1247]
1247 0.0	#x[1248]
1248 0.0	#x[1249]
1249 0.0	#x[1250]
1250 0.0	#x[1251]
1251 0.0	#x[1252]
1252 0.0	#x[1253]
1253 0.0	#x[1254]
1254 0.0	#x[1255]
1255 0.0	#x[1256]
1256 0.0	#x[1257]
1257 0.0	#x[1258]
1258 0.0	#x[1259]
1259 0.0	#x[1260]
1260 0.0	#x[1261]
1261 0.0	#x[1262]
1262 0.0	#x[1263]
1263 0.0	#x[1264]
1264 0.0	#x[1265]
1265 0.0	#x[1266]
1266 0.0	#x[1267]
1267 0.0	#x[1268]
1268 0.0	#x[1269]
1269 0.0	#x[1270]
1270 0.0	#x[1271]
1271 0.0	#x[1272]
1272 0.0	#x[1273]
1273 0.0	#x[1274]
1274 0.0	#x[1275]
1275 0.0	#x[1276]
1276 0.0	#x[1277]
1277 0.0	#x[1278]
1278 0.0	#x[1279]
1279 0.0	#x[1280]
1280 0.0	#x[1281]
1281 0.0	#x[1282]
1282 0.0	#x[1283]
1283 0.0	#x[1284]
1284 0.0	#x[1285]
1285 0.0	#x[1286]
1286 0.0	#x[1287]
1287 0.0	#x[1288]
1288 0.0	#x[1289]
1289 0.0	#x[1290]
1290 0.0	#x[1291]
1291 0.0	#x[1292]
1292 0.0	#x[1293]
1293 0.0	#x[1294]
1294 0.0	#x[1295]
1295 0.0	#x[1296]
1296 0.0	#x[1297]
1297 0.0	#x[1298]
1298 0.0	#x[1299]
1299 0.0	#x[1300]
1300 0.0	#x[1301]
1301 0.0	#x[1302]
1302 0.0	#x[1303]
1303 0.0	#x[1304]
1304 0.0	#x[1305]
1305 0.0	#x[1306]
1306 0.0	#x[1307]
1307 0.0	#x[1308]
1308 0.0	#x[1309]
1309 0.0	#x[1310]
1310 0.0	#x[1311]
1311 0.0	#x[1312]
1312 0.0	#x[1313]
1313 0.0	#x[1314]
1314 0.0	#x[1315]
1315 0.0	#x[1316]
1316 0.0	#x[1317]
1317 0.0	#x[1318]
1318 0.0	#x[1319]
1319 0.0	#x[1320]
1320 0.0	#x[1321]
1321 0.0	#x[1322]
1322 0.0	#x[1323]
1323 0.0	#x[1324]
1324 0.0	#x[1325]
1325 0.0	#x[1326]
1326 0.0	#x[1327]
1327 0.0	#x[1328]
1328 0.0	#x[1329]
1329 0.0	#x[1330]
1330 0.0	#x[1331]
1331 0.0	#x[1332]
1332 0.0	#x[1333]
1333 0.0	#x[1334]
1334 0.0	#x[1335]
1335 0.0	#x[1336]
1336 0.0	#x[1337]
1337 0.0	#x[1338]
1338 0.0	#x[1339]
1339 0.0	#x[1340]
1340 0.0	#x[1341]
1341 0.0	#x[1342]
1342 0.0	#x[1343]
1343 0.0	#x[1344]
1344 0.0	#x[1345]
1345 0.0	#x[1346]
1346 0.0	#x[1347]
1347 0.0	#x[1348]
1348 0.0	#x[1349]
1349 0.0	#x[1350]
1350 0.0	#x[1351]
1351 0.0	#x[1352]
1352 0.0	#x[1353]
1353 0.0	#x[1354]
1354 0.0	#x[1355]
1355 0.0	#x[1356]
1356 0.0	#x[1357]
1357 0.0	#x[1358]
1358 0.0	#x[1359]
1359 0.0	#x[1360]
1360 0.0	#x[1361]
1361 0.0	#x[1362]
1362 0.0	#x[1363]
1363 0.0	#x[1364]
1364 0.0	#x[1365]
1365 0.0	#x[1366]
1366 0.0	#x[1367]
1367 0.0	#x[1368]
1368 0.0	#x[1369]
1369 0.0	#x[1370]
1370 0.0	#x[1371]
1371 0.0	#x[1372]
1372 0.0	#x[1373]
1373 0.0	#x[1374]
1374 0.0	#x[1375]
1375 0.0	#x[1376]
1376 0.0	#x[1377]
1377 0.0	#x[1378]
1378 0.0	#x[1379]
1379 0.0	#x[1380]
1380 0.0	#x[1381]
1381 0.0	#x[1382]
1382 0.0	#x[1383]
1383 0.0	#x[1384]
1384 0.0	#x[1385]
1385 0.0	#x[1386]
1386 0.0	#x[1387]
1387 0.0	#x[1388]
1388 0.0	#x[1389]
1389 0.0	#x[1390]
1390 0.0	#x[1391]
1391 0.0	#x[1392]
1392 0.0	#x[1393]
1393 0.0	#x[1394]
1394 0.0	#x[1395]
1395 0.0	#x[1396]
1396 0.0	#x[1397]
1397 0.0	#x[1398]
1398 0.0	#x[1399]
1399 0.0	#x[1400]
1400 0.0	#x[1401]
1401 0.0	#x[1402]
1402 0.0	#x[1403]
1403 0.0	#x[1404]
1404 0.0	#x[1405]
1405 0.0	#x[1406]
1406 0.0	#x[1407]
1407 0.0	#x[1408]
1408 0.0	#x[1409]
1409 0.0	#x[1410]
1410 0.0	#x[1411]
1411 0.0	#x[1412]
1412 0.0	#x[1413]
1413 0.0	#x[1414]
1414 0.0	#x[1415]
1415 0.0	#x[1416]
1416 0.0	#x[1417]
1417 0.0	#x[1418]
1418 0.0	#x[1419]
1419 0.0	#x[1420]
1420 0.0	#x[1421]
1421 0.0	#x[1422]
1422 0.0	#x[1423]
1423 0.0	#x[1424]
1424 0.0	#x[1425]
1425 0.0	#x[1426]
1426 0.0	#x[1427]
1427 0.0	#x[1428]
1428 0.0	#x[1429]
1429 0.0	#x[1430]
1430 0.0	#x[1431]
1431 0.0	#x[1432]
1432 0.0	#x[1433]
1433 0.0	#x[1434]
1434 0.0	#x[1435]
1435 0.0	#x[1436]
1436 0.0	#x[1437]
1437 0.0	#x[1438]
1438 0.0	#x[1439]
1439 0.0	#x[1440]
1440 0.0	#x[1441]
1441 0.0	#x[1442]
1442 0.0	#x[1443]
1443 0.0	#x[1444]
1444 0.0	#x[1445]
1445 0.0	#x[1446]
1446 0.0	#x[1447]
1447 0.0	#x[1448]
1448 0.0	#x[1449]
1449 0.0	#x[1450]
1450 0.0	#x[1451]
1451 0.0	#x[1452]
1452 0.0	#x[1453]
1453 0.0	#x[1454]
1454 0.0	#x[1455]
1455 0.0	#x[1456]
1456 0.0	#x[1457]
1457 0.0	#x[1458]
1458 0.0	#x[1459]
1459 0.0	#x[1460]
1460 0.0	#x[1461]
1461 0.0	#x[1462]
1462 0.0	#x[1463]
1463 0.0	#x[1464]
1464 0.0	#x[1465]
1465 0.0	#x[1466]
1466 0.0	#x[1467]
1467 0.0	#x[1468]
1468 0.0	#x[1469]
1469 0.0	#x[1470]
1470 0.0	#x[1471]
1471 0.0	#x[1472]
1472 0.0	#x[1473]
1473 0.0	#x[1474]
1474 0.0	#x[1475]
1475 0.0	#x[1476]
1476 0.0	#x[1477]
1477 0.0	#x[1478]
1478 0.0	#x[1479]
1479 0.0	#x[1480]
1480 0.0	#x[1481]
1481 0.0	#x[1482]
1482 0.0	#x[1483]
1483 0.0	#x[1484]
1484 0.0	#x[1485]
1485 0.0	#x[1486]
1486 0.0	#x[1487]
1487 0.0	#x[1488]
1488 0.0	#x[1489]
1489 0.0	#x[1490]
1490 0.0	#x[1491]
1491 0.0	#x[1492]
1492 0.0	#x[1493]
1493 0.0	#x[1494]
1494 0.0	#x[1495]
1495 0.0	#x[1496]
1496 0.0	#x[1497]
1497 0.0	#x[1498]
1498 0.0	#x[1499]
1499 0.0	#x[1500]
1500 0.0	#x[1501]
1501 0.0	#x[1502]
1502 0.0	#x[1503]
1503 0.0	#x[1504]
1504 0.0	#x[1505]
1505 0.0	#x[1506]
1506 0.0	#x[1507]
1507 0.0	#x[1508]
1508 0.0	#x[1509]
1509 0.0	#x[1510]
1510 0.0	#x[1511]
1511 0.0	#x[1512]
1512 0.0	#x[1513]
1513 0.0	#x[1514]
1514 0.0	#x[1515]
1515 0.0	#x[1516]
1516 0.0	#x[1517]
1517 0.0	#x[1518]
1518 0.0	#x[1519]
1519 0.0	#x[1520]
1520 0.0	#x[1521]
1521 0.0	#x[1522]
1522 0.0	#x[1523]
1523 0.0	#x[1524]
1524 0.0	#x[1525]
1525 0.0	#x[1526]
1526 0.0	#x[1527]
1527 0.0	#x[1528]
1528 0.0	#x[1529]
1529 0.0	#x[1530]
1530 0.0	#x[1531]
1531 0.0	#x[1532]
1532 0.0	#x[1533]
1533 0.0	#x[1534]
1534 0.0	#x[1535]
1535 0.0	#x[1536]
1536 0.0	#x[1537]
1537 0.0	#x[1538]
1538 0.0	#x[1539]
1539 0.0	#x[1540]
1540 0.0	#x[1541]
1541 0.0	#x[1542]
1542 0.0	#x[1543]
1543 0.0	#x[1544]
1544 0.0	#x[1545]
1545 0.0	#x[1546]
1546 0.0	#x[1547]
1547 0.0	#x[1548]
1548 0.0	#x[1549]
1549 0.0	#x[1550]
1550 0.0	#x[1551]
1551 0.0	#x[1552]
1552 0.0	#x[1553]
1553 0.0	#x[1554]
1554 0.0	#x[1555]
1555 0.0	#x[1556]
1556 0.0	#x[1557]
1557 0.0	#x[1558]
1558 0.0	#x[1559]
1559 0.0	#x[1560]
1560 0.0	#x[1561]
1561 0.0	#x[1562]
1562 0.0	#x[1563]
1563 0.0	#x[1564]
1564 0.0	#x[1565]
1565 0.0	#x[1566]
1566 0.0	#x[1567]
1567 0.0	#x[1568]
1568 0.0	#x[1569]
1569 0.0	#x[1570]
1570 0.0	#x[1571]
1571 0.0	#x[1572]
1572 0.0	#x[1573]
1573 0.0	#x[1574]
1574 0.0	#x[1575]
1575 0.0	#x[1576]
1576 0.0	#x[1577]
1577 0.0	#x[1578]
1578 0.0	#x[1579]
1579 0.0	#x[1580]
1580 0.0	#x[1581]
1581 0.0	#x[1582]
1582 0.0	#x[1583]
1583 0.0	#x[1584]
1584 0.0	#x[1585]
1585 0.0	#x[1586]
1586 0.0	#x[1587]
1587 0.0	#x[1588]
1588 0.0	#x[1589]
1589 0.0	#x[1590]
1590 0.0	#x[1591]
1591 0.0	#x[1592]
1592 0.0	#x[1593]
1593 0.0	#x[1594]
1594 0.0	#x[1595]
1595 0.0	#x[1596]
1596 0.0	#x[1597]
1597 0.0	#x[1598]
1598 0.0	#x[1599]
1599 0.0	#x[1600]
1600 0.0	#x[1601]
1601 0.0	#x[1602]
1602 0.0	#x[1603]
1603 0.0	#x[1604]
1604 0.0	#x[1605]
1605 0.0	#x[1606]
1606 0.0	#x[1607]
1607 0.0	#x[1608]
1608 0.0	#x[1609]
1609 0.0	#x[1610]
1610 0.0	#x[1611]
1611 0.0	#x[1612]
1612 0.0	#x[1613]
1613 0.0	#x[1614]
1614 0.0	#x[1615]
1615 0.0	#x[1616]
1616 0.0	#x[1617]
1617 0.0	#x[1618]
1618 0.0	#x[1619]
1619 0.0	#x[1620]
1620 0.0	#x[1621]
1621 0.0	#x[1622]
1622 0.0	#x[1623]
1623 0.0	#x[1624]
1624 0.0	#x[1625]
1625 0.0	#x[1626]
1626 0.0	#x[1627]
1627 0.0	#x[1628]
1628 0.0	#x[1629]
1629 0.0	#x[1630]
1630 0.0	#x[1631]
1631 0.0	#x[1632]
1632 0.0	#x[1633]
1633 0.0	#x[1634]
1634 0.0	#x[1635]
1635 0.0	#x[1636]
1636 0.0	#x[1637]
1637 0.0	#x[1638]
1638 0.0	#x[1639]
1639 0.0	#x[1640]
1640 0.0	#x[1641]
1641 0.0	#x[1642]
1642 0.0	#x[1643]
1643 0.0	#x[1644]
1644 0.0	#x[1645]
1645 0.0	#x[1646]
1646 0.0	#x[1647]
1647 0.0	#x[1648]
1648 0.0	#x[1649]
1649 0.0	#x[1650]
1650 0.0	#x[1651]
1651 0.0	#x[1652]
1652 0.0	#x[1653]
1653 0.0	#x[1654]
1654 0.0	#x[1655]
1655 0.0	#x[1656]
1656 0.0	#x[1657]
1657 0.0	#x[1658]
1658 0.0	#x[1659]
1659 0.0	#x[1660]
1660 0.0	#x[1661]
1661 0.0	#x[1662]
1662 0.0	#x[1663]
1663 0.0	#x[1664]
1664 0.0	#x[1665]
1665 0.0	#x[1666]
1666 0.0	#x[1667]
1667 0.0	#x[1668]
1668 0.0	#x[1669]
1669 0.0	#x[1670]
1670 0.0	#x[1671]
1671 0.0	#x[1672]
1672 0.0	#x[1673]
1673 0.0	#x[1674]
1674 0.0	#x[1675]
1675 0.0	#x[1676]
1676 0.0	#x[1677]
1677 0.0	#x[1678]
1678 0.0	#x[1679]
1679 0.0	#x[1680]
1680 0.0	#x[1681]
1681 0.0	#x[1682]
1682 0.0	#x[1683]
1683 0.0	#x[1684]
1684 0.0	#x[1685]
1685 0.0	#x[1686]
1686 0.0	#x[1687]
1687 0.0	#x[1688]
1688 0.0	#x[1689]
1689 0.0	#x[1690]
1690 0.0	#x[1691]
1691 0.0	#x[1692]
1692 0.0	#x[1693]
1693 0.0	#x[1694]
1694 0.0	#x[1695]
1695 0.0	#x[1696]
1696 0.0	#x[1697]
1697 0.0	#x[1698]
1698 0.0	#x[1699]
1699 0.0	#x[1700]
1700 0.0	#x[1701]
1701 0.0	#x[1702]
1702 0.0	#x[1703]
1703 0.0	#x[1704]
1704 0.0	#x[1705]
1705 0.0	#x[1706]
1706 0.0	#x[1707]
1707 0.0	#x[1708]
1708 0.0	#x[1709]
1709 0.0	#x[1710]
1710 0.0	#x[1711]
1711 0.0	#x[1712]
1712 0.0	#x[1713]
1713 0.0	#x[1714]
1714 0.0	#x[1715]
1715 0.0	#x[1716]
1716 0.0	#x[1717]
1717 0.0	#x[1718]
1718 0.0	#x[1719]
1719 0.0	#x[1720]
1720 0.0	#x[1721]
1721 0.0	#x[1722]
1722 0.0	#x[1723]
1723 0.0	#x[1724]
1724 0.0	#x[1725]
1725 0.0	#x[1726]
1726 0.0	#x[1727]
1727 0.0	#x[1728]
1728 0.0	#x[1729]
1729 0.0	#x[1730]
1730 0.0	#x[1731]
1731 0.0	#x[1732]
1732 0.0	#x[1733]
1733 0.0	#x[1734]
1734 0.0	#x[1735]
1735 0.0	#x[1736]
1736 0.0	#x[1737]
1737 0.0	#x[1738]
1738 0.0	#x[1739]
1739 0.0	#x[1740]
1740 0.0	#x[1741]
1741 0.0	#x[1742]
1742 0.0	#x[1743]
1743 0.0	#x[1744]
1744 0.0	#x[1745]
1745 0.0	#x[1746]
1746 0.0	#x[1747]
1747 0.0	#x[1748]
1748 0.0	#x[1749]
1749 0.0	#x[1750]
1750 0.0	#x[1751]
1751 0.0	#x[1752]
1752 0.0	#x[1753]
1753 0.0	#x[1754]
1754 0.0	#x[1755]
1755 0.0	#x[1756]
1756 0.0	#x[1757]
1757 0.0	#x[1758]
1758 0.0	#x[1759]
1759 0.0	#x[1760]
1760 0.0	#x[1761]
1761 0.0	#x[1762]
1762 0.0	#x[1763]
1763 0.0	#x[1764]
1764 0.0	#x[1765]
1765 0.0	#x[1766]
1766 0.0	#x[1767]
1767 0.0	#x[1768]
1768 0.0	#x[1769]
1769 0.0	#x[1770]
1770 0.0	#x[1771]
1771 0.0	#x[1772]
1772 0.0	#x[1773]
1773 0.0	#x[1774]
1774 0.0	#x[1775]
1775 0.0	#x[1776]
1776 0.0	#x[1777]
1777 0.0	#x[1778]
1778 0.0	#x[1779]
1779 0.0	#x[1780]
1780 0.0	#x[1781]
1781 0.0	#x[1782]
1782 0.0	#x[1783]
1783 0.0	#x[1784]
1784 0.0	#x[1785]
1785 0.0	#x[1786]
1786 0.0	#x[1787]
1787 0.0	#x[1788]
1788 0.0	#x[1789]
1789 0.0	#x[1790]
1790 0.0	#x[1791]
1791 0.0	#x[1792]
1792 0.0	#x[1793]
1793 0.0	#x[1794]
1794 0.0	#x[1795]
1795 0.0	#x[1796]
1796 0.0	#x[1797]
1797 0.0	#x[1798]
1798 0.0	#x[1799]
1799 0.0	#x[1800]
1800 0.0	#x[1801]
1801 0.0	#x[1802]
1802 0.0	#x[1803]
1803 0.0	#x[1804]
1804 0.0	#x[1805]
1805 0.0	#x[1806]
1806 0.0	#x[1807]
1807 0.0	#x[1808]
1808 0.0	#x[1809]
1809 0.0	#x[1810]
1810 0.0	#x[1811]
1811 0.0	#x[1812]
1812 0.0	#x[1813]
1813 0.0	#x[1814]
1814 0.0	#x[1815]
1815 0.0	#x[1816]
1816 0.0	#x[1817]
1817 0.0	#x[1818]
1818 0.0	#x[1819]
1819 0.0	#x[1820]
1820 0.0	#x[1821]
1821 0.0	#x[1822]
1822 0.0	#x[1823]
1823 0.0	#x[1824]
1824 0.0	#x[1825]
1825 0.0	#x[1826]
1826 0.0	#x[1827]
1827 0.0	#x[1828]
1828 0.0	#x[1829]
1829 0.0	#x[1830]
1830 0.0	#x[1831]
1831 0.0	#x[1832]
1832 0.0	#x[1833]
1833 0.0	#x[1834]
1834 0.0	#x[1835]
1835 0.0	#x[1836]
1836 0.0	#x[1837]
1837 0.0	#x[1838]
1838 0.0	#x[1839]
1839 0.0	#x[1840]
1840 0.0	#x[1841]
1841 0.0	#x[1842]
1842 0.0	#x[1843]
1843 0.0	#x[1844]
1844 0.0	#x[1845]
1845 0.0	#x[1846]
1846 0.0	#x[1847]
1847 0.0	#x[1848]
1848 0.0	#x[1849]
1849 0.0	#x[1850]
1850 0.0	#x[1851]
1851 0.0	#x[1852]
1852 0.0	#x[1853]
1853 0.0	#x[1854]
1854 0.0	#x[1855]
1855 0.0	#x[1856]
1856 0.0	#x[1857]
1857 0.0	#x[1858]
1858 0.0	#x[1859]
1859 0.0	#x[1860]
1860 0.0	#x[1861]
1861 0.0	#x[1862]
1862 0.0	#x[1863]
1863 0.0	#x[1864]
1864 0.0	#x[1865]
1865 0.0	#x[1866]
1866 0.0	#x[1867]
1867 0.0	#x[1868]
1868 0.0	#x[1869]
1869 0.0	#x[1870]
1870 0.0	#x[1871]
1871 0.0	#x[1872]
1872 0.0	#x[1873]
1873 0.0	#x[1874]
1874 0.0	#x[1875]
1875 0.0	#x[1876]
1876 0.0	#x[1877]
1877 0.0	#x[1878]
1878 0.0	#x[1879]
1879 0.0	#x[1880]
1880 0.0	#x[1881]
1881 0.0	#x[1882]
1882 0.0	#x[1883]
1883 0.0	#x[1884]
1884 0.0	#x[1885]
1885 0.0	#x[1886]
1886 0.0	#x[1887]
1887 0.0	#x[1888]
1888 0.0	#x[1889]
1889 0.0	#x[1890]
1890 0.0	#x[1891]
1891 0.0	#x[1892]
1892 0.0	#x[1893]
1893 0.0	#x[1894]
1894 0.0	#x[1895]
1895 0.0	#x[1896]
1896 0.0	#x[1897]
1897 0.0	#x[1898]
1898 0.0	#x[1899]
1899 0.0	#x[1900]
1900 0.0	#x[1901]
1901 0.0	#x[1902]
1902 0.0	#x[1903]
1903 0.0	#x[1904]
1904 0.0	#x[1905]
1905 0.0	#x[1906]
1906 0.0	#x[1907]
1907 0.0	#x[1908]
1908 0.0	#x[1909]
1909 0.0	#x[1910]
1910 0.0	#x[1911]
1911 0.0	#x[1912]
1912 0.0	#x[1913]
1913 0.0	#x[1914]
1914 0.0	#x[1915]
1915 0.0	#x[1916]
1916 0.0	#x[1917]
1917 0.0	#x[1918]
1918 0.0	#x[1919]
1919 0.0	#x[1920]
1920 0.0	#x[1921]
1921 0.0	#x[1922]
1922 0.0	#x[1923]
1923 0.0	#x[1924]
1924 0.0	#x[1925]
1925 0.0	#x[1926]
1926 0.0	#x[1927]
1927 0.0	#x[1928]
1928 0.0	#x[1929]
1929 0.0	#x[1930]
1930 0.0	#x[1931]
1931 0.0	#x[1932]
1932 0.0	#x[1933]
1933 0.0	#x[1934]
1934 0.0	#x[1935]
1935 0.0	#x[1936]
1936 0.0	#x[1937]
1937 0.0	#x[1938]
1938 0.0	#x[1939]
1939 0.0	#x[1940]
1940 0.0	#x[1941]
1941 0.0	#x[1942]
1942 0.0	#x[1943]
1943 0.0	#x[1944]
1944 0.0	#x[1945]
1945 0.0	#x[1946]
1946 0.0	#x[1947]
1947 0.0	#x[1948]
1948 0.0	#x[1949]
1949 0.0	#x[1950]
1950 0.0	#x[1951]
1951 0.0	#x[1952]
1952 0.0	#x[1953]
1953 0.0	#x[1954]
1954 0.0	#x[1955]
1955 0.0	#x[1956]
1956 0.0	#x[1957]
1957 0.0	#x[1958]
1958 0.0	#x[1959]
1959 0.0	#x[1960]
1960 0.0	#x[1961]
1961 0.0	#x[1962]
1962 0.0	#x[1963]
1963 0.0	#x[1964]
1964 0.0	#x[1965]
1965 0.0	#x[1966]
1966 0.0	#x[1967]
1967 0.0	#x[1968]
1968 0.0	#x[1969]
1969 0.0	#x[1970]
1970 0.0	#x[1971]
1971 0.0	#x[1972]
1972 0.0	#x[1973]
1973 0.0	#x[1974]
1974 0.0	#x[1975]
1975 0.0	#x[1976]
1976 0.0	#x[1977]
1977 0.0	#x[1978]
1978 0.0	#x[1979]
1979 0.0	#x[1980]
1980 0.0	#x[1981]
1981 0.0	#x[1982]
1982 0.0	#x[1983]
1983 0.0	#x[1984]
1984 0.0	#x[1985]
1985 0.0	#x[1986]
1986 0.0	#x[1987]
1987 0.0	#x[1988]
1988 0.0	#x[1989]
1989 0.0	#x[1990]
1990 0.0	#x[1991]
1991 0.0	#x[1992]
1992 0.0	#x[1993]
1993 0.0	#x[1994]
1994 0.0	#x[1995]
1995 0.0	#x[1996]
1996 0.0	#x[1997]
1997 0.0	#x[1998]
1998 0.0	#x[1999]
1999 0.0	#x[2000]
2000 0.0	#x[2001]
2001 0.0	#x[2002]
2002 0.0	#x[2003]
2003 0.0	#x[2004]
2004 0.0	#x[2005]
2005 0.0	#x[2006]
2006 0.0	#x[2007]
2007 0.0	#x[2008]
2008 0.0	#x[2009]
2009 0.0	#x[2010]
2010 0.0	#x[2011]
2011 0.0	#x[2012]
2012 0.0	#x[2013]
2013 0.0	#x[2014]
2014 0.0	#x[2015]
2015 0.0	#x[2016]
2016 0.0	#x[2017]
2017 0.0	#x[2018]
2018 0.0	#x[2019]
2019 0.0	#x[2020]
2020 0.0	#x[2021]
2021 0.0	#x[2022]
2022 0.0	#x[2023]
2023 0.0	#x[2024]
2024 0.0	#x[2025]
2025 0.0	#x[2026]
2026 0.0	#x[2027]
2027 0.0	#x[2028]
2028 0.0	#x[2029]
2029 0.0	#x[2030]
2030 0.0	#x[2031]
2031 0.0	#x[2032]
2032 0.0	#x[2033]
2033 0.0	#x[2034]
2034 0.0	#x[2035]
2035 0.0	#x[2036]
2036 0.0	#x[2037]
2037 0.0	#x[2038]
2038 0.0	#x[2039]
2039 0.0	#x[2040]
2040 0.0	#x[2041]
2041 0.0	#x[2042]
2042 0.0	#x[2043]
2043 0.0	#x[2044]
2044 0.0	#x[2045]
2045 0.0	#x[2046]
2046 0.0	#x[2047]
2047 0.0	#x[2048]
2048 0.0	#x[2049]
2049 0.0	#x[2050]
2050 0.0	#x[2051]
2051 0.0	#x[2052]
2052 0.0	#x[2053]
2053 0.0	#x[2054]
2054 0.0	#x[2055]
2055 0.0	#x[2056]
2056 0.0	#x[2057]
2057 0.0	#x[2058]
2058 0.0	#x[2059]
2059 0.0	#x[2060]
2060 0.0	#x[2061]
2061 0.0	#x[2062]
2062 0.0	#x[2063]
2063 0.0	#x[2064]
2064 0.0	#x[2065]
2065 0.0	#x[2066]
2066 0.0	#x[2067]
2067 0.0	#x[2068]
2068 0.0	#x[2069]
2069 0.0	#x[2070]
2070 0.0	#x[2071]
2071 0.0	#x[2072]
2072 0.0	#x[2073]
2073 0.0	#x[2074]
2074 0.0	#x[2075]
2075 0.0	#x[2076]
2076 0.0	#x[2077]
2077 0.0	#x[2078]
2078 0.0	#x[2079]
2079 0.0	#x[2080]
2080 0.0	#x[2081]
2081 0.0	#x[2082]
2082 0.0	#x[2083]
2083 0.0	#x[2084]
2084 0.0	#x[2085]
2085 0.0	#x[2086]
2086 0.0	#x[2087]
2087 0.0	#x[2088]
2088 0.0	#x[2089]
2089 0.0	#x[2090]
2090 0.0	#x[2091]
2091 0.0	#x[2092]
2092 0.0	#x[2093]
2093 0.0	#x[2094]
2094 0.0	#x[2095]
2095 0.0	#x[2096]
2096 0.0	#x[2097]
2097 0.0	#x[2098]
2098 0.0	#x[2099]
2099 0.0	#x[2100]
2100 0.0	#x[2101]
2101 0.0	#x[2102]
2102 0.0	#x[2103]
2103 0.0	#x[2104]
2104 0.0	#x[2105]
2105 0.0	#x[2106]
2106 0.0	#x[2107]
2107 0.0	#x[2108]
2108 0.0	#x[2109]
2109 0.0	#x[2110]
2110 0.0	#x[2111]
2111 0.0	#x[2112]
2112 0.0	#x[2113]
2113 0.0	#x[2114]
2114 0.0	#x[2115]
2115 0.0	#x[2116]
2116 0.0	#x[2117]
2117 0.0	#x[2118]
2118 0.0	#x[2119]
2119 0.0	#x[2120]
2120 0.0	#x[2121]
2121 0.0	#x[2122]
2122 0.0	#x[2123]
2123 0.0	#x[2124]
2124 0.0	#x[2125]
2125 0.0	#x[2126]
2126 0.0	#x[2127]
2127 0.0	#x[2128]
2128 0.0	#x[2129]
2129 0.0	#x[2130]
2130 0.0	#x[2131]
2131 0.0	#x[2132]
2132 0.0	#x[2133]
2133 0.0	#x[2134]
2134 0.0	#x[2135]
2135 0.0	#x[2136]
2136 0.0	#x[2137]
2137 0.0	#x[2138]
2138 0.0	#x[2139]
2139 0.0	#x[2140]
2140 0.0	#x[2141]
2141 0.0	#x[2142]
2142 0.0	#x[2143]
2143 0.0	#x[2144]
2144 0.0	#x[2145]
2145 0.0	#x[2146]
2146 0.0	#x[2147]
2147 0.0	#x[2148]
2148 0.0	#x[2149]
2149 0.0	#x[2150]
2150 0.0	#x[2151]
2151 0.0	#x[2152]
2152 0.0	#x[2153]
2153 0.0	#x[2154]
2154 0.0	#x[2155]
2155 0.0	#x[2156]
2156 0.0	#x[2157]
2157 0.0	#x[2158]
2158 0.0	#x[2159]
2159 0.0	#x[2160]
2160 0.0	#x[2161]
2161 0.0	#x[2162]
2162 0.0	#x[2163]
2163 0.0	#x[2164]
2164 0.0	#x[2165]
2165 0.0	#x[2166]
2166 0.0	#x[2167]
2167 0.0	#x[2168]
2168 0.0	#x[2169]
2169 0.0	#x[2170]
2170 0.0	#x[2171]
2171 0.0	#x[2172]
2172 0.0	#x[2173]
2173 0.0	#x[2174]
2174 0.0	#x[2175]
2175 0.0	#x[2176]
2176 0.0	#x[2177]
2177 0.0	#x[2178]
2178 0.0	#x[2179]
2179 0.0	#x[2180]
2180 0.0	#x[2181]
2181 0.0	#x[2182]
2182 0.0	#x[2183]
2183 0.0	#x[2184]
2184 0.0	#x[2185]
2185 0.0	#x[2186]
2186 0.0	#x[2187]
2187 0.0	#x[2188]
2188 0.0	#x[2189]
2189 0.0	#x[2190]
2190 0.0	#x[2191]
2191 0.0	#x[2192]
2192 0.0	#x[2193]
2193 0.0	#x[2194]
2194 0.0	#x[2195]
2195 0.0	#x[2196]
2196 0.0	#x[2197]
2197 0.0	#x[2198]
2198 0.0	#x[2199]
2199 0.0	#x[2200]
2200 0.0	#x[2201]
2201 0.0	#x[2202]
2202 0.0	#x[2203]
2203 0.0	#x[2204]
2204 0.0	#x[2205]
2205 0.0	#x[2206]
2206 0.0	#x[2207]
2207 0.0	#x[2208]
2208 0.0	#x[2209]
2209 0.0	#x[2210]
2210 0.0	#x[2211]
2211 0.0	#x[2212]
2212 0.0	#x[2213]
2213 0.0	#x[2214]
2214 0.0	#x[2215]
2215 0.0	#x[2216]
2216 0.0	#x[2217]
2217 0.0	#x[2218]
2218 0.0	#x[2219]
2219 0.0	#x[2220]
2220 0.0	#x[2221]
2221 0.0	#x[2222]
2222 0.0	#x[2223]
2223 0.0	#x[2224]
2224 0.0	#x[2225]
2225 0.0	#x[2226]
2226 0.0	#x[2227]
2227 0.0	#x[2228]
2228 0.0	#x[2229]
2229 0.0	#x[2230]
2230 0.0	#x[2231]
2231 0.0	#x[2232]
2232 0.0	#x[2233]
2233 0.0	#x[2234]
2234 0.0	#x[2235]
2235 0.0	#x[2236]
2236 0.0	#x[2237]
2237 0.0	#x[2238]
2238 0.0	#x[2239]
2239 0.0	#x[2240]
2240 0.0	#x[2241]
2241 0.0	#x[2242]
2242 0.0	#x[2243]
2243 0.0	#x[2244]
2244 0.0	#x[2245]
2245 0.0	#x[2246]
2246 0.0	#x[2247]
2247 0.0	#x[2248]
2248 0.0	#x[2249]
2249 0.0	#x[2250]
2250 0.0	#x[2251]
2251 0.0	#x[2252]
2252 0.0	#x[2253]
2253 0.0	#x[2254]
2254 0.0	#x[2255]
2255 0.0	#x[2256]
2256 0.0	#x[2257]
2257 0.0	#x[2258]
2258 0.0	#x[2259]
2259 0.0	#x[2260]
2260 0.0	#x[2261]
2261 0.0	#x[2262]
2262 0.0	#x[2263]
2263 0.0	#x[2264]
2264 0.0	#x[2265]
2265 0.0	#x[2266]
2266 0.0	#x[2267]
2267 0.0	#x[2268]
2268 0.0	#x[2269]
2269 0.0	#x[2270]
2270 0.0	#x[2271]
2271 0.0	#x[2272]
2272 0.0	#x[2273]
2273 0.0	#x[2274]
2274 0.0	#x[2275]
2275 0.0	#x[2276]
2276 0.0	#x[2277]
2277 0.0	#x[2278]
2278 0.0	#x[2279]
2279 0.0	#x[2280]
2280 0.0	#x[2281]
2281 0.0	#x[2282]
2282 0.0	#x[2283]
2283 0.0	#x[2284]
2284 0.0	#x[2285]
2285 0.0	#x[2286]
2286 0.0	#x[2287]
2287 0.0	#x[2288]
2288 0.0	#x[2289]
2289 0.0	#x[2290]
2290 0.0	#x[2291]
2291 0.0	#x[2292]
2292 0.0	#x[2293]
2293 0.0	#x[2294]
2294 0.0	#x[2295]
2295 0.0	#x[2296]
2296 0.0	#x[2297]
2297 0.0	#x[2298]
2298 0.0	#x[2299]
2299 0.0	#x[2300]
2300 0.0	#x[2301]
2301 0.0	#x[2302]
2302 0.0	#x[2303]
2303 0.0	#x[2304]
2304 0.0	#x[2305]
2305 0.0	#x[2306]
2306 0.0	#x[2307]
2307 0.0	#x[2308]
2308 0.0	#x[2309]
2309 0.0	#x[2310]
2310 0.0	#x[2311]
2311 0.0	#x[2312]
2312 0.0	#x[2313]
2313 0.0	#x[2314]
2314 0.0	#x[2315]
2315 0.0	#x[2316]
2316 0.0	#x[2317]
2317 0.0	#x[2318]
2318 0.0	#x[2319]
2319 0.0	#x[2320]
2320 0.0	#x[2321]
2321 0.0	#x[2322]
2322 0.0	#x[2323]
2323 0.0	#x[2324]
2324 0.0	#x[2325]
2325 0.0	#x[2326]
2326 0.0	#x[2327]
2327 0.0	#x[2328]
2328 0.0	#x[2329]
2329 0.0	#x[2330]
2330 0.0	#x[2331]
2331 0.0	#x[2332]
2332 0.0	#x[2333]
2333 0.0	#x[2334]
2334 0.0	#x[2335]
2335 0.0	#x[2336]
2336 0.0	#x[2337]
2337 0.0	#x[2338]
2338 0.0	#x[2339]
2339 0.0	#x[2340]
2340 0.0	#x[2341]
2341 0.0	#x[2342]
2342 0.0	#x[2343]
2343 0.0	#x[2344]
2344 0.0	#x[2345]
2345 0.0	#x[2346]
2346 0.0	#x[2347]
2347 0.0	#x[2348]
2348 0.0	#x[2349]
2349 0.0	#x[2350]
2350 0.0	#x[2351]
2351 0.0	#x[2352]
2352 0.0	#x[2353]
2353 0.0	#x[2354]
2354 0.0	#x[2355]
2355 0.0	#x[2356]
2356 0.0	#x[2357]
2357 0.0	#x[2358]
2358 0.0	#x[2359]
2359 0.0	#x[2360]
2360 0.0	#x[2361]
2361 0.0	#x[2362]
2362 0.0	#x[2363]
2363 0.0	#x[2364]
2364 0.0	#x[2365]
2365 0.0	#x[2366]
2366 0.0	#x[2367]
2367 0.0	#x[2368]
2368 0.0	#x[2369]
2369 0.0	#x[2370]
2370 0.0	#x[2371]
2371 0.0	#x[2372]
2372 0.0	#x[2373]
2373 0.0	#x[2374]
2374 0.0	#x[2375]
2375 0.0	#x[2376]
2376 0.0	#x[2377]
2377 0.0	#x[2378]
2378 0.0	#x[2379]
2379 0.0	#x[2380]
2380 0.0	#x[2381]
2381 0.0	#x[2382]
2382 0.0	#x[2383]
2383 0.0	#x[2384]
2384 0.0	#x[2385]
2385 0.0	#x[2386]
2386 0.0	#x[2387]
2387 0.0	#x[2388]
2388 0.0	#x[2389]
2389 0.0	#x[2390]
2390 0.0	#x[2391]
2391 0.0	#x[2392]
2392 0.0	#x[2393]
2393 0.0	#x[2394]
2394 0.0	#x[2395]
2395 0.0	#x[2396]
2396 0.0	#x[2397]
2397 0.0	#x[2398]
2398 0.0	#x[2399]
2399 0.0	#x[2400]
2400 0.0	#x[2401]
2401 0.0	#x[2402]
2402 0.0	#x[2403]
2403 0.0	#x[2404]
2404 0.0	#x[2405]
2405 0.0	#x[2406]
2406 0.0	#x[2407]
2407 0.0	#x[2408]
2408 0.0	#x[2409]
2409 0.0	#x[2410]
2410 0.0	#x[2411]
2411 0.0	#x[2412]
2412 0.0	#x[2413]
2413 0.0	#x[2414]
2414 0.0	#x[2415]
2415 0.0	#x[2416]
2416 0.0	#x[2417]
2417 0.0	#x[2418]
2418 0.0	#x[2419]
2419 0.0	#x[2420]
2420 0.0	#x[2421]
2421 0.0	#x[2422]
2422 0.0	#x[2423]
2423 0.0	#x[2424]
2424 0.0	#x[2425]
2425 0.0	#x[2426]
2426 0.0	#x[2427]
2427 0.0	#x[2428]
2428 0.0	#x[2429]
2429 0.0	#x[2430]
2430 0.0	#x[2431]
2431 0.0	#x[2432]
2432 0.0	#x[2433]
2433 0.0	#x[2434]
2434 0.0	#x[2435]
2435 0.0	#x[2436]
2436 0.0	#x[2437]
2437 0.0	#x[2438]
2438 0.0	#x[2439]
2439 0.0	#x[2440]
2440 0.0	#x[2441]
2441 0.0	#x[2442]
2442 0.0	#x[2443]
2443 0.0	#x[2444]
2444 0.0	#x[2445]
2445 0.0	#x[2446]
2446 0.0	#x[2447]
2447 0.0	#x[2448]
2448 0.0	#x[2449]
2449 0.0	#x[2450]
2450 0.0	#x[2451]
2451 0.0	#x[2452]
2452 0.0	#x[2453]
2453 0.0	#x[2454]
2454 0.0	#x[2455]
2455 0.0	#x[2456]
2456 0.0	#x[2457]
2457 0.0	#x[2458]
2458 0.0	#x[2459]
2459 0.0	#x[2460]
2460 0.0	#x[2461]
2461 0.0	#x[2462]
2462 0.0	#x[2463]
2463 0.0	#x[2464]
2464 0.0	#x[2465]
2465 0.0	#x[2466]
2466 0.0	#x[2467]
2467 0.0	#x[2468]
2468 0.0	#x[2469]
2469 0.0	#x[2470]
2470 0.0	#x[2471]
2471 0.0	#x[2472]
2472 0.0	#x[2473]
2473 0.0	#x[2474]
2474 0.0	#x[2475]
2475 0.0	#x[2476]
2476 0.0	#x[2477]
2477 0.0	#x[2478]
2478 0.0	#x[2479]
2479 0.0	#x[2480]
2480 0.0	#x[2481]
2481 0.0	#x[2482]
2482 0.0	#x[2483]
2483 0.0	#x[2484]
2484 0.0	#x[2485]
2485 0.0	#x[2486]
2486 0.0	#x[2487]
2487 0.0	#x[2488]
2488 0.0	#x[2489]
2489 0.0	#x[2490]
2490 0.0	#x[2491]
2491 0.0	#x[2492]
2492 0.0	#x[2493]
2493 0.0	#x[2494]
2494 0.0	#x[2495]
2495 0.0	#x[2496]
2496 0.0	#x[2497]
2497 0.0	#x[2498]
2498 0.0	#x[2499]
2499 0.0	#x[2500]
2500 0.0	#u[1]
2501 0.0	#u[2]
2502 0.0	#u[3]
2503 0.0	#u[4]
2504 0.0	#u[5]
2505 0.0	#u[6]
2506 0.0	#u[7]
2507 0.0	#u[8]
2508 0.0	#u[9]
2509 0.0	#u[10]
2510 0.0	#u[11]
2511 0.0	#u[12]
2512 0.0	#u[13]
2513 0.0	#u[14]
2514 0.0	#u[15]
2515 0.0	#u[16]
2516 0.0	#u[17]
2517 0.0	#u[18]
2518 0.0	#u[19]
2519 0.0	#u[20]
2520 0.0	#u[21]
2521 0.0	#u[22]
2522 0.0	#u[23]
2523 0.0	#u[24]
2524 0.0	#u[25]
2525 0.0	#u[26]
2526 0.0	#u[27]
2527 0.0	#u[28]
2528 0.0	#u[29]
2529 0.0	#u[30]
2530 0.0	#u[31]
2531 0.0	#u[32]
2532 0.0	#u[33]
2533 0.0	#u[34]
2534 0.0	#u[35]
2535 0.0	#u[36]
2536 0.0	#u[37]
2537 0.0	#u[38]
2538 0.0	#u[39]
2539 0.0	#u[40]
2540 0.0	#u[41]
2541 0.0	#u[42]
2542 0.0	#u[43]
2543 0.0	#u[44]
2544 0.0	#u[45]
2545 0.0	#u[46]
2546 0.0	#u[47]
2547 0.0	#u[48]
2548 0.0	#u[49]
2549 0.0	#u[50]
2550 0.0	#u[51]
2551 0.0	#u[52]
2552 0.0	#u[53]
2553 0.0	#u[54]
2554 0.0	#u[55]
2555 0.0	#u[56]
2556 0.0	#u[57]
2557 0.0	#u[58]
2558 0.0	#u[59]
2559 0.0	#u[60]
2560 0.0	#u[61]
2561 0.0	#u[62]
2562 0.0	#u[63]
2563 0.0	#u[64]
2564 0.0	#u[65]
2565 0.0	#u[66]
2566 0.0	#u[67]
2567 0.0	#u[68]
2568 0.0	#u[69]
2569 0.0	#u[70]
2570 0.0	#u[71]
2571 0.0	#u[72]
2572 0.0	#u[73]
2573 0.0	#u[74]
2574 0.0	#u[75]
2575 0.0	#u[76]
2576 0.0	#u[77]
2577 0.0	#u[78]
2578 0.0	#u[79]
2579 0.0	#u[80]
2580 0.0	#u[81]
2581 0.0	#u[82]
2582 0.0	#u[83]
2583 0.0	#u[84]
2584 0.0	#u[85]
2585 0.0	#u[86]
2586 0.0	#u[87]
2587 0.0	#u[88]
2588 0.0	#u[89]
2589 0.0	#u[90]
2590 0.0	#u[91]
2591 0.0	#u[92]
2592 0.0	#u[93]
2593 0.0	#u[94]
2594 0.0	#u[95]
2595 0.0	#u[96]
2596 0.0	#u[97]
2597 0.0	#u[98]
2598 0.0	#u[99]
2599 0.0	#u[100]
2600 0.0	#u[101]
2601 0.0	#u[102]
2602 0.0	#u[103]
2603 0.0	#u[104]
2604 0.0	#u[105]
2605 0.0	#u[106]
2606 0.0	#u[107]
2607 0.0	#u[108]
2608 0.0	#u[109]
2609 0.0	#u[110]
2610 0.0	#u[111]
2611 0.0	#u[112]
2612 0.0	#u[113]
2613 0.0	#u[114]
2614 0.0	#u[115]
2615 0.0	#u[116]
2616 0.0	#u[117]
2617 0.0	#u[118]
2618 0.0	#u[119]
2619 0.0	#u[120]
2620 0.0	#u[121]
2621 0.0	#u[122]
2622 0.0	#u[123]
2623 0.0	#u[124]
2624 0.0	#u[125]
2625 0.0	#u[126]
2626 0.0	#u[127]
2627 0.0	#u[128]
2628 0.0	#u[129]
2629 0.0	#u[130]
2630 0.0	#u[131]
2631 0.0	#u[132]
2632 0.0	#u[133]
2633 0.0	#u[134]
2634 0.0	#u[135]
2635 0.0	#u[136]
2636 0.0	#u[137]
2637 0.0	#u[138]
2638 0.0	#u[139]
2639 0.0	#u[140]
2640 0.0	#u[141]
2641 0.0	#u[142]
2642 0.0	#u[143]
2643 0.0	#u[144]
2644 0.0	#u[145]
2645 0.0	#u[146]
2646 0.0	#u[147]
2647 0.0	#u[148]
2648 0.0	#u[149]
2649 0.0	#u[150]
2650 0.0	#u[151]
2651 0.0	#u[152]
2652 0.0	#u[153]
2653 0.0	#u[154]
2654 0.0	#u[155]
2655 0.0	#u[156]
2656 0.0	#u[157]
2657 0.0	#u[158]
2658 0.0	#u[159]
2659 0.0	#u[160]
2660 0.0	#u[161]
2661 0.0	#u[162]
2662 0.0	#u[163]
2663 0.0	#u[164]
2664 0.0	#u[165]
2665 0.0	#u[166]
2666 0.0	#u[167]
2667 0.0	#u[168]
2668 0.0	#u[169]
2669 0.0	#u[170]
2670 0.0	#u[171]
2671 0.0	#u[172]
2672 0.0	#u[173]
2673 0.0	#u[174]
2674 0.0	#u[175]
2675 0.0	#u[176]
2676 0.0	#u[177]
2677 0.0	#u[178]
2678 0.0	#u[179]
2679 0.0	#u[180]
2680 0.0	#u[181]
2681 0.0	#u[182]
2682 0.0	#u[183]
2683 0.0	#u[184]
2684 0.0	#u[185]
2685 0.0	#u[186]
2686 0.0	#u[187]
2687 0.0	#u[188]
2688 0.0	#u[189]
2689 0.0	#u[190]
2690 0.0	#u[191]
2691 0.0	#u[192]
2692 0.0	#u[193]
2693 0.0	#u[194]
2694 0.0	#u[195]
2695 0.0	#u[196]
2696 0.0	#u[197]
2697 0.0	#u[198]
2698 0.0	#u[199]
2699 0.0	#u[200]
2700 0.0	#u[201]
2701 0.0	#u[202]
2702 0.0	#u[203]
2703 0.0	#u[204]
2704 0.0	#u[205]
2705 0.0	#u[206]
2706 0.0	#u[207]
2707 0.0	#u[208]
2708 0.0	#u[209]
2709 0.0	#u[210]
2710 0.0	#u[211]
2711 0.0	#u[212]
2712 0.0	#u[213]
2713 0.0	#u[214]
2714 0.0	#u[215]
2715 0.0	#u[216]
2716 0.0	#u[217]
2717 0.0	#u[218]
2718 0.0	#u[219]
2719 0.0	#u[220]
2720 0.0	#u[221]
2721 0.0	#u[222]
2722 0.0	#u[223]
2723 0.0	#u[224]
2724 0.0	#u[225]
2725 0.0	#u[226]
2726 0.0	#u[227]
2727 0.0	#u[228]
2728 0.0	#u[229]
2729 0.0	#u[230]
2730 0.0	#u[231]
2731 0.0	#u[232]
2732 0.0	#u[233]
2733 0.0	#u[234]
2734 0.0	#u[235]
2735 0.0	#u[236]
2736 0.0	#u[237]
2737 0.0	#u[238]
2738 0.0	#u[239]
2739 0.0	#u[240]
2740 0.0	#u[241]
2741 0.0	#u[242]
2742 0.0	#u[243]
2743 0.0	#u[244]
2744 0.0	#u[245]
2745 0.0	#u[246]
2746 0.0	#u[247]
2747 0.0	#u[248]
2748 0.0	#u[249]
2749 0.0	#u[250]
2750 0.0	#u[251]
2751 0.0	#u[252]
2752 0.0	#u[253]
2753 0.0	#u[254]
2754 0.0	#u[255]
2755 0.0	#u[256]
2756 0.0	#u[257]
2757 0.0	#u[258]
2758 0.0	#u[259]
2759 0.0	#u[260]
2760 0.0	#u[261]
2761 0.0	#u[262]
2762 0.0	#u[263]
2763 0.0	#u[264]
2764 0.0	#u[265]
2765 0.0	#u[266]
2766 0.0	#u[267]
2767 0.0	#u[268]
2768 0.0	#u[269]
2769 0.0	#u[270]
2770 0.0	#u[271]
2771 0.0	#u[272]
2772 0.0	#u[273]
2773 0.0	#u[274]
2774 0.0	#u[275]
2775 0.0	#u[276]
2776 0.0	#u[277]
2777 0.0	#u[278]
2778 0.0	#u[279]
2779 0.0	#u[280]
2780 0.0	#u[281]
2781 0.0	#u[282]
2782 0.0	#u[283]
2783 0.0	#u[284]
2784 0.0	#u[285]
2785 0.0	#u[286]
2786 0.0	#u[287]
2787 0.0	#u[288]
2788 0.0	#u[289]
2789 0.0	#u[290]
2790 0.0	#u[291]
2791 0.0	#u[292]
2792 0.0	#u[293]
2793 0.0	#u[294]
2794 0.0	#u[295]
2795 0.0	#u[296]
2796 0.0	#u[297]
2797 0.0	#u[298]
2798 0.0	#u[299]
2799 0.0	#u[300]
2800 0.0	#u[301]
2801 0.0	#u[302]
2802 0.0	#u[303]
2803 0.0	#u[304]
2804 0.0	#u[305]
2805 0.0	#u[306]
2806 0.0	#u[307]
2807 0.0	#u[308]
2808 0.0	#u[309]
2809 0.0	#u[310]
2810 0.0	#u[311]
2811 0.0	#u[312]
2812 0.0	#u[313]
2813 0.0	#u[314]
2814 0.0	#u[315]
2815 0.0	#u[316]
2816 0.0	#u[317]
2817 0.0	#u[318]
2818 0.0	#u[319]
2819 0.0	#u[320]
2820 0.0	#u[321]
2821 0.0	#u[322]
2822 0.0	#u[323]
2823 0.0	#u[324]
2824 0.0	#u[325]
2825 0.0	#u[326]
2826 0.0	#u[327]
2827 0.0	#u[328]
2828 0.0	#u[329]
2829 0.0	#u[330]
2830 0.0	#u[331]
2831 0.0	#u[332]
2832 0.0	#u[333]
2833 0.0	#u[334]
2834 0.0	#u[335]
2835 0.0	#u[336]
2836 0.0	#u[337]
2837 0.0	#u[338]
2838 0.0	#u[339]
2839 0.0	#u[340]
2840 0.0	#u[341]
2841 0.0	#u[342]
2842 0.0	#u[343]
2843 0.0	#u[344]
2844 0.0	#u[345]
2845 0.0	#u[346]
2846 0.0	#u[347]
2847 0.0	#u[348]
2848 0.0	#u[349]
2849 0.0	#u[350]
2850 0.0	#u[351]
2851 0.0	#u[352]
2852 0.0	#u[353]
2853 0.0	#u[354]
2854 0.0	#u[355]
2855 0.0	#u[356]
2856 0.0	#u[357]
2857 0.0	#u[358]
2858 0.0	#u[359]
2859 0.0	#u[360]
2860 0.0	#u[361]
2861 0.0	#u[362]
2862 0.0	#u[363]
2863 0.0	#u[364]
2864 0.0	#u[365]
2865 0.0	#u[366]
2866 0.0	#u[367]
2867 0.0	#u[368]
2868 0.0	#u[369]
2869 0.0	#u[370]
2870 0.0	#u[371]
2871 0.0	#u[372]
2872 0.0	#u[373]
2873 0.0	#u[374]
2874 0.0	#u[375]
2875 0.0	#u[376]
2876 0.0	#u[377]
2877 0.0	#u[378]
2878 0.0	#u[379]
2879 0.0	#u[380]
2880 0.0	#u[381]
2881 0.0	#u[382]
2882 0.0	#u[383]
2883 0.0	#u[384]
2884 0.0	#u[385]
2885 0.0	#u[386]
2886 0.0	#u[387]
2887 0.0	#u[388]
2888 0.0	#u[389]
2889 0.0	#u[390]
2890 0.0	#u[391]
2891 0.0	#u[392]
2892 0.0	#u[393]
2893 0.0	#u[394]
2894 0.0	#u[395]
2895 0.0	#u[396]
2896 0.0	#u[397]
2897 0.0	#u[398]
2898 0.0	#u[399]
2899 0.0	#u[400]
2900 0.0	#u[401]
2901 0.0	#u[402]
2902 0.0	#u[403]
2903 0.0	#u[404]
2904 0.0	#u[405]
2905 0.0	#u[406]
2906 0.0	#u[407]
2907 0.0	#u[408]
2908 0.0	#u[409]
2909 0.0	#u[410]
2910 0.0	#u[411]
2911 0.0	#u[412]
2912 0.0	#u[413]
2913 0.0	#u[414]
2914 0.0	#u[415]
2915 0.0	#u[416]
2916 0.0	#u[417]
2917 0.0	#u[418]
2918 0.0	#u[419]
2919 0.0	#u[420]
2920 0.0	#u[421]
2921 0.0	#u[422]
2922 0.0	#u[423]
2923 0.0	#u[424]
2924 0.0	#u[425]
2925 0.0	#u[426]
2926 0.0	#u[427]
2927 0.0	#u[428]
2928 0.0	#u[429]
2929 0.0	#u[430]
2930 0.0	#u[431]
2931 0.0	#u[432]
2932 0.0	#u[433]
2933 0.0	#u[434]
2934 0.0	#u[435]
2935 0.0	#u[436]
2936 0.0	#u[437]
2937 0.0	#u[438]
2938 0.0	#u[439]
2939 0.0	#u[440]
2940 0.0	#u[441]
2941 0.0	#u[442]
2942 0.0	#u[443]
2943 0.0	#u[444]
2944 0.0	#u[445]
2945 0.0	#u[446]
2946 0.0	#u[447]
2947 0.0	#u[448]
2948 0.0	#u[449]
2949 0.0	#u[450]
2950 0.0	#u[451]
2951 0.0	#u[452]
2952 0.0	#u[453]
2953 0.0	#u[454]
2954 0.0	#u[455]
2955 0.0	#u[456]
2956 0.0	#u[457]
2957 0.0	#u[458]
2958 0.0	#u[459]
2959 0.0	#u[460]
2960 0.0	#u[461]
2961 0.0	#u[462]
2962 0.0	#u[463]
2963 0.0	#u[464]
2964 0.0	#u[465]
2965 0.0	#u[466]
2966 0.0	#u[467]
2967 0.0	#u[468]
2968 0.0	#u[469]
2969 0.0	#u[470]
2970 0.0	#u[471]
2971 0.0	#u[472]
2972 0.0	#u[473]
2973 0.0	#u[474]
2974 0.0	#u[475]
2975 0.0	#u[476]
2976 0.0	#u[477]
2977 0.0	#u[478]
2978 0.0	#u[479]
2979 0.0	#u[480]
2980 0.0	#u[481]
2981 0.0	#u[482]
2982 0.0	#u[483]
2983 0.0	#u[484]
2984 0.0	#u[485]
2985 0.0	#u[486]
2986 0.0	#u[487]
2987 0.0	#u[488]
2988 0.0	#u[489]
2989 0.0	#u[490]
2990 0.0	#u[491]
2991 0.0	#u[492]
2992 0.0	#u[493]
2993 0.0	#u[494]
2994 0.0	#u[495]
2995 0.0	#u[496]
2996 0.0	#u[497]
2997 0.0	#u[498]
2998 0.0	#u[499]
2999 0.0	#u[500]
3000 0.0	#u[501]
3001 0.0	#u[502]
3002 0.0	#u[503]
3003 0.0	#u[504]
3004 0.0	#u[505]
3005 0.0	#u[506]
3006 0.0	#u[507]
3007 0.0	#u[508]
3008 0.0	#u[509]
3009 0.0	#u[510]
3010 0.0	#u[511]
3011 0.0	#u[512]
3012 0.0	#u[513]
3013 0.0	#u[514]
3014 0.0	#u[515]
3015 0.0	#u[516]
3016 0.0	#u[517]
3017 0.0	#u[518]
3018 0.0	#u[519]
3019 0.0	#u[520]
3020 0.0	#u[521]
3021 0.0	#u[522]
3022 0.0	#u[523]
3023 0.0	#u[524]
3024 0.0	#u[525]
3025 0.0	#u[526]
3026 0.0	#u[527]
3027 0.0	#u[528]
3028 0.0	#u[529]
3029 0.0	#u[530]
3030 0.0	#u[531]
3031 0.0	#u[532]
3032 0.0	#u[533]
3033 0.0	#u[534]
3034 0.0	#u[535]
3035 0.0	#u[536]
3036 0.0	#u[537]
3037 0.0	#u[538]
3038 0.0	#u[539]
3039 0.0	#u[540]
3040 0.0	#u[541]
3041 0.0	#u[542]
3042 0.0	#u[543]
3043 0.0	#u[544]
3044 0.0	#u[545]
3045 0.0	#u[546]
3046 0.0	#u[547]
3047 0.0	#u[548]
3048 0.0	#u[549]
3049 0.0	#u[550]
3050 0.0	#u[551]
3051 0.0	#u[552]
3052 0.0	#u[553]
3053 0.0	#u[554]
3054 0.0	#u[555]
3055 0.0	#u[556]
3056 0.0	#u[557]
3057 0.0	#u[558]
3058 0.0	#u[559]
3059 0.0	#u[560]
3060 0.0	#u[561]
3061 0.0	#u[562]
3062 0.0	#u[563]
3063 0.0	#u[564]
3064 0.0	#u[565]
3065 0.0	#u[566]
3066 0.0	#u[567]
3067 0.0	#u[568]
3068 0.0	#u[569]
3069 0.0	#u[570]
3070 0.0	#u[571]
3071 0.0	#u[572]
3072 0.0	#u[573]
3073 0.0	#u[574]
3074 0.0	#u[575]
3075 0.0	#u[576]
3076 0.0	#u[577]
3077 0.0	#u[578]
3078 0.0	#u[579]
3079 0.0	#u[580]
3080 0.0	#u[581]
3081 0.0	#u[582]
3082 0.0	#u[583]
3083 0.0	#u[584]
3084 0.0	#u[585]
3085 0.0	#u[586]
3086 0.0	#u[587]
3087 0.0	#u[588]
3088 0.0	#u[589]
3089 0.0	#u[590]
3090 0.0	#u[591]
3091 0.0	#u[592]
3092 0.0	#u[593]
3093 0.0	#u[594]
3094 0.0	#u[595]
3095 0.0	#u[596]
3096 0.0	#u[597]
3097 0.0	#u[598]
3098 0.0	#u[599]
3099 0.0	#u[600]
3100 0.0	#u[601]
3101 0.0	#u[602]
3102 0.0	#u[603]
3103 0.0	#u[604]
3104 0.0	#u[605]
3105 0.0	#u[606]
3106 0.0	#u[607]
3107 0.0	#u[608]
3108 0.0	#u[609]
3109 0.0	#u[610]
3110 0.0	#u[611]
3111 0.0	#u[612]
3112 0.0	#u[613]
3113 0.0	#u[614]
3114 0.0	#u[615]
3115 0.0	#u[616]
3116 0.0	#u[617]
3117 0.0	#u[618]
3118 0.0	#u[619]
3119 0.0	#u[620]
3120 0.0	#u[621]
3121 0.0	#u[622]
3122 0.0	#u[623]
3123 0.0	#u[624]
3124 0.0	#u[625]
3125 0.0	#u[626]
3126 0.0	#u[627]
3127 0.0	#u[628]
3128 0.0	#u[629]
3129 0.0	#u[630]
3130 0.0	#u[631]
3131 0.0	#u[632]
3132 0.0	#u[633]
3133 0.0	#u[634]
3134 0.0	#u[635]
3135 0.0	#u[636]
3136 0.0	#u[637]
3137 0.0	#u[638]
3138 0.0	#u[639]
3139 0.0	#u[640]
3140 0.0	#u[641]
3141 0.0	#u[642]
3142 0.0	#u[643]
3143 0.0	#u[644]
3144 0.0	#u[645]
3145 0.0	#u[646]
3146 0.0	#u[647]
3147 0.0	#u[648]
3148 0.0	#u[649]
3149 0.0	#u[650]
3150 0.0	#u[651]
3151 0.0	#u[652]
3152 0.0	#u[653]
3153 0.0	#u[654]
3154 0.0	#u[655]
3155 0.0	#u[656]
3156 0.0	#u[657]
3157 0.0	#u[658]
3158 0.0	#u[659]
3159 0.0	#u[660]
3160 0.0	#u[661]
3161 0.0	#u[662]
3162 0.0	#u[663]
3163 0.0	#u[664]
3164 0.0	#u[665]
3165 0.0	#u[666]
3166 0.0	#u[667]
3167 0.0	#u[668]
3168 0.0	#u[669]
3169 0.0	#u[670]
3170 0.0	#u[671]
3171 0.0	#u[672]
3172 0.0	#u[673]
3173 0.0	#u[674]
3174 0.0	#u[675]
3175 0.0	#u[676]
3176 0.0	#u[677]
3177 0.0	#u[678]
3178 0.0	#u[679]
3179 0.0	#u[680]
3180 0.0	#u[681]
3181 0.0	#u[682]
3182 0.0	#u[683]
3183 0.0	#u[684]
3184 0.0	#u[685]
3185 0.0	#u[686]
3186 0.0	#u[687]
3187 0.0	#u[688]
3188 0.0	#u[689]
3189 0.0	#u[690]
3190 0.0	#u[691]
3191 0.0	#u[692]
3192 0.0	#u[693]
3193 0.0	#u[694]
3194 0.0	#u[695]
3195 0.0	#u[696]
3196 0.0	#u[697]
3197 0.0	#u[698]
3198 0.0	#u[699]
3199 0.0	#u[700]
3200 0.0	#u[701]
3201 0.0	#u[702]
3202 0.0	#u[703]
3203 0.0	#u[704]
3204 0.0	#u[705]
3205 0.0	#u[706]
3206 0.0	#u[707]
3207 0.0	#u[708]
3208 0.0	#u[709]
3209 0.0	#u[710]
3210 0.0	#u[711]
3211 0.0	#u[712]
3212 0.0	#u[713]
3213 0.0	#u[714]
3214 0.0	#u[715]
3215 0.0	#u[716]
3216 0.0	#u[717]
3217 0.0	#u[718]
3218 0.0	#u[719]
3219 0.0	#u[720]
3220 0.0	#u[721]
3221 0.0	#u[722]
3222 0.0	#u[723]
3223 0.0	#u[724]
3224 0.0	#u[725]
3225 0.0	#u[726]
3226 0.0	#u[727]
3227 0.0	#u[728]
3228 0.0	#u[729]
3229 0.0	#u[730]
3230 0.0	#u[731]
3231 0.0	#u[732]
3232 0.0	#u[733]
3233 0.0	#u[734]
3234 0.0	#u[735]
3235 0.0	#u[736]
3236 0.0	#u[737]
3237 0.0	#u[738]
3238 0.0	#u[739]
3239 0.0	#u[740]
3240 0.0	#u[741]
3241 0.0	#u[742]
3242 0.0	#u[743]
3243 0.0	#u[744]
3244 0.0	#u[745]
3245 0.0	#u[746]
3246 0.0	#u[747]
3247 0.0	#u[748]
3248 0.0	#u[749]
3249 0.0	#u[750]
3250 0.0	#u[751]
3251 0.0	#u[752]
3252 0.0	#u[753]
3253 0.0	#u[754]
3254 0.0	#u[755]
3255 0.0	#u[756]
3256 0.0	#u[757]
3257 0.0	#u[758]
3258 0.0	#u[759]
3259 0.0	#u[760]
3260 0.0	#u[761]
3261 0.0	#u[762]
3262 0.0	#u[763]
3263 0.0	#u[764]
3264 0.0	#u[765]
3265 0.0	#u[766]
3266 0.0	#u[767]
3267 0.0	#u[768]
3268 0.0	#u[769]
3269 0.0	#u[770]
3270 0.0	#u[771]
3271 0.0	#u[772]
3272 0.0	#u[773]
3273 0.0	#u[774]
3274 0.0	#u[775]
3275 0.0	#u[776]
3276 0.0	#u[777]
3277 0.0	#u[778]
3278 0.0	#u[779]
3279 0.0	#u[780]
3280 0.0	#u[781]
3281 0.0	#u[782]
3282 0.0	#u[783]
3283 0.0	#u[784]
3284 0.0	#u[785]
3285 0.0	#u[786]
3286 0.0	#u[787]
3287 0.0	#u[788]
3288 0.0	#u[789]
3289 0.0	#u[790]
3290 0.0	#u[791]
3291 0.0	#u[792]
3292 0.0	#u[793]
3293 0.0	#u[794]
3294 0.0	#u[795]
3295 0.0	#u[796]
3296 0.0	#u[797]
3297 0.0	#u[798]
3298 0.0	#u[799]
3299 0.0	#u[800]
3300 0.0	#u[801]
3301 0.0	#u[802]
3302 0.0	#u[803]
3303 0.0	#u[804]
3304 0.0	#u[805]
3305 0.0	#u[806]
3306 0.0	#u[807]
3307 0.0	#u[808]
3308 0.0	#u[809]
3309 0.0	#u[810]
3310 0.0	#u[811]
3311 0.0	#u[812]
3312 0.0	#u[813]
3313 0.0	#u[814]
3314 0.0	#u[815]
3315 0.0	#u[816]
3316 0.0	#u[817]
3317 0.0	#u[818]
3318 0.0	#u[819]
3319 0.0	#u[820]
3320 0.0	#u[821]
3321 0.0	#u[822]
3322 0.0	#u[823]
3323 0.0	#u[824]
3324 0.0	#u[825]
3325 0.0	#u[826]
3326 0.0	#u[827]
3327 0.0	#u[828]
3328 0.0	#u[829]
3329 0.0	#u[830]
3330 0.0	#u[831]
3331 0.0	#u[832]
3332 0.0	#u[833]
3333 0.0	#u[834]
3334 0.0	#u[835]
3335 0.0	#u[836]
3336 0.0	#u[837]
3337 0.0	#u[838]
3338 0.0	#u[839]
3339 0.0	#u[840]
3340 0.0	#u[841]
3341 0.0	#u[842]
3342 0.0	#u[843]
3343 0.0	#u[844]
3344 0.0	#u[845]
3345 0.0	#u[846]
3346 0.0	#u[847]
3347 0.0	#u[848]
3348 0.0	#u[849]
3349 0.0	#u[850]
3350 0.0	#u[851]
3351 0.0	#u[852]
3352 0.0	#u[853]
3353 0.0	#u[854]
3354 0.0	#u[855]
3355 0.0	#u[856]
3356 0.0	#u[857]
3357 0.0	#u[858]
3358 0.0	#u[859]
3359 0.0	#u[860]
3360 0.0	#u[861]
3361 0.0	#u[862]
3362 0.0	#u[863]
3363 0.0	#u[864]
3364 0.0	#u[865]
3365 0.0	#u[866]
3366 0.0	#u[867]
3367 0.0	#u[868]
3368 0.0	#u[869]
3369 0.0	#u[870]
3370 0.0	#u[871]
3371 0.0	#u[872]
3372 0.0	#u[873]
3373 0.0	#u[874]
3374 0.0	#u[875]
3375 0.0	#u[876]
3376 0.0	#u[877]
3377 0.0	#u[878]
3378 0.0	#u[879]
3379 0.0	#u[880]
3380 0.0	#u[881]
3381 0.0	#u[882]
3382 0.0	#u[883]
3383 0.0	#u[884]
3384 0.0	#u[885]
3385 0.0	#u[886]
3386 0.0	#u[887]
3387 0.0	#u[888]
3388 0.0	#u[889]
3389 0.0	#u[890]
3390 0.0	#u[891]
3391 0.0	#u[892]
3392 0.0	#u[893]
3393 0.0	#u[894]
3394 0.0	#u[895]
3395 0.0	#u[896]
3396 0.0	#u[897]
3397 0.0	#u[898]
3398 0.0	#u[899]
3399 0.0	#u[900]
3400 0.0	#u[901]
3401 0.0	#u[902]
3402 0.0	#u[903]
3403 0.0	#u[904]
3404 0.0	#u[905]
3405 0.0	#u[906]
3406 0.0	#u[907]
3407 0.0	#u[908]
3408 0.0	#u[909]
3409 0.0	#u[910]
3410 0.0	#u[911]
3411 0.0	#u[912]
3412 0.0	#u[913]
3413 0.0	#u[914]
3414 0.0	#u[915]
3415 0.0	#u[916]
3416 0.0	#u[917]
3417 0.0	#u[918]
3418 0.0	#u[919]
3419 0.0	#u[920]
3420 0.0	#u[921]
3421 0.0	#u[922]
3422 0.0	#u[923]
3423 0.0	#u[924]
3424 0.0	#u[925]
3425 0.0	#u[926]
3426 0.0	#u[927]
3427 0.0	#u[928]
3428 0.0	#u[929]
3429 0.0	#u[930]
3430 0.0	#u[931]
3431 0.0	#u[932]
3432 0.0	#u[933]
3433 0.0	#u[934]
3434 0.0	#u[935]
3435 0.0	#u[936]
3436 0.0	#u[937]
3437 0.0	#u[938]
3438 0.0	#u[939]
3439 0.0	#u[940]
3440 0.0	#u[941]
3441 0.0	#u[942]
3442 0.0	#u[943]
3443 0.0	#u[944]
3444 0.0	#u[945]
3445 0.0	#u[946]
3446 0.0	#u[947]
3447 0.0	#u[948]
3448 0.0	#u[949]
3449 0.0	#u[950]
3450 0.0	#u[951]
3451 0.0	#u[952]
3452 0.0	#u[953]
3453 0.0	#u[954]
3454 0.0	#u[955]
3455 0.0	#u[956]
3456 0.0	#u[957]
3457 0.0	#u[958]
3458 0.0	#u[959]
3459 0.0	#u[960]
3460 0.0	#u[961]
3461 0.0	#u[962]
3462 0.0	#u[963]
3463 0.0	#u[964]
3464 0.0	#u[965]
3465 0.0	#u[966]
3466 0.0	#u[967]
3467 0.0	#u[968]
3468 0.0	#u[969]
3469 0.0	#u[970]
3470 0.0	#u[971]
3471 0.0	#u[972]
3472 0.0	#u[973]
3473 0.0	#u[974]
3474 0.0	#u[975]
3475 0.0	#u[976]
3476 0.0	#u[977]
3477 0.0	#u[978]
3478 0.0	#u[979]
3479 0.0	#u[980]
3480 0.0	#u[981]
3481 0.0	#u[982]
3482 0.0	#u[983]
3483 0.0	#u[984]
3484 0.0	#u[985]
3485 0.0	#u[986]
3486 0.0	#u[987]
3487 0.0	#u[988]
3488 0.0	#u[989]
3489 0.0	#u[990]
3490 0.0	#u[991]
3491 0.0	#u[992]
3492 0.0	#u[993]
3493 0.0	#u[994]
3494 0.0	#u[995]
3495 0.0	#u[996]
3496 0.0	#u[997]
3497 0.0	#u[998]
3498 0.0	#u[999]
3499 0.0	#u[1000]
3500 0.0	#u[1001]
3501 0.0	#u[1002]
3502 0.0	#u[1003]
3503 0.0	#u[1004]
3504 0.0	#u[1005]
3505 0.0	#u[1006]
3506 0.0	#u[1007]
3507 0.0	#u[1008]
3508 0.0	#u[1009]
3509 0.0	#u[1010]
3510 0.0	#u[1011]
3511 0.0	#u[1012]
3512 0.0	#u[1013]
3513 0.0	#u[1014]
3514 0.0	#u[1015]
3515 0.0	#u[1016]
3516 0.0	#u[1017]
3517 0.0	#u[1018]
3518 0.0	#u[1019]
3519 0.0	#u[1020]
3520 0.0	#u[1021]
3521 0.0	#u[1022]
3522 0.0	#u[1023]
3523 0.0	#u[1024]
3524 0.0	#u[1025]
3525 0.0	#u[1026]
3526 0.0	#u[1027]
3527 0.0	#u[1028]
3528 0.0	#u[1029]
3529 0.0	#u[1030]
3530 0.0	#u[1031]
3531 0.0	#u[1032]
3532 0.0	#u[1033]
3533 0.0	#u[1034]
3534 0.0	#u[1035]
3535 0.0	#u[1036]
3536 0.0	#u[1037]
3537 0.0	#u[1038]
3538 0.0	#u[1039]
3539 0.0	#u[1040]
3540 0.0	#u[1041]
3541 0.0	#u[1042]
3542 0.0	#u[1043]
3543 0.0	#u[1044]
3544 0.0	#u[1045]
3545 0.0	#u[1046]
3546 0.0	#u[1047]
3547 0.0	#u[1048]
3548 0.0	#u[1049]
3549 0.0	#u[1050]
3550 0.0	#u[1051]
3551 0.0	#u[1052]
3552 0.0	#u[1053]
3553 0.0	#u[1054]
3554 0.0	#u[1055]
3555 0.0	#u[1056]
3556 0.0	#u[1057]
3557 0.0	#u[1058]
3558 0.0	#u[1059]
3559 0.0	#u[1060]
3560 0.0	#u[1061]
3561 0.0	#u[1062]
3562 0.0	#u[1063]
3563 0.0	#u[1064]
3564 0.0	#u[1065]
3565 0.0	#u[1066]
3566 0.0	#u[1067]
3567 0.0	#u[1068]
3568 0.0	#u[1069]
3569 0.0	#u[1070]
3570 0.0	#u[1071]
3571 0.0	#u[1072]
3572 0.0	#u[1073]
3573 0.0	#u[1074]
3574 0.0	#u[1075]
3575 0.0	#u[1076]
3576 0.0	#u[1077]
3577 0.0	#u[1078]
3578 0.0	#u[1079]
3579 0.0	#u[1080]
3580 0.0	#u[1081]
3581 0.0	#u[1082]
3582 0.0	#u[1083]
3583 0.0	#u[1084]
3584 0.0	#u[1085]
3585 0.0	#u[1086]
3586 0.0	#u[1087]
3587 0.0	#u[1088]
3588 0.0	#u[1089]
3589 0.0	#u[1090]
3590 0.0	#u[1091]
3591 0.0	#u[1092]
3592 0.0	#u[1093]
3593 0.0	#u[1094]
3594 0.0	#u[1095]
3595 0.0	#u[1096]
3596 0.0	#u[1097]
3597 0.0	#u[1098]
3598 0.0	#u[1099]
3599 0.0	#u[1100]
3600 0.0	#u[1101]
3601 0.0	#u[1102]
3602 0.0	#u[1103]
3603 0.0	#u[1104]
3604 0.0	#u[1105]
3605 0.0	#u[1106]
3606 0.0	#u[1107]
3607 0.0	#u[1108]
3608 0.0	#u[1109]
3609 0.0	#u[1110]
3610 0.0	#u[1111]
3611 0.0	#u[1112]
3612 0.0	#u[1113]
3613 0.0	#u[1114]
3614 0.0	#u[1115]
3615 0.0	#u[1116]
3616 0.0	#u[1117]
3617 0.0	#u[1118]
3618 0.0	#u[1119]
3619 0.0	#u[1120]
3620 0.0	#u[1121]
3621 0.0	#u[1122]
3622 0.0	#u[1123]
3623 0.0	#u[1124]
3624 0.0	#u[1125]
3625 0.0	#u[1126]
3626 0.0	#u[1127]
3627 0.0	#u[1128]
3628 0.0	#u[1129]
3629 0.0	#u[1130]
3630 0.0	#u[1131]
3631 0.0	#u[1132]
3632 0.0	#u[1133]
3633 0.0	#u[1134]
3634 0.0	#u[1135]
3635 0.0	#u[1136]
3636 0.0	#u[1137]
3637 0.0	#u[1138]
3638 0.0	#u[1139]
3639 0.0	#u[1140]
3640 0.0	#u[1141]
3641 0.0	#u[1142]
3642 0.0	#u[1143]
3643 0.0	#u[1144]
3644 0.0	#u[1145]
3645 0.0	#u[1146]
3646 0.0	#u[1147]
3647 0.0	#u[1148]
3648 0.0	#u[1149]
3649 0.0	#u[1150]
3650 0.0	#u[1151]
3651 0.0	#u[1152]
3652 0.0	#u[1153]
3653 0.0	#u[1154]
3654 0.0	#u[1155]
3655 0.0	#u[1156]
3656 0.0	#u[1157]
3657 0.0	#u[1158]
3658 0.0	#u[1159]
3659 0.0	#u[1160]
3660 0.0	#u[1161]
3661 0.0	#u[1162]
3662 0.0	#u[1163]
3663 0.0	#u[1164]
3664 0.0	#u[1165]
3665 0.0	#u[1166]
3666 0.0	#u[1167]
3667 0.0	#u[1168]
3668 0.0	#u[1169]
3669 0.0	#u[1170]
3670 0.0	#u[1171]
3671 0.0	#u[1172]
3672 0.0	#u[1173]
3673 0.0	#u[1174]
3674 0.0	#u[1175]
3675 0.0	#u[1176]
3676 0.0	#u[1177]
3677 0.0	#u[1178]
3678 0.0	#u[1179]
3679 0.0	#u[1180]
3680 0.0	#u[1181]
3681 0.0	#u[1182]
3682 0.0	#u[1183]
3683 0.0	#u[1184]
3684 0.0	#u[1185]
3685 0.0	#u[1186]
3686 0.0	#u[1187]
3687 0.0	#u[1188]
3688 0.0	#u[1189]
3689 0.0	#u[1190]
3690 0.0	#u[1191]
3691 0.0	#u[1192]
3692 0.0	#u[1193]
3693 0.0	#u[1194]
3694 0.0	#u[1195]
3695 0.0	#u[1196]
3696 0.0	#u[1197]
3697 0.0	#u[1198]
3698 0.0	#u[1199]
3699 0.0	#u[1200]
3700 0.0	#u[1201]
3701 0.0	#u[1202]
3702 0.0	#u[1203]
3703 0.0	#u[1204]
3704 0.0	#u[1205]
3705 0.0	#u[1206]
3706 0.0	#u[1207]
3707 0.0	#u[1208]
3708 0.0	#u[1209]
3709 0.0	#u[1210]
3710 0.0	#u[1211]
3711 0.0	#u[1212]
3712 0.0	#u[1213]
3713 0.0	#u[1214]
3714 0.0	#u[1215]
3715 0.0	#u[1216]
3716 0.0	#u[1217]
3717 0.0	#u[1218]
3718 0.0	#u[1219]
3719 0.0	#u[1220]
3720 0.0	#u[1221]
3721 0.0	#u[1222]
3722 0.0	#u[1223]
3723 0.0	#u[1224]
3724 0.0	#u[1225]
3725 0.0	#u[1226]
3726 0.0	#u[1227]
3727 0.0	#u[1228]
3728 0.0	#u[1229]
3729 0.0	#u[1230]
3730 0.0	#u[1231]
3731 0.0	#u[1232]
3732 0.0	#u[1233]
3733 0.0	#u[1234]
3734 0.0	#u[1235]
3735 0.0	#u[1236]
3736 0.0	#u[1237]
3737 0.0	#u[1238]
3738 0.0	#u[1239]
3739 0.0	#u[1240]
3740 0.0	#u[1241]
3741 0.0	#u[1242]
3742 0.0	#u[1243]
3743 0.0	#u[1244]
3744 0.0	#u[1245]
3745 0.0	#u[1246]
3746 0.0	#u[1247]
3747 0.0	#u[1248]
3748 0.0	#u[1249]
3749 0.0	#u[1250]
3750 0.0	#u[1251]
3751 0.0	#u[1252]
3752 0.0	#u[1253]
3753 0.0	#u[1254]
3754 0.0	#u[1255]
3755 0.0	#u[1256]
3756 0.0	#u[1257]
3757 0.0	#u[1258]
3758 0.0	#u[1259]
3759 0.0	#u[1260]
3760 0.0	#u[1261]
3761 0.0	#u[1262]
3762 0.0	#u[1263]
3763 0.0	#u[1264]
3764 0.0	#u[1265]
3765 0.0	#u[1266]
3766 0.0	#u[1267]
3767 0.0	#u[1268]
3768 0.0	#u[1269]
3769 0.0	#u[1270]
3770 0.0	#u[1271]
3771 0.0	#u[1272]
3772 0.0	#u[1273]
3773 0.0	#u[1274]
3774 0.0	#u[1275]
3775 0.0	#u[1276]
3776 0.0	#u[1277]
3777 0.0	#u[1278]
3778 0.0	#u[1279]
3779 0.0	#u[1280]
3780 0.0	#u[1281]
3781 0.0	#u[1282]
3782 0.0	#u[1283]
3783 0.0	#u[1284]
3784 0.0	#u[1285]
3785 0.0	#u[1286]
3786 0.0	#u[1287]
3787 0.0	#u[1288]
3788 0.0	#u[1289]
3789 0.0	#u[1290]
3790 0.0	#u[1291]
3791 0.0	#u[1292]
3792 0.0	#u[1293]
3793 0.0	#u[1294]
3794 0.0	#u[1295]
3795 0.0	#u[1296]
3796 0.0	#u[1297]
3797 0.0	#u[1298]
3798 0.0	#u[1299]
3799 0.0	#u[1300]
3800 0.0	#u[1301]
3801 0.0	#u[1302]
3802 0.0	#u[1303]
3803 0.0	#u[1304]
3804 0.0	#u[1305]
3805 0.0	#u[1306]
3806 0.0	#u[1307]
3807 0.0	#u[1308]
3808 0.0	#u[1309]
3809 0.0	#u[1310]
3810 0.0	#u[1311]
3811 0.0	#u[1312]
3812 0.0	#u[1313]
3813 0.0	#u[1314]
3814 0.0	#u[1315]
3815 0.0	#u[1316]
3816 0.0	#u[1317]
3817 0.0	#u[1318]
3818 0.0	#u[1319]
3819 0.0	#u[1320]
3820 0.0	#u[1321]
3821 0.0	#u[1322]
3822 0.0	#u[1323]
3823 0.0	#u[1324]
3824 0.0	#u[1325]
3825 0.0	#u[1326]
3826 0.0	#u[1327]
3827 0.0	#u[1328]
3828 0.0	#u[1329]
3829 0.0	#u[1330]
3830 0.0	#u[1331]
3831 0.0	#u[1332]
3832 0.0	#u[1333]
3833 0.0	#u[1334]
3834 0.0	#u[1335]
3835 0.0	#u[1336]
3836 0.0	#u[1337]
3837 0.0	#u[1338]
3838 0.0	#u[1339]
3839 0.0	#u[1340]
3840 0.0	#u[1341]
3841 0.0	#u[1342]
3842 0.0	#u[1343]
3843 0.0	#u[1344]
3844 0.0	#u[1345]
3845 0.0	#u[1346]
3846 0.0	#u[1347]
3847 0.0	#u[1348]
3848 0.0	#u[1349]
3849 0.0	#u[1350]
3850 0.0	#u[1351]
3851 0.0	#u[1352]
3852 0.0	#u[1353]
3853 0.0	#u[1354]
3854 0.0	#u[1355]
3855 0.0	#u[1356]
3856 0.0	#u[1357]
3857 0.0	#u[1358]
3858 0.0	#u[1359]
3859 0.0	#u[1360]
3860 0.0	#u[1361]
3861 0.0	#u[1362]
3862 0.0	#u[1363]
3863 0.0	#u[1364]
3864 0.0	#u[1365]
3865 0.0	#u[1366]
3866 0.0	#u[1367]
3867 0.0	#u[1368]
3868 0.0	#u[1369]
3869 0.0	#u[1370]
3870 0.0	#u[1371]
3871 0.0	#u[1372]
3872 0.0	#u[1373]
3873 0.0	#u[1374]
3874 0.0	#u[1375]
3875 0.0	#u[1376]
3876 0.0	#u[1377]
3877 0.0	#u[1378]
3878 0.0	#u[1379]
3879 0.0	#u[1380]
3880 0.0	#u[1381]
3881 0.0	#u[1382]
3882 0.0	#u[1383]
3883 0.0	#u[1384]
3884 0.0	#u[1385]
3885 0.0	#u[1386]
3886 0.0	#u[1387]
3887 0.0	#u[1388]
3888 0.0	#u[1389]
3889 0.0	#u[1390]
3890 0.0	#u[1391]
3891 0.0	#u[1392]
3892 0.0	#u[1393]
3893 0.0	#u[1394]
3894 0.0	#u[1395]
3895 0.0	#u[1396]
3896 0.0	#u[1397]
3897 0.0	#u[1398]
3898 0.0	#u[1399]
3899 0.0	#u[1400]
3900 0.0	#u[1401]
3901 0.0	#u[1402]
3902 0.0	#u[1403]
3903 0.0	#u[1404]
3904 0.0	#u[1405]
3905 0.0	#u[1406]
3906 0.0	#u[1407]
3907 0.0	#u[1408]
3908 0.0	#u[1409]
3909 0.0	#u[1410]
3910 0.0	#u[1411]
3911 0.0	#u[1412]
3912 0.0	#u[1413]
3913 0.0	#u[1414]
3914 0.0	#u[1415]
3915 0.0	#u[1416]
3916 0.0	#u[1417]
3917 0.0	#u[1418]
3918 0.0	#u[1419]
3919 0.0	#u[1420]
3920 0.0	#u[1421]
3921 0.0	#u[1422]
3922 0.0	#u[1423]
3923 0.0	#u[1424]
3924 0.0	#u[1425]
3925 0.0	#u[1426]
3926 0.0	#u[1427]
3927 0.0	#u[1428]
3928 0.0	#u[1429]
3929 0.0	#u[1430]
3930 0.0	#u[1431]
3931 0.0	#u[1432]
3932 0.0	#u[1433]
3933 0.0	#u[1434]
3934 0.0	#u[1435]
3935 0.0	#u[1436]
3936 0.0	#u[1437]
3937 0.0	#u[1438]
3938 0.0	#u[1439]
3939 0.0	#u[1440]
3940 0.0	#u[1441]
3941 0.0	#u[1442]
3942 0.0	#u[1443]
3943 0.0	#u[1444]
3944 0.0	#u[1445]
3945 0.0	#u[1446]
3946 0.0	#u[1447]
3947 0.0	#u[1448]
3948 0.0	#u[1449]
3949 0.0	#u[1450]
3950 0.0	#u[1451]
3951 0.0	#u[1452]
3952 0.0	#u[1453]
3953 0.0	#u[1454]
3954 0.0	#u[1455]
3955 0.0	#u[1456]
3956 0.0	#u[1457]
3957 0.0	#u[1458]
3958 0.0	#u[1459]
3959 0.0	#u[1460]
3960 0.0	#u[1461]
3961 0.0	#u[1462]
3962 0.0	#u[1463]
3963 0.0	#u[1464]
3964 0.0	#u[1465]
3965 0.0	#u[1466]
3966 0.0	#u[1467]
3967 0.0	#u[1468]
3968 0.0	#u[1469]
3969 0.0	#u[1470]
3970 0.0	#u[1471]
3971 0.0	#u[1472]
3972 0.0	#u[1473]
3973 0.0	#u[1474]
3974 0.0	#u[1475]
3975 0.0	#u[1476]
3976 0.0	#u[1477]
3977 0.0	#u[1478]
3978 0.0	#u[1479]
3979 0.0	#u[1480]
3980 0.0	#u[1481]
3981 0.0	#u[1482]
3982 0.0	#u[1483]
3983 0.0	#u[1484]
3984 0.0	#u[1485]
3985 0.0	#u[1486]
3986 0.0	#u[1487]
3987 0.0	#u[1488]
3988 0.0	#u[1489]
3989 0.0	#u[1490]
3990 0.0	#u[1491]
3991 0.0	#u[1492]
3992 0.0	#u[1493]
3993 0.0	#u[1494]
3994 0.0	#u[1495]
3995 0.0	#u[1496]
3996 0.0	#u[1497]
3997 0.0	#u[1498]
3998 0.0	#u[1499]
3999 0.0	#u[1500]
4000 0.0	#u[1501]
4001 0.0	#u[1502]
4002 0.0	#u[1503]
4003 0.0	#u[1504]
4004 0.0	#u[1505]
4005 0.0	#u[1506]
4006 0.0	#u[1507]
4007 0.0	#u[1508]
4008 0.0	#u[1509]
4009 0.0	#u[1510]
4010 0.0	#u[1511]
4011 0.0	#u[1512]
4012 0.0	#u[1513]
4013 0.0	#u[1514]
4014 0.0	#u[1515]
4015 0.0	#u[1516]
4016 0.0	#u[1517]
4017 0.0	#u[1518]
4018 0.0	#u[1519]
4019 0.0	#u[1520]
4020 0.0	#u[1521]
4021 0.0	#u[1522]
4022 0.0	#u[1523]
4023 0.0	#u[1524]
4024 0.0	#u[1525]
4025 0.0	#u[1526]
4026 0.0	#u[1527]
4027 0.0	#u[1528]
4028 0.0	#u[1529]
4029 0.0	#u[1530]
4030 0.0	#u[1531]
4031 0.0	#u[1532]
4032 0.0	#u[1533]
4033 0.0	#u[1534]
4034 0.0	#u[1535]
4035 0.0	#u[1536]
4036 0.0	#u[1537]
4037 0.0	#u[1538]
4038 0.0	#u[1539]
4039 0.0	#u[1540]
4040 0.0	#u[1541]
4041 0.0	#u[1542]
4042 0.0	#u[1543]
4043 0.0	#u[1544]
4044 0.0	#u[1545]
4045 0.0	#u[1546]
4046 0.0	#u[1547]
4047 0.0	#u[1548]
4048 0.0	#u[1549]
4049 0.0	#u[1550]
4050 0.0	#u[1551]
4051 0.0	#u[1552]
4052 0.0	#u[1553]
4053 0.0	#u[1554]
4054 0.0	#u[1555]
4055 0.0	#u[1556]
4056 0.0	#u[1557]
4057 0.0	#u[1558]
4058 0.0	#u[1559]
4059 0.0	#u[1560]
4060 0.0	#u[1561]
4061 0.0	#u[1562]
4062 0.0	#u[1563]
4063 0.0	#u[1564]
4064 0.0	#u[1565]
4065 0.0	#u[1566]
4066 0.0	#u[1567]
4067 0.0	#u[1568]
4068 0.0	#u[1569]
4069 0.0	#u[1570]
4070 0.0	#u[1571]
4071 0.0	#u[1572]
4072 0.0	#u[1573]
4073 0.0	#u[1574]
4074 0.0	#u[1575]
4075 0.0	#u[1576]
4076 0.0	#u[1577]
4077 0.0	#u[1578]
4078 0.0	#u[1579]
4079 0.0	#u[1580]
4080 0.0	#u[1581]
4081 0.0	#u[1582]
4082 0.0	#u[1583]
4083 0.0	#u[1584]
4084 0.0	#u[1585]
4085 0.0	#u[1586]
4086 0.0	#u[1587]
4087 0.0	#u[1588]
4088 0.0	#u[1589]
4089 0.0	#u[1590]
4090 0.0	#u[1591]
4091 0.0	#u[1592]
4092 0.0	#u[1593]
4093 0.0	#u[1594]
4094 0.0	#u[1595]
4095 0.0	#u[1596]
4096 0.0	#u[1597]
4097 0.0	#u[1598]
4098 0.0	#u[1599]
4099 0.0	#u[1600]
4100 0.0	#u[1601]
4101 0.0	#u[1602]
4102 0.0	#u[1603]
4103 0.0	#u[1604]
4104 0.0	#u[1605]
4105 0.0	#u[1606]
4106 0.0	#u[1607]
4107 0.0	#u[1608]
4108 0.0	#u[1609]
4109 0.0	#u[1610]
4110 0.0	#u[1611]
4111 0.0	#u[1612]
4112 0.0	#u[1613]
4113 0.0	#u[1614]
4114 0.0	#u[1615]
4115 0.0	#u[1616]
4116 0.0	#u[1617]
4117 0.0	#u[1618]
4118 0.0	#u[1619]
4119 0.0	#u[1620]
4120 0.0	#u[1621]
4121 0.0	#u[1622]
4122 0.0	#u[1623]
4123 0.0	#u[1624]
4124 0.0	#u[1625]
4125 0.0	#u[1626]
4126 0.0	#u[1627]
4127 0.0	#u[1628]
4128 0.0	#u[1629]
4129 0.0	#u[1630]
4130 0.0	#u[1631]
4131 0.0	#u[1632]
4132 0.0	#u[1633]
4133 0.0	#u[1634]
4134 0.0	#u[1635]
4135 0.0	#u[1636]
4136 0.0	#u[1637]
4137 0.0	#u[1638]
4138 0.0	#u[1639]
4139 0.0	#u[1640]
4140 0.0	#u[1641]
4141 0.0	#u[1642]
4142 0.0	#u[1643]
4143 0.0	#u[1644]
4144 0.0	#u[1645]
4145 0.0	#u[1646]
4146 0.0	#u[1647]
4147 0.0	#u[1648]
4148 0.0	#u[1649]
4149 0.0	#u[1650]
4150 0.0	#u[1651]
4151 0.0	#u[1652]
4152 0.0	#u[1653]
4153 0.0	#u[1654]
4154 0.0	#u[1655]
4155 0.0	#u[1656]
4156 0.0	#u[1657]
4157 0.0	#u[1658]
4158 0.0	#u[1659]
4159 0.0	#u[1660]
4160 0.0	#u[1661]
4161 0.0	#u[1662]
4162 0.0	#u[1663]
4163 0.0	#u[1664]
4164 0.0	#u[1665]
4165 0.0	#u[1666]
4166 0.0	#u[1667]
4167 0.0	#u[1668]
4168 0.0	#u[1669]
4169 0.0	#u[1670]
4170 0.0	#u[1671]
4171 0.0	#u[1672]
4172 0.0	#u[1673]
4173 0.0	#u[1674]
4174 0.0	#u[1675]
4175 0.0	#u[1676]
4176 0.0	#u[1677]
4177 0.0	#u[1678]
4178 0.0	#u[1679]
4179 0.0	#u[1680]
4180 0.0	#u[1681]
4181 0.0	#u[1682]
4182 0.0	#u[1683]
4183 0.0	#u[1684]
4184 0.0	#u[1685]
4185 0.0	#u[1686]
4186 0.0	#u[1687]
4187 0.0	#u[1688]
4188 0.0	#u[1689]
4189 0.0	#u[1690]
4190 0.0	#u[1691]
4191 0.0	#u[1692]
4192 0.0	#u[1693]
4193 0.0	#u[1694]
4194 0.0	#u[1695]
4195 0.0	#u[1696]
4196 0.0	#u[1697]
4197 0.0	#u[1698]
4198 0.0	#u[1699]
4199 0.0	#u[1700]
4200 0.0	#u[1701]
4201 0.0	#u[1702]
4202 0.0	#u[1703]
4203 0.0	#u[1704]
4204 0.0	#u[1705]
4205 0.0	#u[1706]
4206 0.0	#u[1707]
4207 0.0	#u[1708]
4208 0.0	#u[1709]
4209 0.0	#u[1710]
4210 0.0	#u[1711]
4211 0.0	#u[1712]
4212 0.0	#u[1713]
4213 0.0	#u[1714]
4214 0.0	#u[1715]
4215 0.0	#u[1716]
4216 0.0	#u[1717]
4217 0.0	#u[1718]
4218 0.0	#u[1719]
4219 0.0	#u[1720]
4220 0.0	#u[1721]
4221 0.0	#u[1722]
4222 0.0	#u[1723]
4223 0.0	#u[1724]
4224 0.0	#u[1725]
4225 0.0	#u[1726]
4226 0.0	#u[1727]
4227 0.0	#u[1728]
4228 0.0	#u[1729]
4229 0.0	#u[1730]
4230 0.0	#u[1731]
4231 0.0	#u[1732]
4232 0.0	#u[1733]
4233 0.0	#u[1734]
4234 0.0	#u[1735]
4235 0.0	#u[1736]
4236 0.0	#u[1737]
4237 0.0	#u[1738]
4238 0.0	#u[1739]
4239 0.0	#u[1740]
4240 0.0	#u[1741]
4241 0.0	#u[1742]
4242 0.0	#u[1743]
4243 0.0	#u[1744]
4244 0.0	#u[1745]
4245 0.0	#u[1746]
4246 0.0	#u[1747]
4247 0.0	#u[1748]
4248 0.0	#u[1749]
4249 0.0	#u[1750]
4250 0.0	#u[1751]
4251 0.0	#u[1752]
4252 0.0	#u[1753]
4253 0.0	#u[1754]
4254 0.0	#u[1755]
4255 0.0	#u[1756]
4256 0.0	#u[1757]
4257 0.0	#u[1758]
4258 0.0	#u[1759]
4259 0.0	#u[1760]
4260 0.0	#u[1761]
4261 0.0	#u[1762]
4262 0.0	#u[1763]
4263 0.0	#u[1764]
4264 0.0	#u[1765]
4265 0.0	#u[1766]
4266 0.0	#u[1767]
4267 0.0	#u[1768]
4268 0.0	#u[1769]
4269 0.0	#u[1770]
4270 0.0	#u[1771]
4271 0.0	#u[1772]
4272 0.0	#u[1773]
4273 0.0	#u[1774]
4274 0.0	#u[1775]
4275 0.0	#u[1776]
4276 0.0	#u[1777]
4277 0.0	#u[1778]
4278 0.0	#u[1779]
4279 0.0	#u[1780]
4280 0.0	#u[1781]
4281 0.0	#u[1782]
4282 0.0	#u[1783]
4283 0.0	#u[1784]
4284 0.0	#u[1785]
4285 0.0	#u[1786]
4286 0.0	#u[1787]
4287 0.0	#u[1788]
4288 0.0	#u[1789]
4289 0.0	#u[1790]
4290 0.0	#u[1791]
4291 0.0	#u[1792]
4292 0.0	#u[1793]
4293 0.0	#u[1794]
4294 0.0	#u[1795]
4295 0.0	#u[1796]
4296 0.0	#u[1797]
4297 0.0	#u[1798]
4298 0.0	#u[1799]
4299 0.0	#u[1800]
4300 0.0	#u[1801]
4301 0.0	#u[1802]
4302 0.0	#u[1803]
4303 0.0	#u[1804]
4304 0.0	#u[1805]
4305 0.0	#u[1806]
4306 0.0	#u[1807]
4307 0.0	#u[1808]
4308 0.0	#u[1809]
4309 0.0	#u[1810]
4310 0.0	#u[1811]
4311 0.0	#u[1812]
4312 0.0	#u[1813]
4313 0.0	#u[1814]
4314 0.0	#u[1815]
4315 0.0	#u[1816]
4316 0.0	#u[1817]
4317 0.0	#u[1818]
4318 0.0	#u[1819]
4319 0.0	#u[1820]
4320 0.0	#u[1821]
4321 0.0	#u[1822]
4322 0.0	#u[1823]
4323 0.0	#u[1824]
4324 0.0	#u[1825]
4325 0.0	#u[1826]
4326 0.0	#u[1827]
4327 0.0	#u[1828]
4328 0.0	#u[1829]
4329 0.0	#u[1830]
4330 0.0	#u[1831]
4331 0.0	#u[1832]
4332 0.0	#u[1833]
4333 0.0	#u[1834]
4334 0.0	#u[1835]
4335 0.0	#u[1836]
4336 0.0	#u[1837]
4337 0.0	#u[1838]
4338 0.0	#u[1839]
4339 0.0	#u[1840]
4340 0.0	#u[1841]
4341 0.0	#u[1842]
4342 0.0	#u[1843]
4343 0.0	#u[1844]
4344 0.0	#u[1845]
4345 0.0	#u[1846]
4346 0.0	#u[1847]
4347 0.0	#u[1848]
4348 0.0	#u[1849]
4349 0.0	#u[1850]
4350 0.0	#u[1851]
4351 0.0	#u[1852]
4352 0.0	#u[1853]
4353 0.0	#u[1854]
4354 0.0	#u[1855]
4355 0.0	#u[1856]
4356 0.0	#u[1857]
4357 0.0	#u[1858]
4358 0.0	#u[1859]
4359 0.0	#u[1860]
4360 0.0	#u[1861]
4361 0.0	#u[1862]
4362 0.0	#u[1863]
4363 0.0	#u[1864]
4364 0.0	#u[1865]
4365 0.0	#u[1866]
4366 0.0	#u[1867]
4367 0.0	#u[1868]
4368 0.0	#u[1869]
4369 0.0	#u[1870]
4370 0.0	#u[1871]
4371 0.0	#u[1872]
4372 0.0	#u[1873]
4373 0.0	#u[1874]
4374 0.0	#u[1875]
4375 0.0	#u[1876]
4376 0.0	#u[1877]
4377 0.0	#u[1878]
4378 0.0	#u[1879]
4379 0.0	#u[1880]
4380 0.0	#u[1881]
4381 0.0	#u[1882]
4382 0.0	#u[1883]
4383 0.0	#u[1884]
4384 0.0	#u[1885]
4385 0.0	#u[1886]
4386 0.0	#u[1887]
4387 0.0	#u[1888]
4388 0.0	#u[1889]
4389 0.0	#u[1890]
4390 0.0	#u[1891]
4391 0.0	#u[1892]
4392 0.0	#u[1893]
4393 0.0	#u[1894]
4394 0.0	#u[1895]
4395 0.0	#u[1896]
4396 0.0	#u[1897]
4397 0.0	#u[1898]
4398 0.0	#u[1899]
4399 0.0	#u[1900]
4400 0.0	#u[1901]
4401 0.0	#u[1902]
4402 0.0	#u[1903]
4403 0.0	#u[1904]
4404 0.0	#u[1905]
4405 0.0	#u[1906]
4406 0.0	#u[1907]
4407 0.0	#u[1908]
4408 0.0	#u[1909]
4409 0.0	#u[1910]
4410 0.0	#u[1911]
4411 0.0	#u[1912]
4412 0.0	#u[1913]
4413 0.0	#u[1914]
4414 0.0	#u[1915]
4415 0.0	#u[1916]
4416 0.0	#u[1917]
4417 0.0	#u[1918]
4418 0.0	#u[1919]
4419 0.0	#u[1920]
4420 0.0	#u[1921]
4421 0.0	#u[1922]
4422 0.0	#u[1923]
4423 0.0	#u[1924]
4424 0.0	#u[1925]
4425 0.0	#u[1926]
4426 0.0	#u[1927]
4427 0.0	#u[1928]
4428 0.0	#u[1929]
4429 0.0	#u[1930]
4430 0.0	#u[1931]
4431 0.0	#u[1932]
4432 0.0	#u[1933]
4433 0.0	#u[1934]
4434 0.0	#u[1935]
4435 0.0	#u[1936]
4436 0.0	#u[1937]
4437 0.0	#u[1938]
4438 0.0	#u[1939]
4439 0.0	#u[1940]
4440 0.0	#u[1941]
4441 0.0	#u[1942]
4442 0.0	#u[1943]
4443 0.0	#u[1944]
4444 0.0	#u[1945]
4445 0.0	#u[1946]
4446 0.0	#u[1947]
4447 0.0	#u[1948]
4448 0.0	#u[1949]
4449 0.0	#u[1950]
4450 0.0	#u[1951]
4451 0.0	#u[1952]
4452 0.0	#u[1953]
4453 0.0	#u[1954]
4454 0.0	#u[1955]
4455 0.0	#u[1956]
4456 0.0	#u[1957]
4457 0.0	#u[1958]
4458 0.0	#u[1959]
4459 0.0	#u[1960]
4460 0.0	#u[1961]
4461 0.0	#u[1962]
4462 0.0	#u[1963]
4463 0.0	#u[1964]
4464 0.0	#u[1965]
4465 0.0	#u[1966]
4466 0.0	#u[1967]
4467 0.0	#u[1968]
4468 0.0	#u[1969]
4469 0.0	#u[1970]
4470 0.0	#u[1971]
4471 0.0	#u[1972]
4472 0.0	#u[1973]
4473 0.0	#u[1974]
4474 0.0	#u[1975]
4475 0.0	#u[1976]
4476 0.0	#u[1977]
4477 0.0	#u[1978]
4478 0.0	#u[1979]
4479 0.0	#u[1980]
4480 0.0	#u[1981]
4481 0.0	#u[1982]
4482 0.0	#u[1983]
4483 0.0	#u[1984]
4484 0.0	#u[1985]
4485 0.0	#u[1986]
4486 0.0	#u[1987]
4487 0.0	#u[1988]
4488 0.0	#u[1989]
4489 0.0	#u[1990]
4490 0.0	#u[1991]
4491 0.0	#u[1992]
4492 0.0	#u[1993]
4493 0.0	#u[1994]
4494 0.0	#u[1995]
4495 0.0	#u[1996]
4496 0.0	#u[1997]
4497 0.0	#u[1998]
4498 0.0	#u[1999]
4499 0.0	#u[2000]
4500 0.0	#u[2001]
4501 0.0	#u[2002]
4502 0.0	#u[2003]
4503 0.0	#u[2004]
4504 0.0	#u[2005]
4505 0.0	#u[2006]
4506 0.0	#u[2007]
4507 0.0	#u[2008]
4508 0.0	#u[2009]
4509 0.0	#u[2010]
4510 0.0	#u[2011]
4511 0.0	#u[2012]
4512 0.0	#u[2013]
4513 0.0	#u[2014]
4514 0.0	#u[2015]
4515 0.0	#u[2016]
4516 0.0	#u[2017]
4517 0.0	#u[2018]
4518 0.0	#u[2019]
4519 0.0	#u[2020]
4520 0.0	#u[2021]
4521 0.0	#u[2022]
4522 0.0	#u[2023]
4523 0.0	#u[2024]
4524 0.0	#u[2025]
4525 0.0	#u[2026]
4526 0.0	#u[2027]
4527 0.0	#u[2028]
4528 0.0	#u[2029]
4529 0.0	#u[2030]
4530 0.0	#u[2031]
4531 0.0	#u[2032]
4532 0.0	#u[2033]
4533 0.0	#u[2034]
4534 0.0	#u[2035]
4535 0.0	#u[2036]
4536 0.0	#u[2037]
4537 0.0	#u[2038]
4538 0.0	#u[2039]
4539 0.0	#u[2040]
4540 0.0	#u[2041]
4541 0.0	#u[2042]
4542 0.0	#u[2043]
4543 0.0	#u[2044]
4544 0.0	#u[2045]
4545 0.0	#u[2046]
4546 0.0	#u[2047]
4547 0.0	#u[2048]
4548 0.0	#u[2049]
4549 0.0	#u[2050]
4550 0.0	#u[2051]
4551 0.0	#u[2052]
4552 0.0	#u[2053]
4553 0.0	#u[2054]
4554 0.0	#u[2055]
4555 0.0	#u[2056]
4556 0.0	#u[2057]
4557 0.0	#u[2058]
4558 0.0	#u[2059]
4559 0.0	#u[2060]
4560 0.0	#u[2061]
4561 0.0	#u[2062]
4562 0.0	#u[2063]
4563 0.0	#u[2064]
4564 0.0	#u[2065]
4565 0.0	#u[2066]
4566 0.0	#u[2067]
4567 0.0	#u[2068]
4568 0.0	#u[2069]
4569 0.0	#u[2070]
4570 0.0	#u[2071]
4571 0.0	#u[2072]
4572 0.0	#u[2073]
4573 0.0	#u[2074]
4574 0.0	#u[2075]
4575 0.0	#u[2076]
4576 0.0	#u[2077]
4577 0.0	#u[2078]
4578 0.0	#u[2079]
4579 0.0	#u[2080]
4580 0.0	#u[2081]
4581 0.0	#u[2082]
4582 0.0	#u[2083]
4583 0.0	#u[2084]
4584 0.0	#u[2085]
4585 0.0	#u[2086]
4586 0.0	#u[2087]
4587 0.0	#u[2088]
4588 0.0	#u[2089]
4589 0.0	#u[2090]
4590 0.0	#u[2091]
4591 0.0	#u[2092]
4592 0.0	#u[2093]
4593 0.0	#u[2094]
4594 0.0	#u[2095]
4595 0.0	#u[2096]
4596 0.0	#u[2097]
4597 0.0	#u[2098]
4598 0.0	#u[2099]
4599 0.0	#u[2100]
4600 0.0	#u[2101]
4601 0.0	#u[2102]
4602 0.0	#u[2103]
4603 0.0	#u[2104]
4604 0.0	#u[2105]
4605 0.0	#u[2106]
4606 0.0	#u[2107]
4607 0.0	#u[2108]
4608 0.0	#u[2109]
4609 0.0	#u[2110]
4610 0.0	#u[2111]
4611 0.0	#u[2112]
4612 0.0	#u[2113]
4613 0.0	#u[2114]
4614 0.0	#u[2115]
4615 0.0	#u[2116]
4616 0.0	#u[2117]
4617 0.0	#u[2118]
4618 0.0	#u[2119]
4619 0.0	#u[2120]
4620 0.0	#u[2121]
4621 0.0	#u[2122]
4622 0.0	#u[2123]
4623 0.0	#u[2124]
4624 0.0	#u[2125]
4625 0.0	#u[2126]
4626 0.0	#u[2127]
4627 0.0	#u[2128]
4628 0.0	#u[2129]
4629 0.0	#u[2130]
4630 0.0	#u[2131]
4631 0.0	#u[2132]
4632 0.0	#u[2133]
4633 0.0	#u[2134]
4634 0.0	#u[2135]
4635 0.0	#u[2136]
4636 0.0	#u[2137]
4637 0.0	#u[2138]
4638 0.0	#u[2139]
4639 0.0	#u[2140]
4640 0.0	#u[2141]
4641 0.0	#u[2142]
4642 0.0	#u[2143]
4643 0.0	#u[2144]
4644 0.0	#u[2145]
4645 0.0	#u[2146]
4646 0.0	#u[2147]
4647 0.0	#u[2148]
4648 0.0	#u[2149]
4649 0.0	#u[2150]
4650 0.0	#u[2151]
4651 0.0	#u[2152]
4652 0.0	#u[2153]
4653 0.0	#u[2154]
4654 0.0	#u[2155]
4655 0.0	#u[2156]
4656 0.0	#u[2157]
4657 0.0	#u[2158]
4658 0.0	#u[2159]
4659 0.0	#u[2160]
4660 0.0	#u[2161]
4661 0.0	#u[2162]
4662 0.0	#u[2163]
4663 0.0	#u[2164]
4664 0.0	#u[2165]
4665 0.0	#u[2166]
4666 0.0	#u[2167]
4667 0.0	#u[2168]
4668 0.0	#u[2169]
4669 0.0	#u[2170]
4670 0.0	#u[2171]
4671 0.0	#u[2172]
4672 0.0	#u[2173]
4673 0.0	#u[2174]
4674 0.0	#u[2175]
4675 0.0	#u[2176]
4676 0.0	#u[2177]
4677 0.0	#u[2178]
4678 0.0	#u[2179]
4679 0.0	#u[2180]
4680 0.0	#u[2181]
4681 0.0	#u[2182]
4682 0.0	#u[2183]
4683 0.0	#u[2184]
4684 0.0	#u[2185]
4685 0.0	#u[2186]
4686 0.0	#u[2187]
4687 0.0	#u[2188]
4688 0.0	#u[2189]
4689 0.0	#u[2190]
4690 0.0	#u[2191]
4691 0.0	#u[2192]
4692 0.0	#u[2193]
4693 0.0	#u[2194]
4694 0.0	#u[2195]
4695 0.0	#u[2196]
4696 0.0	#u[2197]
4697 0.0	#u[2198]
4698 0.0	#u[2199]
4699 0.0	#u[2200]
4700 0.0	#u[2201]
4701 0.0	#u[2202]
4702 0.0	#u[2203]
4703 0.0	#u[2204]
4704 0.0	#u[2205]
4705 0.0	#u[2206]
4706 0.0	#u[2207]
4707 0.0	#u[2208]
4708 0.0	#u[2209]
4709 0.0	#u[2210]
4710 0.0	#u[2211]
4711 0.0	#u[2212]
4712 0.0	#u[2213]
4713 0.0	#u[2214]
4714 0.0	#u[2215]
4715 0.0	#u[2216]
4716 0.0	#u[2217]
4717 0.0	#u[2218]
4718 0.0	#u[2219]
4719 0.0	#u[2220]
4720 0.0	#u[2221]
4721 0.0	#u[2222]
4722 0.0	#u[2223]
4723 0.0	#u[2224]
4724 0.0	#u[2225]
4725 0.0	#u[2226]
4726 0.0	#u[2227]
4727 0.0	#u[2228]
4728 0.0	#u[2229]
4729 0.0	#u[2230]
4730 0.0	#u[2231]
4731 0.0	#u[2232]
4732 0.0	#u[2233]
4733 0.0	#u[2234]
4734 0.0	#u[2235]
4735 0.0	#u[2236]
4736 0.0	#u[2237]
4737 0.0	#u[2238]
4738 0.0	#u[2239]
4739 0.0	#u[2240]
4740 0.0	#u[2241]
4741 0.0	#u[2242]
4742 0.0	#u[2243]
4743 0.0	#u[2244]
4744 0.0	#u[2245]
4745 0.0	#u[2246]
4746 0.0	#u[2247]
4747 0.0	#u[2248]
4748 0.0	#u[2249]
4749 0.0	#u[2250]
4750 0.0	#u[2251]
4751 0.0	#u[2252]
4752 0.0	#u[2253]
4753 0.0	#u[2254]
4754 0.0	#u[2255]
4755 0.0	#u[2256]
4756 0.0	#u[2257]
4757 0.0	#u[2258]
4758 0.0	#u[2259]
4759 0.0	#u[2260]
4760 0.0	#u[2261]
4761 0.0	#u[2262]
4762 0.0	#u[2263]
4763 0.0	#u[2264]
4764 0.0	#u[2265]
4765 0.0	#u[2266]
4766 0.0	#u[2267]
4767 0.0	#u[2268]
4768 0.0	#u[2269]
4769 0.0	#u[2270]
4770 0.0	#u[2271]
4771 0.0	#u[2272]
4772 0.0	#u[2273]
4773 0.0	#u[2274]
4774 0.0	#u[2275]
4775 0.0	#u[2276]
4776 0.0	#u[2277]
4777 0.0	#u[2278]
4778 0.0	#u[2279]
4779 0.0	#u[2280]
4780 0.0	#u[2281]
4781 0.0	#u[2282]
4782 0.0	#u[2283]
4783 0.0	#u[2284]
4784 0.0	#u[2285]
4785 0.0	#u[2286]
4786 0.0	#u[2287]
4787 0.0	#u[2288]
4788 0.0	#u[2289]
4789 0.0	#u[2290]
4790 0.0	#u[2291]
4791 0.0	#u[2292]
4792 0.0	#u[2293]
4793 0.0	#u[2294]
4794 0.0	#u[2295]
4795 0.0	#u[2296]
4796 0.0	#u[2297]
4797 0.0	#u[2298]
4798 0.0	#u[2299]
4799 0.0	#u[2300]
4800 0.0	#u[2301]
4801 0.0	#u[2302]
4802 0.0	#u[2303]
4803 0.0	#u[2304]
4804 0.0	#u[2305]
4805 0.0	#u[2306]
4806 0.0	#u[2307]
4807 0.0	#u[2308]
4808 0.0	#u[2309]
4809 0.0	#u[2310]
4810 0.0	#u[2311]
4811 0.0	#u[2312]
4812 0.0	#u[2313]
4813 0.0	#u[2314]
4814 0.0	#u[2315]
4815 0.0	#u[2316]
4816 0.0	#u[2317]
4817 0.0	#u[2318]
4818 0.0	#u[2319]
4819 0.0	#u[2320]
4820 0.0	#u[2321]
4821 0.0	#u[2322]
4822 0.0	#u[2323]
4823 0.0	#u[2324]
4824 0.0	#u[2325]
4825 0.0	#u[2326]
4826 0.0	#u[2327]
4827 0.0	#u[2328]
4828 0.0	#u[2329]
4829 0.0	#u[2330]
4830 0.0	#u[2331]
4831 0.0	#u[2332]
4832 0.0	#u[2333]
4833 0.0	#u[2334]
4834 0.0	#u[2335]
4835 0.0	#u[2336]
4836 0.0	#u[2337]
4837 0.0	#u[2338]
4838 0.0	#u[2339]
4839 0.0	#u[2340]
4840 0.0	#u[2341]
4841 0.0	#u[2342]
4842 0.0	#u[2343]
4843 0.0	#u[2344]
4844 0.0	#u[2345]
4845 0.0	#u[2346]
4846 0.0	#u[2347]
4847 0.0	#u[2348]
4848 0.0	#u[2349]
4849 0.0	#u[2350]
4850 0.0	#u[2351]
4851 0.0	#u[2352]
4852 0.0	#u[2353]
4853 0.0	#u[2354]
4854 0.0	#u[2355]
4855 0.0	#u[2356]
4856 0.0	#u[2357]
4857 0.0	#u[2358]
4858 0.0	#u[2359]
4859 0.0	#u[2360]
4860 0.0	#u[2361]
4861 0.0	#u[2362]
4862 0.0	#u[2363]
4863 0.0	#u[2364]
4864 0.0	#u[2365]
4865 0.0	#u[2366]
4866 0.0	#u[2367]
4867 0.0	#u[2368]
4868 0.0	#u[2369]
4869 0.0	#u[2370]
4870 0.0	#u[2371]
4871 0.0	#u[2372]
4872 0.0	#u[2373]
4873 0.0	#u[2374]
4874 0.0	#u[2375]
4875 0.0	#u[2376]
4876 0.0	#u[2377]
4877 0.0	#u[2378]
4878 0.0	#u[2379]
4879 0.0	#u[2380]
4880 0.0	#u[2381]
4881 0.0	#u[2382]
4882 0.0	#u[2383]
4883 0.0	#u[2384]
4884 0.0	#u[2385]
4885 0.0	#u[2386]
4886 0.0	#u[2387]
4887 0.0	#u[2388]
4888 0.0	#u[2389]
4889 0.0	#u[2390]
4890 0.0	#u[2391]
4891 0.0	#u[2392]
4892 0.0	#u[2393]
4893 0.0	#u[2394]
4894 0.0	#u[2395]
4895 0.0	#u[2396]
4896 0.0	#u[2397]
4897 0.0	#u[2398]
4898 0.0	#u[2399]
4899 0.0	#u[2400]
4900 0.0	#u[2401]
4901 0.0	#u[2402]
4902 0.0	#u[2403]
4903 0.0	#u[2404]
4904 0.0	#u[2405]
4905 0.0	#u[2406]
4906 0.0	#u[2407]
4907 0.0	#u[2408]
4908 0.0	#u[2409]
4909 0.0	#u[2410]
4910 0.0	#u[2411]
4911 0.0	#u[2412]
4912 0.0	#u[2413]
4913 0.0	#u[2414]
4914 0.0	#u[2415]
4915 0.0	#u[2416]
4916 0.0	#u[2417]
4917 0.0	#u[2418]
4918 0.0	#u[2419]
4919 0.0	#u[2420]
4920 0.0	#u[2421]
4921 0.0	#u[2422]
4922 0.0	#u[2423]
4923 0.0	#u[2424]
4924 0.0	#u[2425]
4925 0.0	#u[2426]
4926 0.0	#u[2427]
4927 0.0	#u[2428]
4928 0.0	#u[2429]
4929 0.0	#u[2430]
4930 0.0	#u[2431]
4931 0.0	#u[2432]
4932 0.0	#u[2433]
4933 0.0	#u[2434]
4934 0.0	#u[2435]
4935 0.0	#u[2436]
4936 0.0	#u[2437]
4937 0.0	#u[2438]
4938 0.0	#u[2439]
4939 0.0	#u[2440]
4940 0.0	#u[2441]
4941 0.0	#u[2442]
4942 0.0	#u[2443]
4943 0.0	#u[2444]
4944 0.0	#u[2445]
4945 0.0	#u[2446]
4946 0.0	#u[2447]
4947 0.0	#u[2448]
4948 0.0	#u[2449]
4949 0.0	#u[2450]
4950 0.0	#u[2451]
4951 0.0	#u[2452]
4952 0.0	#u[2453]
4953 0.0	#u[2454]
4954 0.0	#u[2455]
4955 0.0	#u[2456]
4956 0.0	#u[2457]
4957 0.0	#u[2458]
4958 0.0	#u[2459]
4959 0.0	#u[2460]
4960 0.0	#u[2461]
4961 0.0	#u[2462]
4962 0.0	#u[2463]
4963 0.0	#u[2464]
4964 0.0	#u[2465]
4965 0.0	#u[2466]
4966 0.0	#u[2467]
4967 0.0	#u[2468]
4968 0.0	#u[2469]
4969 0.0	#u[2470]
4970 0.0	#u[2471]
4971 0.0	#u[2472]
4972 0.0	#u[2473]
4973 0.0	#u[2474]
4974 0.0	#u[2475]
4975 0.0	#u[2476]
4976 0.0	#u[2477]
4977 0.0	#u[2478]
4978 0.0	#u[2479]
4979 0.0	#u[2480]
4980 0.0	#u[2481]
4981 0.0	#u[2482]
4982 0.0	#u[2483]
4983 0.0	#u[2484]
4984 0.0	#u[2485]
4985 0.0	#u[2486]
4986 0.0	#u[2487]
4987 0.0	#u[2488]
4988 0.0	#u[2489]
4989 0.0	#u[2490]
4990 0.0	#u[2491]
4991 0.0	#u[2492]
4992 0.0	#u[2493]
4993 0.0	#u[2494]
4994 0.0	#u[2495]
4995 0.0	#u[2496]
4996 0.0	#u[2497]
4997 0.0	#u[2498]
4998 0.0	#u[2499]
4999 0.0	#u[2500]
r	#2500 ranges (rhs's)
4 2500.25	#cons1[1]
4 0	#cons1[2]
4 0	#cons1[3]
4 0	#cons1[4]
4 0	#cons1[5]
4 0	#cons1[6]
4 0	#cons1[7]
4 0	#cons1[8]
4 0	#cons1[9]
4 0	#cons1[10]
4 0	#cons1[11]
4 0	#cons1[12]
4 0	#cons1[13]
4 0	#cons1[14]
4 0	#cons1[15]
4 0	#cons1[16]
4 0	#cons1[17]
4 0	#cons1[18]
4 0	#cons1[19]
4 0	#cons1[20]
4 0	#cons1[21]
4 0	#cons1[22]
4 0	#cons1[23]
4 0	#cons1[24]
4 0	#cons1[25]
4 0	#cons1[26]
4 0	#cons1[27]
4 0	#cons1[28]
4 0	#cons1[29]
4 0	#cons1[30]
4 0	#cons1[31]
4 0	#cons1[32]
4 0	#cons1[33]
4 0	#cons1[34]
4 0	#cons1[35]
4 0	#cons1[36]
4 0	#cons1[37]
4 0	#cons1[38]
4 0	#cons1[39]
4 0	#cons1[40]
4 0	#cons1[41]
4 0	#cons1[42]
4 0	#cons1[43]
4 0	#cons1[44]
4 0	#cons1[45]
4 0	#cons1[46]
4 0	#cons1[47]
4 0	#cons1[48]
4 0	#cons1[49]
4 0	#cons1[50]
4 0	#cons1[51]
4 0	#cons1[52]
4 0	#cons1[53]
4 0	#cons1[54]
4 0	#cons1[55]
4 0	#cons1[56]
4 0	#cons1[57]
4 0	#cons1[58]
4 0	#cons1[59]
4 0	#cons1[60]
4 0	#cons1[61]
4 0	#cons1[62]
4 0	#cons1[63]
4 0	#cons1[64]
4 0	#cons1[65]
4 0	#cons1[66]
4 0	#cons1[67]
4 0	#cons1[68]
4 0	#cons1[69]
4 0	#cons1[70]
4 0	#cons1[71]
4 0	#cons1[72]
4 0	#cons1[73]
4 0	#cons1[74]
4 0	#cons1[75]
4 0	#cons1[76]
4 0	#cons1[77]
4 0	#cons1[78]
4 0	#cons1[79]
4 0	#cons1[80]
4 0	#cons1[81]
4 0	#cons1[82]
4 0	#cons1[83]
4 0	#cons1[84]
4 0	#cons1[85]
4 0	#cons1[86]
4 0	#cons1[87]
4 0	#cons1[88]
4 0	#cons1[89]
4 0	#cons1[90]
4 0	#cons1[91]
4 0	#cons1[92]
4 0	#cons1[93]
4 0	#cons1[94]
4 0	#cons1[95]
4 0	#cons1[96]
4 0	#cons1[97]
4 0	#cons1[98]
4 0	#cons1[99]
4 0	#cons1[100]
4 0	#cons1[101]
4 0	#cons1[102]
4 0	#cons1[103]
4 0	#cons1[104]
4 0	#cons1[105]
4 0	#cons1[106]
4 0	#cons1[107]
4 0	#cons1[108]
4 0	#cons1[109]
4 0	#cons1[110]
4 0	#cons1[111]
4 0	#cons1[112]
4 0	#cons1[113]
4 0	#cons1[114]
4 0	#cons1[115]
4 0	#cons1[116]
4 0	#cons1[117]
4 0	#cons1[118]
4 0	#cons1[119]
4 0	#cons1[120]
4 0	#cons1[121]
4 0	#cons1[122]
4 0	#cons1[123]
4 0	#cons1[124]
4 0	#cons1[125]
4 0	#cons1[126]
4 0	#cons1[127]
4 0	#cons1[128]
4 0	#cons1[129]
4 0	#cons1[130]
4 0	#cons1[131]
4 0	#cons1[132]
4 0	#cons1[133]
4 0	#cons1[134]
4 0	#cons1[135]
4 0	#cons1[136]
4 0	#cons1[137]
4 0	#cons1[138]
4 0	#cons1[139]
4 0	#cons1[140]
4 0	#cons1[141]
4 0	#cons1[142]
4 0	#cons1[143]
4 0	#cons1[144]
4 0	#cons1[145]
4 0	#cons1[146]
4 0	#cons1[147]
4 0	#cons1[148]
4 0	#cons1[149]
4 0	#cons1[150]
4 0	#cons1[151]
4 0	#cons1[152]
4 0	#cons1[153]
4 0	#cons1[154]
4 0	#cons1[155]
4 0	#cons1[156]
4 0	#cons1[157]
4 0	#cons1[158]
4 0	#cons1[159]
4 0	#cons1[160]
4 0	#cons1[161]
4 0	#cons1[162]
4 0	#cons1[163]
4 0	#cons1[164]
4 0	#cons1[165]
4 0	#cons1[166]
4 0	#cons1[167]
4 0	#cons1[168]
4 0	#cons1[169]
4 0	#cons1[170]
4 0	#cons1[171]
4 0	#cons1[172]
4 0	#cons1[173]
4 0	#cons1[174]
4 0	#cons1[175]
4 0	#cons1[176]
4 0	#cons1[177]
4 0	#cons1[178]
4 0	#cons1[179]
4 0	#cons1[180]
4 0	#cons1[181]
4 0	#cons1[182]
4 0	#cons1[183]
4 0	#cons1[184]
4 0	#cons1[185]
4 0	#cons1[186]
4 0	#cons1[187]
4 0	#cons1[188]
4 0	#cons1[189]
4 0	#cons1[190]
4 0	#cons1[191]
4 0	#cons1[192]
4 0	#cons1[193]
4 0	#cons1[194]
4 0	#cons1[195]
4 0	#cons1[196]
4 0	#cons1[197]
4 0	#cons1[198]
4 0	#cons1[199]
4 0	#cons1[200]
4 0	#cons1[201]
4 0	#cons1[202]
4 0	#cons1[203]
4 0	#cons1[204]
4 0	#cons1[205]
4 0	#cons1[206]
4 0	#cons1[207]
4 0	#cons1[208]
4 0	#cons1[209]
4 0	#cons1[210]
4 0	#cons1[211]
4 0	#cons1[212]
4 0	#cons1[213]
4 0	#cons1[214]
4 0	#cons1[215]
4 0	#cons1[216]
4 0	#cons1[217]
4 0	#cons1[218]
4 0	#cons1[219]
4 0	#cons1[220]
4 0	#cons1[221]
4 0	#cons1[222]
4 0	#cons1[223]
4 0	#cons1[224]
4 0	#cons1[225]
4 0	#cons1[226]
4 0	#cons1[227]
4 0	#cons1[228]
4 0	#cons1[229]
4 0	#cons1[230]
4 0	#cons1[231]
4 0	#cons1[232]
4 0	#cons1[233]
4 0	#cons1[234]
4 0	#cons1[235]
4 0	#cons1[236]
4 0	#cons1[237]
4 0	#cons1[238]
4 0	#cons1[239]
4 0	#cons1[240]
4 0	#cons1[241]
4 0	#cons1[242]
4 0	#cons1[243]
4 0	#cons1[244]
4 0	#cons1[245]
4 0	#cons1[246]
4 0	#cons1[247]
4 0	#cons1[248]
4 0	#cons1[249]
4 0	#cons1[250]
4 0	#cons1[251]
4 0	#cons1[252]
4 0	#cons1[253]
4 0	#cons1[254]
4 0	#cons1[255]
4 0	#cons1[256]
4 0	#cons1[257]
4 0	#cons1[258]
4 0	#cons1[259]
4 0	#cons1[260]
4 0	#cons1[261]
4 0	#cons1[262]
4 0	#cons1[263]
4 0	#cons1[264]
4 0	#cons1[265]
4 0	#cons1[266]
4 0	#cons1[267]
4 0	#cons1[268]
4 0	#cons1[269]
4 0	#cons1[270]
4 0	#cons1[271]
4 0	#cons1[272]
4 0	#cons1[273]
4 0	#cons1[274]
4 0	#cons1[275]
4 0	#cons1[276]
4 0	#cons1[277]
4 0	#cons1[278]
4 0	#cons1[279]
4 0	#cons1[280]
4 0	#cons1[281]
4 0	#cons1[282]
4 0	#cons1[283]
4 0	#cons1[284]
4 0	#cons1[285]
4 0	#cons1[286]
4 0	#cons1[287]
4 0	#cons1[288]
4 0	#cons1[289]
4 0	#cons1[290]
4 0	#cons1[291]
4 0	#cons1[292]
4 0	#cons1[293]
4 0	#cons1[294]
4 0	#cons1[295]
4 0	#cons1[296]
4 0	#cons1[297]
4 0	#cons1[298]
4 0	#cons1[299]
4 0	#cons1[300]
4 0	#cons1[301]
4 0	#cons1[302]
4 0	#cons1[303]
4 0	#cons1[304]
4 0	#cons1[305]
4 0	#cons1[306]
4 0	#cons1[307]
4 0	#cons1[308]
4 0	#cons1[309]
4 0	#cons1[310]
4 0	#cons1[311]
4 0	#cons1[312]
4 0	#cons1[313]
4 0	#cons1[314]
4 0	#cons1[315]
4 0	#cons1[316]
4 0	#cons1[317]
4 0	#cons1[318]
4 0	#cons1[319]
4 0	#cons1[320]
4 0	#cons1[321]
4 0	#cons1[322]
4 0	#cons1[323]
4 0	#cons1[324]
4 0	#cons1[325]
4 0	#cons1[326]
4 0	#cons1[327]
4 0	#cons1[328]
4 0	#cons1[329]
4 0	#cons1[330]
4 0	#cons1[331]
4 0	#cons1[332]
4 0	#cons1[333]
4 0	#cons1[334]
4 0	#cons1[335]
4 0	#cons1[336]
4 0	#cons1[337]
4 0	#cons1[338]
4 0	#cons1[339]
4 0	#cons1[340]
4 0	#cons1[341]
4 0	#cons1[342]
4 0	#cons1[343]
4 0	#cons1[344]
4 0	#cons1[345]
4 0	#cons1[346]
4 0	#cons1[347]
4 0	#cons1[348]
4 0	#cons1[349]
4 0	#cons1[350]
4 0	#cons1[351]
4 0	#cons1[352]
4 0	#cons1[353]
4 0	#cons1[354]
4 0	#cons1[355]
4 0	#cons1[356]
4 0	#cons1[357]
4 0	#cons1[358]
4 0	#cons1[359]
4 0	#cons1[360]
4 0	#cons1[361]
4 0	#cons1[362]
4 0	#cons1[363]
4 0	#cons1[364]
4 0	#cons1[365]
4 0	#cons1[366]
4 0	#cons1[367]
4 0	#cons1[368]
4 0	#cons1[369]
4 0	#cons1[370]
4 0	#cons1[371]
4 0	#cons1[372]
4 0	#cons1[373]
4 0	#cons1[374]
4 0	#cons1[375]
4 0	#cons1[376]
4 0	#cons1[377]
4 0	#cons1[378]
4 0	#cons1[379]
4 0	#cons1[380]
4 0	#cons1[381]
4 0	#cons1[382]
4 0	#cons1[383]
4 0	#cons1[384]
4 0	#cons1[385]
4 0	#cons1[386]
4 0	#cons1[387]
4 0	#cons1[388]
4 0	#cons1[389]
4 0	#cons1[390]
4 0	#cons1[391]
4 0	#cons1[392]
4 0	#cons1[393]
4 0	#cons1[394]
4 0	#cons1[395]
4 0	#cons1[396]
4 0	#cons1[397]
4 0	#cons1[398]
4 0	#cons1[399]
4 0	#cons1[400]
4 0	#cons1[401]
4 0	#cons1[402]
4 0	#cons1[403]
4 0	#cons1[404]
4 0	#cons1[405]
4 0	#cons1[406]
4 0	#cons1[407]
4 0	#cons1[408]
4 0	#cons1[409]
4 0	#cons1[410]
4 0	#cons1[411]
4 0	#cons1[412]
4 0	#cons1[413]
4 0	#cons1[414]
4 0	#cons1[415]
4 0	#cons1[416]
4 0	#cons1[417]
4 0	#cons1[418]
4 0	#cons1[419]
4 0	#cons1[420]
4 0	#cons1[421]
4 0	#cons1[422]
4 0	#cons1[423]
4 0	#cons1[424]
4 0	#cons1[425]
4 0	#cons1[426]
4 0	#cons1[427]
4 0	#cons1[428]
4 0	#cons1[429]
4 0	#cons1[430]
4 0	#cons1[431]
4 0	#cons1[432]
4 0	#cons1[433]
4 0	#cons1[434]
4 0	#cons1[435]
4 0	#cons1[436]
4 0	#cons1[437]
4 0	#cons1[438]
4 0	#cons1[439]
4 0	#cons1[440]
4 0	#cons1[441]
4 0	#cons1[442]
4 0	#cons1[443]
4 0	#cons1[444]
4 0	#cons1[445]
4 0	#cons1[446]
4 0	#cons1[447]
4 0	#cons1[448]
4 0	#cons1[449]
4 0	#cons1[450]
4 0	#cons1[451]
4 0	#cons1[452]
4 0	#cons1[453]
4 0	#cons1[454]
4 0	#cons1[455]
4 0	#cons1[456]
4 0	#cons1[457]
4 0	#cons1[458]
4 0	#cons1[459]
4 0	#cons1[460]
4 0	#cons1[461]
4 0	#cons1[462]
4 0	#cons1[463]
4 0	#cons1[464]
4 0	#cons1[465]
4 0	#cons1[466]
4 0	#cons1[467]
4 0	#cons1[468]
4 0	#cons1[469]
4 0	#cons1[470]
4 0	#cons1[471]
4 0	#cons1[472]
4 0	#cons1[473]
4 0	#cons1[474]
4 0	#cons1[475]
4 0	#cons1[476]
4 0	#cons1[477]
4 0	#cons1[478]
4 0	#cons1[479]
4 0	#cons1[480]
4 0	#cons1[481]
4 0	#cons1[482]
4 0	#cons1[483]
4 0	#cons1[484]
4 0	#cons1[485]
4 0	#cons1[486]
4 0	#cons1[487]
4 0	#cons1[488]
4 0	#cons1[489]
4 0	#cons1[490]
4 0	#cons1[491]
4 0	#cons1[492]
4 0	#cons1[493]
4 0	#cons1[494]
4 0	#cons1[495]
4 0	#cons1[496]
4 0	#cons1[497]
4 0	#cons1[498]
4 0	#cons1[499]
4 0	#cons1[500]
4 0	#cons1[501]
4 0	#cons1[502]
4 0	#cons1[503]
4 0	#cons1[504]
4 0	#cons1[505]
4 0	#cons1[506]
4 0	#cons1[507]
4 0	#cons1[508]
4 0	#cons1[509]
4 0	#cons1[510]
4 0	#cons1[511]
4 0	#cons1[512]
4 0	#cons1[513]
4 0	#cons1[514]
4 0	#cons1[515]
4 0	#cons1[516]
4 0	#cons1[517]
4 0	#cons1[518]
4 0	#cons1[519]
4 0	#cons1[520]
4 0	#cons1[521]
4 0	#cons1[522]
4 0	#cons1[523]
4 0	#cons1[524]
4 0	#cons1[525]
4 0	#cons1[526]
4 0	#cons1[527]
4 0	#cons1[528]
4 0	#cons1[529]
4 0	#cons1[530]
4 0	#cons1[531]
4 0	#cons1[532]
4 0	#cons1[533]
4 0	#cons1[534]
4 0	#cons1[535]
4 0	#cons1[536]
4 0	#cons1[537]
4 0	#cons1[538]
4 0	#cons1[539]
4 0	#cons1[540]
4 0	#cons1[541]
4 0	#cons1[542]
4 0	#cons1[543]
4 0	#cons1[544]
4 0	#cons1[545]
4 0	#cons1[546]
4 0	#cons1[547]
4 0	#cons1[548]
4 0	#cons1[549]
4 0	#cons1[550]
4 0	#cons1[551]
4 0	#cons1[552]
4 0	#cons1[553]
4 0	#cons1[554]
4 0	#cons1[555]
4 0	#cons1[556]
4 0	#cons1[557]
4 0	#cons1[558]
4 0	#cons1[559]
4 0	#cons1[560]
4 0	#cons1[561]
4 0	#cons1[562]
4 0	#cons1[563]
4 0	#cons1[564]
4 0	#cons1[565]
4 0	#cons1[566]
4 0	#cons1[567]
4 0	#cons1[568]
4 0	#cons1[569]
4 0	#cons1[570]
4 0	#cons1[571]
4 0	#cons1[572]
4 0	#cons1[573]
4 0	#cons1[574]
4 0	#cons1[575]
4 0	#cons1[576]
4 0	#cons1[577]
4 0	#cons1[578]
4 0	#cons1[579]
4 0	#cons1[580]
4 0	#cons1[581]
4 0	#cons1[582]
4 0	#cons1[583]
4 0	#cons1[584]
4 0	#cons1[585]
4 0	#cons1[586]
4 0	#cons1[587]
4 0	#cons1[588]
4 0	#cons1[589]
4 0	#cons1[590]
4 0	#cons1[591]
4 0	#cons1[592]
4 0	#cons1[593]
4 0	#cons1[594]
4 0	#cons1[595]
4 0	#cons1[596]
4 0	#cons1[597]
4 0	#cons1[598]
4 0	#cons1[599]
4 0	#cons1[600]
4 0	#cons1[601]
4 0	#cons1[602]
4 0	#cons1[603]
4 0	#cons1[604]
4 0	#cons1[605]
4 0	#cons1[606]
4 0	#cons1[607]
4 0	#cons1[608]
4 0	#cons1[609]
4 0	#cons1[610]
4 0	#cons1[611]
4 0	#cons1[612]
4 0	#cons1[613]
4 0	#cons1[614]
4 0	#cons1[615]
4 0	#cons1[616]
4 0	#cons1[617]
4 0	#cons1[618]
4 0	#cons1[619]
4 0	#cons1[620]
4 0	#cons1[621]
4 0	#cons1[622]
4 0	#cons1[623]
4 0	#cons1[624]
4 0	#cons1[625]
4 0	#cons1[626]
4 0	#cons1[627]
4 0	#cons1[628]
4 0	#cons1[629]
4 0	#cons1[630]
4 0	#cons1[631]
4 0	#cons1[632]
4 0	#cons1[633]
4 0	#cons1[634]
4 0	#cons1[635]
4 0	#cons1[636]
4 0	#cons1[637]
4 0	#cons1[638]
4 0	#cons1[639]
4 0	#cons1[640]
4 0	#cons1[641]
4 0	#cons1[642]
4 0	#cons1[643]
4 0	#cons1[644]
4 0	#cons1[645]
4 0	#cons1[646]
4 0	#cons1[647]
4 0	#cons1[648]
4 0	#cons1[649]
4 0	#cons1[650]
4 0	#cons1[651]
4 0	#cons1[652]
4 0	#cons1[653]
4 0	#cons1[654]
4 0	#cons1[655]
4 0	#cons1[656]
4 0	#cons1[657]
4 0	#cons1[658]
4 0	#cons1[659]
4 0	#cons1[660]
4 0	#cons1[661]
4 0	#cons1[662]
4 0	#cons1[663]
4 0	#cons1[664]
4 0	#cons1[665]
4 0	#cons1[666]
4 0	#cons1[667]
4 0	#cons1[668]
4 0	#cons1[669]
4 0	#cons1[670]
4 0	#cons1[671]
4 0	#cons1[672]
4 0	#cons1[673]
4 0	#cons1[674]
4 0	#cons1[675]
4 0	#cons1[676]
4 0	#cons1[677]
4 0	#cons1[678]
4 0	#cons1[679]
4 0	#cons1[680]
4 0	#cons1[681]
4 0	#cons1[682]
4 0	#cons1[683]
4 0	#cons1[684]
4 0	#cons1[685]
4 0	#cons1[686]
4 0	#cons1[687]
4 0	#cons1[688]
4 0	#cons1[689]
4 0	#cons1[690]
4 0	#cons1[691]
4 0	#cons1[692]
4 0	#cons1[693]
4 0	#cons1[694]
4 0	#cons1[695]
4 0	#cons1[696]
4 0	#cons1[697]
4 0	#cons1[698]
4 0	#cons1[699]
4 0	#cons1[700]
4 0	#cons1[701]
4 0	#cons1[702]
4 0	#cons1[703]
4 0	#cons1[704]
4 0	#cons1[705]
4 0	#cons1[706]
4 0	#cons1[707]
4 0	#cons1[708]
4 0	#cons1[709]
4 0	#cons1[710]
4 0	#cons1[711]
4 0	#cons1[712]
4 0	#cons1[713]
4 0	#cons1[714]
4 0	#cons1[715]
4 0	#cons1[716]
4 0	#cons1[717]
4 0	#cons1[718]
4 0	#cons1[719]
4 0	#cons1[720]
4 0	#cons1[721]
4 0	#cons1[722]
4 0	#cons1[723]
4 0	#cons1[724]
4 0	#cons1[725]
4 0	#cons1[726]
4 0	#cons1[727]
4 0	#cons1[728]
4 0	#cons1[729]
4 0	#cons1[730]
4 0	#cons1[731]
4 0	#cons1[732]
4 0	#cons1[733]
4 0	#cons1[734]
4 0	#cons1[735]
4 0	#cons1[736]
4 0	#cons1[737]
4 0	#cons1[738]
4 0	#cons1[739]
4 0	#cons1[740]
4 0	#cons1[741]
4 0	#cons1[742]
4 0	#cons1[743]
4 0	#cons1[744]
4 0	#cons1[745]
4 0	#cons1[746]
4 0	#cons1[747]
4 0	#cons1[748]
4 0	#cons1[749]
4 0	#cons1[750]
4 0	#cons1[751]
4 0	#cons1[752]
4 0	#cons1[753]
4 0	#cons1[754]
4 0	#cons1[755]
4 0	#cons1[756]
4 0	#cons1[757]
4 0	#cons1[758]
4 0	#cons1[759]
4 0	#cons1[760]
4 0	#cons1[761]
4 0	#cons1[762]
4 0	#cons1[763]
4 0	#cons1[764]
4 0	#cons1[765]
4 0	#cons1[766]
4 0	#cons1[767]
4 0	#cons1[768]
4 0	#cons1[769]
4 0	#cons1[770]
4 0	#cons1[771]
4 0	#cons1[772]
4 0	#cons1[773]
4 0	#cons1[774]
4 0	#cons1[775]
4 0	#cons1[776]
4 0	#cons1[777]
4 0	#cons1[778]
4 0	#cons1[779]
4 0	#cons1[780]
4 0	#cons1[781]
4 0	#cons1[782]
4 0	#cons1[783]
4 0	#cons1[784]
4 0	#cons1[785]
4 0	#cons1[786]
4 0	#cons1[787]
4 0	#cons1[788]
4 0	#cons1[789]
4 0	#cons1[790]
4 0	#cons1[791]
4 0	#cons1[792]
4 0	#cons1[793]
4 0	#cons1[794]
4 0	#cons1[795]
4 0	#cons1[796]
4 0	#cons1[797]
4 0	#cons1[798]
4 0	#cons1[799]
4 0	#cons1[800]
4 0	#cons1[801]
4 0	#cons1[802]
4 0	#cons1[803]
4 0	#cons1[804]
4 0	#cons1[805]
4 0	#cons1[806]
4 0	#cons1[807]
4 0	#cons1[808]
4 0	#cons1[809]
4 0	#cons1[810]
4 0	#cons1[811]
4 0	#cons1[812]
4 0	#cons1[813]
4 0	#cons1[814]
4 0	#cons1[815]
4 0	#cons1[816]
4 0	#cons1[817]
4 0	#cons1[818]
4 0	#cons1[819]
4 0	#cons1[820]
4 0	#cons1[821]
4 0	#cons1[822]
4 0	#cons1[823]
4 0	#cons1[824]
4 0	#cons1[825]
4 0	#cons1[826]
4 0	#cons1[827]
4 0	#cons1[828]
4 0	#cons1[829]
4 0	#cons1[830]
4 0	#cons1[831]
4 0	#cons1[832]
4 0	#cons1[833]
4 0	#cons1[834]
4 0	#cons1[835]
4 0	#cons1[836]
4 0	#cons1[837]
4 0	#cons1[838]
4 0	#cons1[839]
4 0	#cons1[840]
4 0	#cons1[841]
4 0	#cons1[842]
4 0	#cons1[843]
4 0	#cons1[844]
4 0	#cons1[845]
4 0	#cons1[846]
4 0	#cons1[847]
4 0	#cons1[848]
4 0	#cons1[849]
4 0	#cons1[850]
4 0	#cons1[851]
4 0	#cons1[852]
4 0	#cons1[853]
4 0	#cons1[854]
4 0	#cons1[855]
4 0	#cons1[856]
4 0	#cons1[857]
4 0	#cons1[858]
4 0	#cons1[859]
4 0	#cons1[860]
4 0	#cons1[861]
4 0	#cons1[862]
4 0	#cons1[863]
4 0	#cons1[864]
4 0	#cons1[865]
4 0	#cons1[866]
4 0	#cons1[867]
4 0	#cons1[868]
4 0	#cons1[869]
4 0	#cons1[870]
4 0	#cons1[871]
4 0	#cons1[872]
4 0	#cons1[873]
4 0	#cons1[874]
4 0	#cons1[875]
4 0	#cons1[876]
4 0	#cons1[877]
4 0	#cons1[878]
4 0	#cons1[879]
4 0	#cons1[880]
4 0	#cons1[881]
4 0	#cons1[882]
4 0	#cons1[883]
4 0	#cons1[884]
4 0	#cons1[885]
4 0	#cons1[886]
4 0	#cons1[887]
4 0	#cons1[888]
4 0	#cons1[889]
4 0	#cons1[890]
4 0	#cons1[891]
4 0	#cons1[892]
4 0	#cons1[893]
4 0	#cons1[894]
4 0	#cons1[895]
4 0	#cons1[896]
4 0	#cons1[897]
4 0	#cons1[898]
4 0	#cons1[899]
4 0	#cons1[900]
4 0	#cons1[901]
4 0	#cons1[902]
4 0	#cons1[903]
4 0	#cons1[904]
4 0	#cons1[905]
4 0	#cons1[906]
4 0	#cons1[907]
4 0	#cons1[908]
4 0	#cons1[909]
4 0	#cons1[910]
4 0	#cons1[911]
4 0	#cons1[912]
4 0	#cons1[913]
4 0	#cons1[914]
4 0	#cons1[915]
4 0	#cons1[916]
4 0	#cons1[917]
4 0	#cons1[918]
4 0	#cons1[919]
4 0	#cons1[920]
4 0	#cons1[921]
4 0	#cons1[922]
4 0	#cons1[923]
4 0	#cons1[924]
4 0	#cons1[925]
4 0	#cons1[926]
4 0	#cons1[927]
4 0	#cons1[928]
4 0	#cons1[929]
4 0	#cons1[930]
4 0	#cons1[931]
4 0	#cons1[932]
4 0	#cons1[933]
4 0	#cons1[934]
4 0	#cons1[935]
4 0	#cons1[936]
4 0	#cons1[937]
4 0	#cons1[938]
4 0	#cons1[939]
4 0	#cons1[940]
4 0	#cons1[941]
4 0	#cons1[942]
4 0	#cons1[943]
4 0	#cons1[944]
4 0	#cons1[945]
4 0	#cons1[946]
4 0	#cons1[947]
4 0	#cons1[948]
4 0	#cons1[949]
4 0	#cons1[950]
4 0	#cons1[951]
4 0	#cons1[952]
4 0	#cons1[953]
4 0	#cons1[954]
4 0	#cons1[955]
4 0	#cons1[956]
4 0	#cons1[957]
4 0	#cons1[958]
4 0	#cons1[959]
4 0	#cons1[960]
4 0	#cons1[961]
4 0	#cons1[962]
4 0	#cons1[963]
4 0	#cons1[964]
4 0	#cons1[965]
4 0	#cons1[966]
4 0	#cons1[967]
4 0	#cons1[968]
4 0	#cons1[969]
4 0	#cons1[970]
4 0	#cons1[971]
4 0	#cons1[972]
4 0	#cons1[973]
4 0	#cons1[974]
4 0	#cons1[975]
4 0	#cons1[976]
4 0	#cons1[977]
4 0	#cons1[978]
4 0	#cons1[979]
4 0	#cons1[980]
4 0	#cons1[981]
4 0	#cons1[982]
4 0	#cons1[983]
4 0	#cons1[984]
4 0	#cons1[985]
4 0	#cons1[986]
4 0	#cons1[987]
4 0	#cons1[988]
4 0	#cons1[989]
4 0	#cons1[990]
4 0	#cons1[991]
4 0	#cons1[992]
4 0	#cons1[993]
4 0	#cons1[994]
4 0	#cons1[995]
4 0	#cons1[996]
4 0	#cons1[997]
4 0	#cons1[998]
4 0	#cons1[999]
4 0	#cons1[1000]
4 0	#cons1[1001]
4 0	#cons1[1002]
4 0	#cons1[1003]
4 0	#cons1[1004]
4 0	#cons1[1005]
4 0	#cons1[1006]
4 0	#cons1[1007]
4 0	#cons1[1008]
4 0	#cons1[1009]
4 0	#cons1[1010]
4 0	#cons1[1011]
4 0	#cons1[1012]
4 0	#cons1[1013]
4 0	#cons1[1014]
4 0	#cons1[1015]
4 0	#cons1[1016]
4 0	#cons1[1017]
4 0	#cons1[1018]
4 0	#cons1[1019]
4 0	#cons1[1020]
4 0	#cons1[1021]
4 0	#cons1[1022]
4 0	#cons1[1023]
4 0	#cons1[1024]
4 0	#cons1[1025]
4 0	#cons1[1026]
4 0	#cons1[1027]
4 0	#cons1[1028]
4 0	#cons1[1029]
4 0	#cons1[1030]
4 0	#cons1[1031]
4 0	#cons1[1032]
4 0	#cons1[1033]
4 0	#cons1[1034]
4 0	#cons1[1035]
4 0	#cons1[1036]
4 0	#cons1[1037]
4 0	#cons1[1038]
4 0	#cons1[1039]
4 0	#cons1[1040]
4 0	#cons1[1041]
4 0	#cons1[1042]
4 0	#cons1[1043]
4 0	#cons1[1044]
4 0	#cons1[1045]
4 0	#cons1[1046]
4 0	#cons1[1047]
4 0	#cons1[1048]
4 0	#cons1[1049]
4 0	#cons1[1050]
4 0	#cons1[1051]
4 0	#cons1[1052]
4 0	#cons1[1053]
4 0	#cons1[1054]
4 0	#cons1[1055]
4 0	#cons1[1056]
4 0	#cons1[1057]
4 0	#cons1[1058]
4 0	#cons1[1059]
4 0	#cons1[1060]
4 0	#cons1[1061]
4 0	#cons1[1062]
4 0	#cons1[1063]
4 0	#cons1[1064]
4 0	#cons1[1065]
4 0	#cons1[1066]
4 0	#cons1[1067]
4 0	#cons1[1068]
4 0	#cons1[1069]
4 0	#cons1[1070]
4 0	#cons1[1071]
4 0	#cons1[1072]
4 0	#cons1[1073]
4 0	#cons1[1074]
4 0	#cons1[1075]
4 0	#cons1[1076]
4 0	#cons1[1077]
4 0	#cons1[1078]
4 0	#cons1[1079]
4 0	#cons1[1080]
4 0	#cons1[1081]
4 0	#cons1[1082]
4 0	#cons1[1083]
4 0	#cons1[1084]
4 0	#cons1[1085]
4 0	#cons1[1086]
4 0	#cons1[1087]
4 0	#cons1[1088]
4 0	#cons1[1089]
4 0	#cons1[1090]
4 0	#cons1[1091]
4 0	#cons1[1092]
4 0	#cons1[1093]
4 0	#cons1[1094]
4 0	#cons1[1095]
4 0	#cons1[1096]
4 0	#cons1[1097]
4 0	#cons1[1098]
4 0	#cons1[1099]
4 0	#cons1[1100]
4 0	#cons1[1101]
4 0	#cons1[1102]
4 0	#cons1[1103]
4 0	#cons1[1104]
4 0	#cons1[1105]
4 0	#cons1[1106]
4 0	#cons1[1107]
4 0	#cons1[1108]
4 0	#cons1[1109]
4 0	#cons1[1110]
4 0	#cons1[1111]
4 0	#cons1[1112]
4 0	#cons1[1113]
4 0	#cons1[1114]
4 0	#cons1[1115]
4 0	#cons1[1116]
4 0	#cons1[1117]
4 0	#cons1[1118]
4 0	#cons1[1119]
4 0	#cons1[1120]
4 0	#cons1[1121]
4 0	#cons1[1122]
4 0	#cons1[1123]
4 0	#cons1[1124]
4 0	#cons1[1125]
4 0	#cons1[1126]
4 0	#cons1[1127]
4 0	#cons1[1128]
4 0	#cons1[1129]
4 0	#cons1[1130]
4 0	#cons1[1131]
4 0	#cons1[1132]
4 0	#cons1[1133]
4 0	#cons1[1134]
4 0	#cons1[1135]
4 0	#cons1[1136]
4 0	#cons1[1137]
4 0	#cons1[1138]
4 0	#cons1[1139]
4 0	#cons1[1140]
4 0	#cons1[1141]
4 0	#cons1[1142]
4 0	#cons1[1143]
4 0	#cons1[1144]
4 0	#cons1[1145]
4 0	#cons1[1146]
4 0	#cons1[1147]
4 0	#cons1[1148]
4 0	#cons1[1149]
4 0	#cons1[1150]
4 0	#cons1[1151]
4 0	#cons1[1152]
4 0	#cons1[1153]
4 0	#cons1[1154]
4 0	#cons1[1155]
4 0	#cons1[1156]
4 0	#cons1[1157]
4 0	#cons1[1158]
4 0	#cons1[1159]
4 0	#cons1[1160]
4 0	#cons1[1161]
4 0	#cons1[1162]
4 0	#cons1[1163]
4 0	#cons1[1164]
4 0	#cons1[1165]
4 0	#cons1[1166]
4 0	#cons1[1167]
4 0	#cons1[1168]
4 0	#cons1[1169]
4 0	#cons1[1170]
4 0	#cons1[1171]
4 0	#cons1[1172]
4 0	#cons1[1173]
4 0	#cons1[1174]
4 0	#cons1[1175]
4 0	#cons1[1176]
4 0	#cons1[1177]
4 0	#cons1[1178]
4 0	#cons1[1179]
4 0	#cons1[1180]
4 0	#cons1[1181]
4 0	#cons1[1182]
4 0	#cons1[1183]
4 0	#cons1[1184]
4 0	#cons1[1185]
4 0	#cons1[1186]
4 0	#cons1[1187]
4 0	#cons1[1188]
4 0	#cons1[1189]
4 0	#cons1[1190]
4 0	#cons1[1191]
4 0	#cons1[1192]
4 0	#cons1[1193]
4 0	#cons1[1194]
4 0	#cons1[1195]
4 0	#cons1[1196]
4 0	#cons1[1197]
4 0	#cons1[1198]
4 0	#cons1[1199]
4 0	#cons1[1200]
4 0	#cons1[1201]
4 0	#cons1[1202]
4 0	#cons1[1203]
4 0	#cons1[1204]
4 0	#cons1[1205]
4 0	#cons1[1206]
4 0	#cons1[1207]
4 0	#cons1[1208]
4 0	#cons1[1209]
4 0	#cons1[1210]
4 0	#cons1[1211]
4 0	#cons1[1212]
4 0	#cons1[1213]
4 0	#cons1[1214]
4 0	#cons1[1215]
4 0	#cons1[1216]
4 0	#cons1[1217]
4 0	#cons1[1218]
4 0	#cons1[1219]
4 0	#cons1[1220]
4 0	#cons1[1221]
4 0	#cons1[1222]
4 0	#cons1[1223]
4 0	#cons1[1224]
4 0	#cons1[1225]
4 0	#cons1[1226]
4 0	#cons1[1227]
4 0	#cons1[1228]
4 0	#cons1[1229]
4 0	#cons1[1230]
4 0	#cons1[1231]
4 0	#cons1[1232]
4 0	#cons1[1233]
4 0	#cons1[1234]
4 0	#cons1[1235]
4 0	#cons1[1236]
4 0	#cons1[1237]
4 0	#cons1[1238]
4 0	#cons1[1239]
4 0	#cons1[1240]
4 0	#cons1[1241]
4 0	#cons1[1242]
4 0	#cons1[1243]
4 0	#cons1[1244]
4 0	#cons1[1245]
4 0	#cons1[1246]
4 0	#cons1[1247]
4 0	#cons1[1248]
4 0	#cons1[1249]
4 0	#cons1[1250]
4 0	#cons1[1251]
4 0	#cons1[1252]
4 0	#cons1[1253]
4 0	#cons1[1254]
4 0	#cons1[1255]
4 0	#cons1[1256]
4 0	#cons1[1257]
4 0	#cons1[1258]
4 0	#cons1[1259]
4 0	#cons1[1260]
4 0	#cons1[1261]
4 0	#cons1[1262]
4 0	#cons1[1263]
4 0	#cons1[1264]
4 0	#cons1[1265]
4 0	#cons1[1266]
4 0	#cons1[1267]
4 0	#cons1[1268]
4 0	#cons1[1269]
4 0	#cons1[1270]
4 0	#cons1[1271]
4 0	#cons1[1272]
4 0	#cons1[1273]
4 0	#cons1[1274]
4 0	#cons1[1275]
4 0	#cons1[1276]
4 0	#cons1[1277]
4 0	#cons1[1278]
4 0	#cons1[1279]
4 0	#cons1[1280]
4 0	#cons1[1281]
4 0	#cons1[1282]
4 0	#cons1[1283]
4 0	#cons1[1284]
4 0	#cons1[1285]
4 0	#cons1[1286]
4 0	#cons1[1287]
4 0	#cons1[1288]
4 0	#cons1[1289]
4 0	#cons1[1290]
4 0	#cons1[1291]
4 0	#cons1[1292]
4 0	#cons1[1293]
4 0	#cons1[1294]
4 0	#cons1[1295]
4 0	#cons1[1296]
4 0	#cons1[1297]
4 0	#cons1[1298]
4 0	#cons1[1299]
4 0	#cons1[1300]
4 0	#cons1[1301]
4 0	#cons1[1302]
4 0	#cons1[1303]
4 0	#cons1[1304]
4 0	#cons1[1305]
4 0	#cons1[1306]
4 0	#cons1[1307]
4 0	#cons1[1308]
4 0	#cons1[1309]
4 0	#cons1[1310]
4 0	#cons1[1311]
4 0	#cons1[1312]
4 0	#cons1[1313]
4 0	#cons1[1314]
4 0	#cons1[1315]
4 0	#cons1[1316]
4 0	#cons1[1317]
4 0	#cons1[1318]
4 0	#cons1[1319]
4 0	#cons1[1320]
4 0	#cons1[1321]
4 0	#cons1[1322]
4 0	#cons1[1323]
4 0	#cons1[1324]
4 0	#cons1[1325]
4 0	#cons1[1326]
4 0	#cons1[1327]
4 0	#cons1[1328]
4 0	#cons1[1329]
4 0	#cons1[1330]
4 0	#cons1[1331]
4 0	#cons1[1332]
4 0	#cons1[1333]
4 0	#cons1[1334]
4 0	#cons1[1335]
4 0	#cons1[1336]
4 0	#cons1[1337]
4 0	#cons1[1338]
4 0	#cons1[1339]
4 0	#cons1[1340]
4 0	#cons1[1341]
4 0	#cons1[1342]
4 0	#cons1[1343]
4 0	#cons1[1344]
4 0	#cons1[1345]
4 0	#cons1[1346]
4 0	#cons1[1347]
4 0	#cons1[1348]
4 0	#cons1[1349]
4 0	#cons1[1350]
4 0	#cons1[1351]
4 0	#cons1[1352]
4 0	#cons1[1353]
4 0	#cons1[1354]
4 0	#cons1[1355]
4 0	#cons1[1356]
4 0	#cons1[1357]
4 0	#cons1[1358]
4 0	#cons1[1359]
4 0	#cons1[1360]
4 0	#cons1[1361]
4 0	#cons1[1362]
4 0	#cons1[1363]
4 0	#cons1[1364]
4 0	#cons1[1365]
4 0	#cons1[1366]
4 0	#cons1[1367]
4 0	#cons1[1368]
4 0	#cons1[1369]
4 0	#cons1[1370]
4 0	#cons1[1371]
4 0	#cons1[1372]
4 0	#cons1[1373]
4 0	#cons1[1374]
4 0	#cons1[1375]
4 0	#cons1[1376]
4 0	#cons1[1377]
4 0	#cons1[1378]
4 0	#cons1[1379]
4 0	#cons1[1380]
4 0	#cons1[1381]
4 0	#cons1[1382]
4 0	#cons1[1383]
4 0	#cons1[1384]
4 0	#cons1[1385]
4 0	#cons1[1386]
4 0	#cons1[1387]
4 0	#cons1[1388]
4 0	#cons1[1389]
4 0	#cons1[1390]
4 0	#cons1[1391]
4 0	#cons1[1392]
4 0	#cons1[1393]
4 0	#cons1[1394]
4 0	#cons1[1395]
4 0	#cons1[1396]
4 0	#cons1[1397]
4 0	#cons1[1398]
4 0	#cons1[1399]
4 0	#cons1[1400]
4 0	#cons1[1401]
4 0	#cons1[1402]
4 0	#cons1[1403]
4 0	#cons1[1404]
4 0	#cons1[1405]
4 0	#cons1[1406]
4 0	#cons1[1407]
4 0	#cons1[1408]
4 0	#cons1[1409]
4 0	#cons1[1410]
4 0	#cons1[1411]
4 0	#cons1[1412]
4 0	#cons1[1413]
4 0	#cons1[1414]
4 0	#cons1[1415]
4 0	#cons1[1416]
4 0	#cons1[1417]
4 0	#cons1[1418]
4 0	#cons1[1419]
4 0	#cons1[1420]
4 0	#cons1[1421]
4 0	#cons1[1422]
4 0	#cons1[1423]
4 0	#cons1[1424]
4 0	#cons1[1425]
4 0	#cons1[1426]
4 0	#cons1[1427]
4 0	#cons1[1428]
4 0	#cons1[1429]
4 0	#cons1[1430]
4 0	#cons1[1431]
4 0	#cons1[1432]
4 0	#cons1[1433]
4 0	#cons1[1434]
4 0	#cons1[1435]
4 0	#cons1[1436]
4 0	#cons1[1437]
4 0	#cons1[1438]
4 0	#cons1[1439]
4 0	#cons1[1440]
4 0	#cons1[1441]
4 0	#cons1[1442]
4 0	#cons1[1443]
4 0	#cons1[1444]
4 0	#cons1[1445]
4 0	#cons1[1446]
4 0	#cons1[1447]
4 0	#cons1[1448]
4 0	#cons1[1449]
4 0	#cons1[1450]
4 0	#cons1[1451]
4 0	#cons1[1452]
4 0	#cons1[1453]
4 0	#cons1[1454]
4 0	#cons1[1455]
4 0	#cons1[1456]
4 0	#cons1[1457]
4 0	#cons1[1458]
4 0	#cons1[1459]
4 0	#cons1[1460]
4 0	#cons1[1461]
4 0	#cons1[1462]
4 0	#cons1[1463]
4 0	#cons1[1464]
4 0	#cons1[1465]
4 0	#cons1[1466]
4 0	#cons1[1467]
4 0	#cons1[1468]
4 0	#cons1[1469]
4 0	#cons1[1470]
4 0	#cons1[1471]
4 0	#cons1[1472]
4 0	#cons1[1473]
4 0	#cons1[1474]
4 0	#cons1[1475]
4 0	#cons1[1476]
4 0	#cons1[1477]
4 0	#cons1[1478]
4 0	#cons1[1479]
4 0	#cons1[1480]
4 0	#cons1[1481]
4 0	#cons1[1482]
4 0	#cons1[1483]
4 0	#cons1[1484]
4 0	#cons1[1485]
4 0	#cons1[1486]
4 0	#cons1[1487]
4 0	#cons1[1488]
4 0	#cons1[1489]
4 0	#cons1[1490]
4 0	#cons1[1491]
4 0	#cons1[1492]
4 0	#cons1[1493]
4 0	#cons1[1494]
4 0	#cons1[1495]
4 0	#cons1[1496]
4 0	#cons1[1497]
4 0	#cons1[1498]
4 0	#cons1[1499]
4 0	#cons1[1500]
4 0	#cons1[1501]
4 0	#cons1[1502]
4 0	#cons1[1503]
4 0	#cons1[1504]
4 0	#cons1[1505]
4 0	#cons1[1506]
4 0	#cons1[1507]
4 0	#cons1[1508]
4 0	#cons1[1509]
4 0	#cons1[1510]
4 0	#cons1[1511]
4 0	#cons1[1512]
4 0	#cons1[1513]
4 0	#cons1[1514]
4 0	#cons1[1515]
4 0	#cons1[1516]
4 0	#cons1[1517]
4 0	#cons1[1518]
4 0	#cons1[1519]
4 0	#cons1[1520]
4 0	#cons1[1521]
4 0	#cons1[1522]
4 0	#cons1[1523]
4 0	#cons1[1524]
4 0	#cons1[1525]
4 0	#cons1[1526]
4 0	#cons1[1527]
4 0	#cons1[1528]
4 0	#cons1[1529]
4 0	#cons1[1530]
4 0	#cons1[1531]
4 0	#cons1[1532]
4 0	#cons1[1533]
4 0	#cons1[1534]
4 0	#cons1[1535]
4 0	#cons1[1536]
4 0	#cons1[1537]
4 0	#cons1[1538]
4 0	#cons1[1539]
4 0	#cons1[1540]
4 0	#cons1[1541]
4 0	#cons1[1542]
4 0	#cons1[1543]
4 0	#cons1[1544]
4 0	#cons1[1545]
4 0	#cons1[1546]
4 0	#cons1[1547]
4 0	#cons1[1548]
4 0	#cons1[1549]
4 0	#cons1[1550]
4 0	#cons1[1551]
4 0	#cons1[1552]
4 0	#cons1[1553]
4 0	#cons1[1554]
4 0	#cons1[1555]
4 0	#cons1[1556]
4 0	#cons1[1557]
4 0	#cons1[1558]
4 0	#cons1[1559]
4 0	#cons1[1560]
4 0	#cons1[1561]
4 0	#cons1[1562]
4 0	#cons1[1563]
4 0	#cons1[1564]
4 0	#cons1[1565]
4 0	#cons1[1566]
4 0	#cons1[1567]
4 0	#cons1[1568]
4 0	#cons1[1569]
4 0	#cons1[1570]
4 0	#cons1[1571]
4 0	#cons1[1572]
4 0	#cons1[1573]
4 0	#cons1[1574]
4 0	#cons1[1575]
4 0	#cons1[1576]
4 0	#cons1[1577]
4 0	#cons1[1578]
4 0	#cons1[1579]
4 0	#cons1[1580]
4 0	#cons1[1581]
4 0	#cons1[1582]
4 0	#cons1[1583]
4 0	#cons1[1584]
4 0	#cons1[1585]
4 0	#cons1[1586]
4 0	#cons1[1587]
4 0	#cons1[1588]
4 0	#cons1[1589]
4 0	#cons1[1590]
4 0	#cons1[1591]
4 0	#cons1[1592]
4 0	#cons1[1593]
4 0	#cons1[1594]
4 0	#cons1[1595]
4 0	#cons1[1596]
4 0	#cons1[1597]
4 0	#cons1[1598]
4 0	#cons1[1599]
4 0	#cons1[1600]
4 0	#cons1[1601]
4 0	#cons1[1602]
4 0	#cons1[1603]
4 0	#cons1[1604]
4 0	#cons1[1605]
4 0	#cons1[1606]
4 0	#cons1[1607]
4 0	#cons1[1608]
4 0	#cons1[1609]
4 0	#cons1[1610]
4 0	#cons1[1611]
4 0	#cons1[1612]
4 0	#cons1[1613]
4 0	#cons1[1614]
4 0	#cons1[1615]
4 0	#cons1[1616]
4 0	#cons1[1617]
4 0	#cons1[1618]
4 0	#cons1[1619]
4 0	#cons1[1620]
4 0	#cons1[1621]
4 0	#cons1[1622]
4 0	#cons1[1623]
4 0	#cons1[1624]
4 0	#cons1[1625]
4 0	#cons1[1626]
4 0	#cons1[1627]
4 0	#cons1[1628]
4 0	#cons1[1629]
4 0	#cons1[1630]
4 0	#cons1[1631]
4 0	#cons1[1632]
4 0	#cons1[1633]
4 0	#cons1[1634]
4 0	#cons1[1635]
4 0	#cons1[1636]
4 0	#cons1[1637]
4 0	#cons1[1638]
4 0	#cons1[1639]
4 0	#cons1[1640]
4 0	#cons1[1641]
4 0	#cons1[1642]
4 0	#cons1[1643]
4 0	#cons1[1644]
4 0	#cons1[1645]
4 0	#cons1[1646]
4 0	#cons1[1647]
4 0	#cons1[1648]
4 0	#cons1[1649]
4 0	#cons1[1650]
4 0	#cons1[1651]
4 0	#cons1[1652]
4 0	#cons1[1653]
4 0	#cons1[1654]
4 0	#cons1[1655]
4 0	#cons1[1656]
4 0	#cons1[1657]
4 0	#cons1[1658]
4 0	#cons1[1659]
4 0	#cons1[1660]
4 0	#cons1[1661]
4 0	#cons1[1662]
4 0	#cons1[1663]
4 0	#cons1[1664]
4 0	#cons1[1665]
4 0	#cons1[1666]
4 0	#cons1[1667]
4 0	#cons1[1668]
4 0	#cons1[1669]
4 0	#cons1[1670]
4 0	#cons1[1671]
4 0	#cons1[1672]
4 0	#cons1[1673]
4 0	#cons1[1674]
4 0	#cons1[1675]
4 0	#cons1[1676]
4 0	#cons1[1677]
4 0	#cons1[1678]
4 0	#cons1[1679]
4 0	#cons1[1680]
4 0	#cons1[1681]
4 0	#cons1[1682]
4 0	#cons1[1683]
4 0	#cons1[1684]
4 0	#cons1[1685]
4 0	#cons1[1686]
4 0	#cons1[1687]
4 0	#cons1[1688]
4 0	#cons1[1689]
4 0	#cons1[1690]
4 0	#cons1[1691]
4 0	#cons1[1692]
4 0	#cons1[1693]
4 0	#cons1[1694]
4 0	#cons1[1695]
4 0	#cons1[1696]
4 0	#cons1[1697]
4 0	#cons1[1698]
4 0	#cons1[1699]
4 0	#cons1[1700]
4 0	#cons1[1701]
4 0	#cons1[1702]
4 0	#cons1[1703]
4 0	#cons1[1704]
4 0	#cons1[1705]
4 0	#cons1[1706]
4 0	#cons1[1707]
4 0	#cons1[1708]
4 0	#cons1[1709]
4 0	#cons1[1710]
4 0	#cons1[1711]
4 0	#cons1[1712]
4 0	#cons1[1713]
4 0	#cons1[1714]
4 0	#cons1[1715]
4 0	#cons1[1716]
4 0	#cons1[1717]
4 0	#cons1[1718]
4 0	#cons1[1719]
4 0	#cons1[1720]
4 0	#cons1[1721]
4 0	#cons1[1722]
4 0	#cons1[1723]
4 0	#cons1[1724]
4 0	#cons1[1725]
4 0	#cons1[1726]
4 0	#cons1[1727]
4 0	#cons1[1728]
4 0	#cons1[1729]
4 0	#cons1[1730]
4 0	#cons1[1731]
4 0	#cons1[1732]
4 0	#cons1[1733]
4 0	#cons1[1734]
4 0	#cons1[1735]
4 0	#cons1[1736]
4 0	#cons1[1737]
4 0	#cons1[1738]
4 0	#cons1[1739]
4 0	#cons1[1740]
4 0	#cons1[1741]
4 0	#cons1[1742]
4 0	#cons1[1743]
4 0	#cons1[1744]
4 0	#cons1[1745]
4 0	#cons1[1746]
4 0	#cons1[1747]
4 0	#cons1[1748]
4 0	#cons1[1749]
4 0	#cons1[1750]
4 0	#cons1[1751]
4 0	#cons1[1752]
4 0	#cons1[1753]
4 0	#cons1[1754]
4 0	#cons1[1755]
4 0	#cons1[1756]
4 0	#cons1[1757]
4 0	#cons1[1758]
4 0	#cons1[1759]
4 0	#cons1[1760]
4 0	#cons1[1761]
4 0	#cons1[1762]
4 0	#cons1[1763]
4 0	#cons1[1764]
4 0	#cons1[1765]
4 0	#cons1[1766]
4 0	#cons1[1767]
4 0	#cons1[1768]
4 0	#cons1[1769]
4 0	#cons1[1770]
4 0	#cons1[1771]
4 0	#cons1[1772]
4 0	#cons1[1773]
4 0	#cons1[1774]
4 0	#cons1[1775]
4 0	#cons1[1776]
4 0	#cons1[1777]
4 0	#cons1[1778]
4 0	#cons1[1779]
4 0	#cons1[1780]
4 0	#cons1[1781]
4 0	#cons1[1782]
4 0	#cons1[1783]
4 0	#cons1[1784]
4 0	#cons1[1785]
4 0	#cons1[1786]
4 0	#cons1[1787]
4 0	#cons1[1788]
4 0	#cons1[1789]
4 0	#cons1[1790]
4 0	#cons1[1791]
4 0	#cons1[1792]
4 0	#cons1[1793]
4 0	#cons1[1794]
4 0	#cons1[1795]
4 0	#cons1[1796]
4 0	#cons1[1797]
4 0	#cons1[1798]
4 0	#cons1[1799]
4 0	#cons1[1800]
4 0	#cons1[1801]
4 0	#cons1[1802]
4 0	#cons1[1803]
4 0	#cons1[1804]
4 0	#cons1[1805]
4 0	#cons1[1806]
4 0	#cons1[1807]
4 0	#cons1[1808]
4 0	#cons1[1809]
4 0	#cons1[1810]
4 0	#cons1[1811]
4 0	#cons1[1812]
4 0	#cons1[1813]
4 0	#cons1[1814]
4 0	#cons1[1815]
4 0	#cons1[1816]
4 0	#cons1[1817]
4 0	#cons1[1818]
4 0	#cons1[1819]
4 0	#cons1[1820]
4 0	#cons1[1821]
4 0	#cons1[1822]
4 0	#cons1[1823]
4 0	#cons1[1824]
4 0	#cons1[1825]
4 0	#cons1[1826]
4 0	#cons1[1827]
4 0	#cons1[1828]
4 0	#cons1[1829]
4 0	#cons1[1830]
4 0	#cons1[1831]
4 0	#cons1[1832]
4 0	#cons1[1833]
4 0	#cons1[1834]
4 0	#cons1[1835]
4 0	#cons1[1836]
4 0	#cons1[1837]
4 0	#cons1[1838]
4 0	#cons1[1839]
4 0	#cons1[1840]
4 0	#cons1[1841]
4 0	#cons1[1842]
4 0	#cons1[1843]
4 0	#cons1[1844]
4 0	#cons1[1845]
4 0	#cons1[1846]
4 0	#cons1[1847]
4 0	#cons1[1848]
4 0	#cons1[1849]
4 0	#cons1[1850]
4 0	#cons1[1851]
4 0	#cons1[1852]
4 0	#cons1[1853]
4 0	#cons1[1854]
4 0	#cons1[1855]
4 0	#cons1[1856]
4 0	#cons1[1857]
4 0	#cons1[1858]
4 0	#cons1[1859]
4 0	#cons1[1860]
4 0	#cons1[1861]
4 0	#cons1[1862]
4 0	#cons1[1863]
4 0	#cons1[1864]
4 0	#cons1[1865]
4 0	#cons1[1866]
4 0	#cons1[1867]
4 0	#cons1[1868]
4 0	#cons1[1869]
4 0	#cons1[1870]
4 0	#cons1[1871]
4 0	#cons1[1872]
4 0	#cons1[1873]
4 0	#cons1[1874]
4 0	#cons1[1875]
4 0	#cons1[1876]
4 0	#cons1[1877]
4 0	#cons1[1878]
4 0	#cons1[1879]
4 0	#cons1[1880]
4 0	#cons1[1881]
4 0	#cons1[1882]
4 0	#cons1[1883]
4 0	#cons1[1884]
4 0	#cons1[1885]
4 0	#cons1[1886]
4 0	#cons1[1887]
4 0	#cons1[1888]
4 0	#cons1[1889]
4 0	#cons1[1890]
4 0	#cons1[1891]
4 0	#cons1[1892]
4 0	#cons1[1893]
4 0	#cons1[1894]
4 0	#cons1[1895]
4 0	#cons1[1896]
4 0	#cons1[1897]
4 0	#cons1[1898]
4 0	#cons1[1899]
4 0	#cons1[1900]
4 0	#cons1[1901]
4 0	#cons1[1902]
4 0	#cons1[1903]
4 0	#cons1[1904]
4 0	#cons1[1905]
4 0	#cons1[1906]
4 0	#cons1[1907]
4 0	#cons1[1908]
4 0	#cons1[1909]
4 0	#cons1[1910]
4 0	#cons1[1911]
4 0	#cons1[1912]
4 0	#cons1[1913]
4 0	#cons1[1914]
4 0	#cons1[1915]
4 0	#cons1[1916]
4 0	#cons1[1917]
4 0	#cons1[1918]
4 0	#cons1[1919]
4 0	#cons1[1920]
4 0	#cons1[1921]
4 0	#cons1[1922]
4 0	#cons1[1923]
4 0	#cons1[1924]
4 0	#cons1[1925]
4 0	#cons1[1926]
4 0	#cons1[1927]
4 0	#cons1[1928]
4 0	#cons1[1929]
4 0	#cons1[1930]
4 0	#cons1[1931]
4 0	#cons1[1932]
4 0	#cons1[1933]
4 0	#cons1[1934]
4 0	#cons1[1935]
4 0	#cons1[1936]
4 0	#cons1[1937]
4 0	#cons1[1938]
4 0	#cons1[1939]
4 0	#cons1[1940]
4 0	#cons1[1941]
4 0	#cons1[1942]
4 0	#cons1[1943]
4 0	#cons1[1944]
4 0	#cons1[1945]
4 0	#cons1[1946]
4 0	#cons1[1947]
4 0	#cons1[1948]
4 0	#cons1[1949]
4 0	#cons1[1950]
4 0	#cons1[1951]
4 0	#cons1[1952]
4 0	#cons1[1953]
4 0	#cons1[1954]
4 0	#cons1[1955]
4 0	#cons1[1956]
4 0	#cons1[1957]
4 0	#cons1[1958]
4 0	#cons1[1959]
4 0	#cons1[1960]
4 0	#cons1[1961]
4 0	#cons1[1962]
4 0	#cons1[1963]
4 0	#cons1[1964]
4 0	#cons1[1965]
4 0	#cons1[1966]
4 0	#cons1[1967]
4 0	#cons1[1968]
4 0	#cons1[1969]
4 0	#cons1[1970]
4 0	#cons1[1971]
4 0	#cons1[1972]
4 0	#cons1[1973]
4 0	#cons1[1974]
4 0	#cons1[1975]
4 0	#cons1[1976]
4 0	#cons1[1977]
4 0	#cons1[1978]
4 0	#cons1[1979]
4 0	#cons1[1980]
4 0	#cons1[1981]
4 0	#cons1[1982]
4 0	#cons1[1983]
4 0	#cons1[1984]
4 0	#cons1[1985]
4 0	#cons1[1986]
4 0	#cons1[1987]
4 0	#cons1[1988]
4 0	#cons1[1989]
4 0	#cons1[1990]
4 0	#cons1[1991]
4 0	#cons1[1992]
4 0	#cons1[1993]
4 0	#cons1[1994]
4 0	#cons1[1995]
4 0	#cons1[1996]
4 0	#cons1[1997]
4 0	#cons1[1998]
4 0	#cons1[1999]
4 0	#cons1[2000]
4 0	#cons1[2001]
4 0	#cons1[2002]
4 0	#cons1[2003]
4 0	#cons1[2004]
4 0	#cons1[2005]
4 0	#cons1[2006]
4 0	#cons1[2007]
4 0	#cons1[2008]
4 0	#cons1[2009]
4 0	#cons1[2010]
4 0	#cons1[2011]
4 0	#cons1[2012]
4 0	#cons1[2013]
4 0	#cons1[2014]
4 0	#cons1[2015]
4 0	#cons1[2016]
4 0	#cons1[2017]
4 0	#cons1[2018]
4 0	#cons1[2019]
4 0	#cons1[2020]
4 0	#cons1[2021]
4 0	#cons1[2022]
4 0	#cons1[2023]
4 0	#cons1[2024]
4 0	#cons1[2025]
4 0	#cons1[2026]
4 0	#cons1[2027]
4 0	#cons1[2028]
4 0	#cons1[2029]
4 0	#cons1[2030]
4 0	#cons1[2031]
4 0	#cons1[2032]
4 0	#cons1[2033]
4 0	#cons1[2034]
4 0	#cons1[2035]
4 0	#cons1[2036]
4 0	#cons1[2037]
4 0	#cons1[2038]
4 0	#cons1[2039]
4 0	#cons1[2040]
4 0	#cons1[2041]
4 0	#cons1[2042]
4 0	#cons1[2043]
4 0	#cons1[2044]
4 0	#cons1[2045]
4 0	#cons1[2046]
4 0	#cons1[2047]
4 0	#cons1[2048]
4 0	#cons1[2049]
4 0	#cons1[2050]
4 0	#cons1[2051]
4 0	#cons1[2052]
4 0	#cons1[2053]
4 0	#cons1[2054]
4 0	#cons1[2055]
4 0	#cons1[2056]
4 0	#cons1[2057]
4 0	#cons1[2058]
4 0	#cons1[2059]
4 0	#cons1[2060]
4 0	#cons1[2061]
4 0	#cons1[2062]
4 0	#cons1[2063]
4 0	#cons1[2064]
4 0	#cons1[2065]
4 0	#cons1[2066]
4 0	#cons1[2067]
4 0	#cons1[2068]
4 0	#cons1[2069]
4 0	#cons1[2070]
4 0	#cons1[2071]
4 0	#cons1[2072]
4 0	#cons1[2073]
4 0	#cons1[2074]
4 0	#cons1[2075]
4 0	#cons1[2076]
4 0	#cons1[2077]
4 0	#cons1[2078]
4 0	#cons1[2079]
4 0	#cons1[2080]
4 0	#cons1[2081]
4 0	#cons1[2082]
4 0	#cons1[2083]
4 0	#cons1[2084]
4 0	#cons1[2085]
4 0	#cons1[2086]
4 0	#cons1[2087]
4 0	#cons1[2088]
4 0	#cons1[2089]
4 0	#cons1[2090]
4 0	#cons1[2091]
4 0	#cons1[2092]
4 0	#cons1[2093]
4 0	#cons1[2094]
4 0	#cons1[2095]
4 0	#cons1[2096]
4 0	#cons1[2097]
4 0	#cons1[2098]
4 0	#cons1[2099]
4 0	#cons1[2100]
4 0	#cons1[2101]
4 0	#cons1[2102]
4 0	#cons1[2103]
4 0	#cons1[2104]
4 0	#cons1[2105]
4 0	#cons1[2106]
4 0	#cons1[2107]
4 0	#cons1[2108]
4 0	#cons1[2109]
4 0	#cons1[2110]
4 0	#cons1[2111]
4 0	#cons1[2112]
4 0	#cons1[2113]
4 0	#cons1[2114]
4 0	#cons1[2115]
4 0	#cons1[2116]
4 0	#cons1[2117]
4 0	#cons1[2118]
4 0	#cons1[2119]
4 0	#cons1[2120]
4 0	#cons1[2121]
4 0	#cons1[2122]
4 0	#cons1[2123]
4 0	#cons1[2124]
4 0	#cons1[2125]
4 0	#cons1[2126]
4 0	#cons1[2127]
4 0	#cons1[2128]
4 0	#cons1[2129]
4 0	#cons1[2130]
4 0	#cons1[2131]
4 0	#cons1[2132]
4 0	#cons1[2133]
4 0	#cons1[2134]
4 0	#cons1[2135]
4 0	#cons1[2136]
4 0	#cons1[2137]
4 0	#cons1[2138]
4 0	#cons1[2139]
4 0	#cons1[2140]
4 0	#cons1[2141]
4 0	#cons1[2142]
4 0	#cons1[2143]
4 0	#cons1[2144]
4 0	#cons1[2145]
4 0	#cons1[2146]
4 0	#cons1[2147]
4 0	#cons1[2148]
4 0	#cons1[2149]
4 0	#cons1[2150]
4 0	#cons1[2151]
4 0	#cons1[2152]
4 0	#cons1[2153]
4 0	#cons1[2154]
4 0	#cons1[2155]
4 0	#cons1[2156]
4 0	#cons1[2157]
4 0	#cons1[2158]
4 0	#cons1[2159]
4 0	#cons1[2160]
4 0	#cons1[2161]
4 0	#cons1[2162]
4 0	#cons1[2163]
4 0	#cons1[2164]
4 0	#cons1[2165]
4 0	#cons1[2166]
4 0	#cons1[2167]
4 0	#cons1[2168]
4 0	#cons1[2169]
4 0	#cons1[2170]
4 0	#cons1[2171]
4 0	#cons1[2172]
4 0	#cons1[2173]
4 0	#cons1[2174]
4 0	#cons1[2175]
4 0	#cons1[2176]
4 0	#cons1[2177]
4 0	#cons1[2178]
4 0	#cons1[2179]
4 0	#cons1[2180]
4 0	#cons1[2181]
4 0	#cons1[2182]
4 0	#cons1[2183]
4 0	#cons1[2184]
4 0	#cons1[2185]
4 0	#cons1[2186]
4 0	#cons1[2187]
4 0	#cons1[2188]
4 0	#cons1[2189]
4 0	#cons1[2190]
4 0	#cons1[2191]
4 0	#cons1[2192]
4 0	#cons1[2193]
4 0	#cons1[2194]
4 0	#cons1[2195]
4 0	#cons1[2196]
4 0	#cons1[2197]
4 0	#cons1[2198]
4 0	#cons1[2199]
4 0	#cons1[2200]
4 0	#cons1[2201]
4 0	#cons1[2202]
4 0	#cons1[2203]
4 0	#cons1[2204]
4 0	#cons1[2205]
4 0	#cons1[2206]
4 0	#cons1[2207]
4 0	#cons1[2208]
4 0	#cons1[2209]
4 0	#cons1[2210]
4 0	#cons1[2211]
4 0	#cons1[2212]
4 0	#cons1[2213]
4 0	#cons1[2214]
4 0	#cons1[2215]
4 0	#cons1[2216]
4 0	#cons1[2217]
4 0	#cons1[2218]
4 0	#cons1[2219]
4 0	#cons1[2220]
4 0	#cons1[2221]
4 0	#cons1[2222]
4 0	#cons1[2223]
4 0	#cons1[2224]
4 0	#cons1[2225]
4 0	#cons1[2226]
4 0	#cons1[2227]
4 0	#cons1[2228]
4 0	#cons1[2229]
4 0	#cons1[2230]
4 0	#cons1[2231]
4 0	#cons1[2232]
4 0	#cons1[2233]
4 0	#cons1[2234]
4 0	#cons1[2235]
4 0	#cons1[2236]
4 0	#cons1[2237]
4 0	#cons1[2238]
4 0	#cons1[2239]
4 0	#cons1[2240]
4 0	#cons1[2241]
4 0	#cons1[2242]
4 0	#cons1[2243]
4 0	#cons1[2244]
4 0	#cons1[2245]
4 0	#cons1[2246]
4 0	#cons1[2247]
4 0	#cons1[2248]
4 0	#cons1[2249]
4 0	#cons1[2250]
4 0	#cons1[2251]
4 0	#cons1[2252]
4 0	#cons1[2253]
4 0	#cons1[2254]
4 0	#cons1[2255]
4 0	#cons1[2256]
4 0	#cons1[2257]
4 0	#cons1[2258]
4 0	#cons1[2259]
4 0	#cons1[2260]
4 0	#cons1[2261]
4 0	#cons1[2262]
4 0	#cons1[2263]
4 0	#cons1[2264]
4 0	#cons1[2265]
4 0	#cons1[2266]
4 0	#cons1[2267]
4 0	#cons1[2268]
4 0	#cons1[2269]
4 0	#cons1[2270]
4 0	#cons1[2271]
4 0	#cons1[2272]
4 0	#cons1[2273]
4 0	#cons1[2274]
4 0	#cons1[2275]
4 0	#cons1[2276]
4 0	#cons1[2277]
4 0	#cons1[2278]
4 0	#cons1[2279]
4 0	#cons1[2280]
4 0	#cons1[2281]
4 0	#cons1[2282]
4 0	#cons1[2283]
4 0	#cons1[2284]
4 0	#cons1[2285]
4 0	#cons1[2286]
4 0	#cons1[2287]
4 0	#cons1[2288]
4 0	#cons1[2289]
4 0	#cons1[2290]
4 0	#cons1[2291]
4 0	#cons1[2292]
4 0	#cons1[2293]
4 0	#cons1[2294]
4 0	#cons1[2295]
4 0	#cons1[2296]
4 0	#cons1[2297]
4 0	#cons1[2298]
4 0	#cons1[2299]
4 0	#cons1[2300]
4 0	#cons1[2301]
4 0	#cons1[2302]
4 0	#cons1[2303]
4 0	#cons1[2304]
4 0	#cons1[2305]
4 0	#cons1[2306]
4 0	#cons1[2307]
4 0	#cons1[2308]
4 0	#cons1[2309]
4 0	#cons1[2310]
4 0	#cons1[2311]
4 0	#cons1[2312]
4 0	#cons1[2313]
4 0	#cons1[2314]
4 0	#cons1[2315]
4 0	#cons1[2316]
4 0	#cons1[2317]
4 0	#cons1[2318]
4 0	#cons1[2319]
4 0	#cons1[2320]
4 0	#cons1[2321]
4 0	#cons1[2322]
4 0	#cons1[2323]
4 0	#cons1[2324]
4 0	#cons1[2325]
4 0	#cons1[2326]
4 0	#cons1[2327]
4 0	#cons1[2328]
4 0	#cons1[2329]
4 0	#cons1[2330]
4 0	#cons1[2331]
4 0	#cons1[2332]
4 0	#cons1[2333]
4 0	#cons1[2334]
4 0	#cons1[2335]
4 0	#cons1[2336]
4 0	#cons1[2337]
4 0	#cons1[2338]
4 0	#cons1[2339]
4 0	#cons1[2340]
4 0	#cons1[2341]
4 0	#cons1[2342]
4 0	#cons1[2343]
4 0	#cons1[2344]
4 0	#cons1[2345]
4 0	#cons1[2346]
4 0	#cons1[2347]
4 0	#cons1[2348]
4 0	#cons1[2349]
4 0	#cons1[2350]
4 0	#cons1[2351]
4 0	#cons1[2352]
4 0	#cons1[2353]
4 0	#cons1[2354]
4 0	#cons1[2355]
4 0	#cons1[2356]
4 0	#cons1[2357]
4 0	#cons1[2358]
4 0	#cons1[2359]
4 0	#cons1[2360]
4 0	#cons1[2361]
4 0	#cons1[2362]
4 0	#cons1[2363]
4 0	#cons1[2364]
4 0	#cons1[2365]
4 0	#cons1[2366]
4 0	#cons1[2367]
4 0	#cons1[2368]
4 0	#cons1[2369]
4 0	#cons1[2370]
4 0	#cons1[2371]
4 0	#cons1[2372]
4 0	#cons1[2373]
4 0	#cons1[2374]
4 0	#cons1[2375]
4 0	#cons1[2376]
4 0	#cons1[2377]
4 0	#cons1[2378]
4 0	#cons1[2379]
4 0	#cons1[2380]
4 0	#cons1[2381]
4 0	#cons1[2382]
4 0	#cons1[2383]
4 0	#cons1[2384]
4 0	#cons1[2385]
4 0	#cons1[2386]
4 0	#cons1[2387]
4 0	#cons1[2388]
4 0	#cons1[2389]
4 0	#cons1[2390]
4 0	#cons1[2391]
4 0	#cons1[2392]
4 0	#cons1[2393]
4 0	#cons1[2394]
4 0	#cons1[2395]
4 0	#cons1[2396]
4 0	#cons1[2397]
4 0	#cons1[2398]
4 0	#cons1[2399]
4 0	#cons1[2400]
4 0	#cons1[2401]
4 0	#cons1[2402]
4 0	#cons1[2403]
4 0	#cons1[2404]
4 0	#cons1[2405]
4 0	#cons1[2406]
4 0	#cons1[2407]
4 0	#cons1[2408]
4 0	#cons1[2409]
4 0	#cons1[2410]
4 0	#cons1[2411]
4 0	#cons1[2412]
4 0	#cons1[2413]
4 0	#cons1[2414]
4 0	#cons1[2415]
4 0	#cons1[2416]
4 0	#cons1[2417]
4 0	#cons1[2418]
4 0	#cons1[2419]
4 0	#cons1[2420]
4 0	#cons1[2421]
4 0	#cons1[2422]
4 0	#cons1[2423]
4 0	#cons1[2424]
4 0	#cons1[2425]
4 0	#cons1[2426]
4 0	#cons1[2427]
4 0	#cons1[2428]
4 0	#cons1[2429]
4 0	#cons1[2430]
4 0	#cons1[2431]
4 0	#cons1[2432]
4 0	#cons1[2433]
4 0	#cons1[2434]
4 0	#cons1[2435]
4 0	#cons1[2436]
4 0	#cons1[2437]
4 0	#cons1[2438]
4 0	#cons1[2439]
4 0	#cons1[2440]
4 0	#cons1[2441]
4 0	#cons1[2442]
4 0	#cons1[2443]
4 0	#cons1[2444]
4 0	#cons1[2445]
4 0	#cons1[2446]
4 0	#cons1[2447]
4 0	#cons1[2448]
4 0	#cons1[2449]
4 0	#cons1[2450]
4 0	#cons1[2451]
4 0	#cons1[2452]
4 0	#cons1[2453]
4 0	#cons1[2454]
4 0	#cons1[2455]
4 0	#cons1[2456]
4 0	#cons1[2457]
4 0	#cons1[2458]
4 0	#cons1[2459]
4 0	#cons1[2460]
4 0	#cons1[2461]
4 0	#cons1[2462]
4 0	#cons1[2463]
4 0	#cons1[2464]
4 0	#cons1[2465]
4 0	#cons1[2466]
4 0	#cons1[2467]
4 0	#cons1[2468]
4 0	#cons1[2469]
4 0	#cons1[2470]
4 0	#cons1[2471]
4 0	#cons1[2472]
4 0	#cons1[2473]
4 0	#cons1[2474]
4 0	#cons1[2475]
4 0	#cons1[2476]
4 0	#cons1[2477]
4 0	#cons1[2478]
4 0	#cons1[2479]
4 0	#cons1[2480]
4 0	#cons1[2481]
4 0	#cons1[2482]
4 0	#cons1[2483]
4 0	#cons1[2484]
4 0	#cons1[2485]
4 0	#cons1[2486]
4 0	#cons1[2487]
4 0	#cons1[2488]
4 0	#cons1[2489]
4 0	#cons1[2490]
4 0	#cons1[2491]
4 0	#cons1[2492]
4 0	#cons1[2493]
4 0	#cons1[2494]
4 0	#cons1[2495]
4 0	#cons1[2496]
4 0	#cons1[2497]
4 0	#cons1[2498]
4 0	#cons1[2499]
4 0	#cons1[2500]
b	#5000 bounds (on variables)
3	#x[1]
3	#x[2]
3	#x[3]
3	#x[4]
3	#x[5]
3	#x[6]
3	#x[7]
3	#x[8]
3	#x[9]
3	#x[10]
3	#x[11]
3	#x[12]
3	#x[13]
3	#x[14]
3	#x[15]
3	#x[16]
3	#x[17]
3	#x[18]
3	#x[19]
3	#x[20]
3	#x[21]
3	#x[22]
3	#x[23]
3	#x[24]
3	#x[25]
3	#x[26]
3	#x[27]
3	#x[28]
3	#x[29]
3	#x[30]
3	#x[31]
3	#x[32]
3	#x[33]
3	#x[34]
3	#x[35]
3	#x[36]
3	#x[37]
3	#x[38]
3	#x[39]
3	#x[40]
3	#x[41]
3	#x[42]
3	#x[43]
3	#x[44]
3	#x[45]
3	#x[46]
3	#x[47]
3	#x[48]
3	#x[49]
3	#x[50]
3	#x[51]
3	#x[52]
3	#x[53]
3	#x[54]
3	#x[55]
3	#x[56]
3	#x[57]
3	#x[58]
3	#x[59]
3	#x[60]
3	#x[61]
3	#x[62]
3	#x[63]
3	#x[64]
3	#x[65]
3	#x[66]
3	#x[67]
3	#x[68]
3	#x[69]
3	#x[70]
3	#x[71]
3	#x[72]
3	#x[73]
3	#x[74]
3	#x[75]
3	#x[76]
3	#x[77]
3	#x[78]
3	#x[79]
3	#x[80]
3	#x[81]
3	#x[82]
3	#x[83]
3	#x[84]
3	#x[85]
3	#x[86]
3	#x[87]
3	#x[88]
3	#x[89]
3	#x[90]
3	#x[91]
3	#x[92]
3	#x[93]
3	#x[94]
3	#x[95]
3	#x[96]
3	#x[97]
3	#x[98]
3	#x[99]
3	#x[100]
3	#x[101]
3	#x[102]
3	#x[103]
3	#x[104]
3	#x[105]
3	#x[106]
3	#x[107]
3	#x[108]
3	#x[109]
3	#x[110]
3	#x[111]
3	#x[112]
3	#x[113]
3	#x[114]
3	#x[115]
3	#x[116]
3	#x[117]
3	#x[118]
3	#x[119]
3	#x[120]
3	#x[121]
3	#x[122]
3	#x[123]
3	#x[124]
3	#x[125]
3	#x[126]
3	#x[127]
3	#x[128]
3	#x[129]
3	#x[130]
3	#x[131]
3	#x[132]
3	#x[133]
3	#x[134]
3	#x[135]
3	#x[136]
3	#x[137]
3	#x[138]
3	#x[139]
3	#x[140]
3	#x[141]
3	#x[142]
3	#x[143]
3	#x[144]
3	#x[145]
3	#x[146]
3	#x[147]
3	#x[148]
3	#x[149]
3	#x[150]
3	#x[151]
3	#x[152]
3	#x[153]
3	#x[154]
3	#x[155]
3	#x[156]
3	#x[157]
3	#x[158]
3	#x[159]
3	#x[160]
3	#x[161]
3	#x[162]
3	#x[163]
3	#x[164]
3	#x[165]
3	#x[166]
3	#x[167]
3	#x[168]
3	#x[169]
3	#x[170]
3	#x[171]
3	#x[172]
3	#x[173]
3	#x[174]
3	#x[175]
3	#x[176]
3	#x[177]
3	#x[178]
3	#x[179]
3	#x[180]
3	#x[181]
3	#x[182]
3	#x[183]
3	#x[184]
3	#x[185]
3	#x[186]
3	#x[187]
3	#x[188]
3	#x[189]
3	#x[190]
3	#x[191]
3	#x[192]
3	#x[193]
3	#x[194]
3	#x[195]
3	#x[196]
3	#x[197]
3	#x[198]
3	#x[199]
3	#x[200]
3	#x[201]
3	#x[202]
3	#x[203]
3	#x[204]
3	#x[205]
3	#x[206]
3	#x[207]
3	#x[208]
3	#x[209]
3	#x[210]
3	#x[211]
3	#x[212]
3	#x[213]
3	#x[214]
3	#x[215]
3	#x[216]
3	#x[217]
3	#x[218]
3	#x[219]
3	#x[220]
3	#x[221]
3	#x[222]
3	#x[223]
3	#x[224]
3	#x[225]
3	#x[226]
3	#x[227]
3	#x[228]
3	#x[229]
3	#x[230]
3	#x[231]
3	#x[232]
3	#x[233]
3	#x[234]
3	#x[235]
3	#x[236]
3	#x[237]
3	#x[238]
3	#x[239]
3	#x[240]
3	#x[241]
3	#x[242]
3	#x[243]
3	#x[244]
3	#x[245]
3	#x[246]
3	#x[247]
3	#x[248]
3	#x[249]
3	#x[250]
3	#x[251]
3	#x[252]
3	#x[253]
3	#x[254]
3	#x[255]
3	#x[256]
3	#x[257]
3	#x[258]
3	#x[259]
3	#x[260]
3	#x[261]
3	#x[262]
3	#x[263]
3	#x[264]
3	#x[265]
3	#x[266]
3	#x[267]
3	#x[268]
3	#x[269]
3	#x[270]
3	#x[271]
3	#x[272]
3	#x[273]
3	#x[274]
3	#x[275]
3	#x[276]
3	#x[277]
3	#x[278]
3	#x[279]
3	#x[280]
3	#x[281]
3	#x[282]
3	#x[283]
3	#x[284]
3	#x[285]
3	#x[286]
3	#x[287]
3	#x[288]
3	#x[289]
3	#x[290]
3	#x[291]
3	#x[292]
3	#x[293]
3	#x[294]
3	#x[295]
3	#x[296]
3	#x[297]
3	#x[298]
3	#x[299]
3	#x[300]
3	#x[301]
3	#x[302]
3	#x[303]
3	#x[304]
3	#x[305]
3	#x[306]
3	#x[307]
3	#x[308]
3	#x[309]
3	#x[310]
3	#x[311]
3	#x[312]
3	#x[313]
3	#x[314]
3	#x[315]
3	#x[316]
3	#x[317]
3	#x[318]
3	#x[319]
3	#x[320]
3	#x[321]
3	#x[322]
3	#x[323]
3	#x[324]
3	#x[325]
3	#x[326]
3	#x[327]
3	#x[328]
3	#x[329]
3	#x[330]
3	#x[331]
3	#x[332]
3	#x[333]
3	#x[334]
3	#x[335]
3	#x[336]
3	#x[337]
3	#x[338]
3	#x[339]
3	#x[340]
3	#x[341]
3	#x[342]
3	#x[343]
3	#x[344]
3	#x[345]
3	#x[346]
3	#x[347]
3	#x[348]
3	#x[349]
3	#x[350]
3	#x[351]
3	#x[352]
3	#x[353]
3	#x[354]
3	#x[355]
3	#x[356]
3	#x[357]
3	#x[358]
3	#x[359]
3	#x[360]
3	#x[361]
3	#x[362]
3	#x[363]
3	#x[364]
3	#x[365]
3	#x[366]
3	#x[367]
3	#x[368]
3	#x[369]
3	#x[370]
3	#x[371]
3	#x[372]
3	#x[373]
3	#x[374]
3	#x[375]
3	#x[376]
3	#x[377]
3	#x[378]
3	#x[379]
3	#x[380]
3	#x[381]
3	#x[382]
3	#x[383]
3	#x[384]
3	#x[385]
3	#x[386]
3	#x[387]
3	#x[388]
3	#x[389]
3	#x[390]
3	#x[391]
3	#x[392]
3	#x[393]
3	#x[394]
3	#x[395]
3	#x[396]
3	#x[397]
3	#x[398]
3	#x[399]
3	#x[400]
3	#x[401]
3	#x[402]
3	#x[403]
3	#x[404]
3	#x[405]
3	#x[406]
3	#x[407]
3	#x[408]
3	#x[409]
3	#x[410]
3	#x[411]
3	#x[412]
3	#x[413]
3	#x[414]
3	#x[415]
3	#x[416]
3	#x[417]
3	#x[418]
3	#x[419]
3	#x[420]
3	#x[421]
3	#x[422]
3	#x[423]
3	#x[424]
3	#x[425]
3	#x[426]
3	#x[427]
3	#x[428]
3	#x[429]
3	#x[430]
3	#x[431]
3	#x[432]
3	#x[433]
3	#x[434]
3	#x[435]
3	#x[436]
3	#x[437]
3	#x[438]
3	#x[439]
3	#x[440]
3	#x[441]
3	#x[442]
3	#x[443]
3	#x[444]
3	#x[445]
3	#x[446]
3	#x[447]
3	#x[448]
3	#x[449]
3	#x[450]
3	#x[451]
3	#x[452]
3	#x[453]
3	#x[454]
3	#x[455]
3	#x[456]
3	#x[457]
3	#x[458]
3	#x[459]
3	#x[460]
3	#x[461]
3	#x[462]
3	#x[463]
3	#x[464]
3	#x[465]
3	#x[466]
3	#x[467]
3	#x[468]
3	#x[469]
3	#x[470]
3	#x[471]
3	#x[472]
3	#x[473]
3	#x[474]
3	#x[475]
3	#x[476]
3	#x[477]
3	#x[478]
3	#x[479]
3	#x[480]
3	#x[481]
3	#x[482]
3	#x[483]
3	#x[484]
3	#x[485]
3	#x[486]
3	#x[487]
3	#x[488]
3	#x[489]
3	#x[490]
3	#x[491]
3	#x[492]
3	#x[493]
3	#x[494]
3	#x[495]
3	#x[496]
3	#x[497]
3	#x[498]
3	#x[499]
3	#x[500]
3	#x[501]
3	#x[502]
3	#x[503]
3	#x[504]
3	#x[505]
3	#x[506]
3	#x[507]
3	#x[508]
3	#x[509]
3	#x[510]
3	#x[511]
3	#x[512]
3	#x[513]
3	#x[514]
3	#x[515]
3	#x[516]
3	#x[517]
3	#x[518]
3	#x[519]
3	#x[520]
3	#x[521]
3	#x[522]
3	#x[523]
3	#x[524]
3	#x[525]
3	#x[526]
3	#x[527]
3	#x[528]
3	#x[529]
3	#x[530]
3	#x[531]
3	#x[532]
3	#x[533]
3	#x[534]
3	#x[535]
3	#x[536]
3	#x[537]
3	#x[538]
3	#x[539]
3	#x[540]
3	#x[541]
3	#x[542]
3	#x[543]
3	#x[544]
3	#x[545]
3	#x[546]
3	#x[547]
3	#x[548]
3	#x[549]
3	#x[550]
3	#x[551]
3	#x[552]
3	#x[553]
3	#x[554]
3	#x[555]
3	#x[556]
3	#x[557]
3	#x[558]
3	#x[559]
3	#x[560]
3	#x[561]
3	#x[562]
3	#x[563]
3	#x[564]
3	#x[565]
3	#x[566]
3	#x[567]
3	#x[568]
3	#x[569]
3	#x[570]
3	#x[571]
3	#x[572]
3	#x[573]
3	#x[574]
3	#x[575]
3	#x[576]
3	#x[577]
3	#x[578]
3	#x[579]
3	#x[580]
3	#x[581]
3	#x[582]
3	#x[583]
3	#x[584]
3	#x[585]
3	#x[586]
3	#x[587]
3	#x[588]
3	#x[589]
3	#x[590]
3	#x[591]
3	#x[592]
3	#x[593]
3	#x[594]
3	#x[595]
3	#x[596]
3	#x[597]
3	#x[598]
3	#x[599]
3	#x[600]
3	#x[601]
3	#x[602]
3	#x[603]
3	#x[604]
3	#x[605]
3	#x[606]
3	#x[607]
3	#x[608]
3	#x[609]
3	#x[610]
3	#x[611]
3	#x[612]
3	#x[613]
3	#x[614]
3	#x[615]
3	#x[616]
3	#x[617]
3	#x[618]
3	#x[619]
3	#x[620]
3	#x[621]
3	#x[622]
3	#x[623]
3	#x[624]
3	#x[625]
3	#x[626]
3	#x[627]
3	#x[628]
3	#x[629]
3	#x[630]
3	#x[631]
3	#x[632]
3	#x[633]
3	#x[634]
3	#x[635]
3	#x[636]
3	#x[637]
3	#x[638]
3	#x[639]
3	#x[640]
3	#x[641]
3	#x[642]
3	#x[643]
3	#x[644]
3	#x[645]
3	#x[646]
3	#x[647]
3	#x[648]
3	#x[649]
3	#x[650]
3	#x[651]
3	#x[652]
3	#x[653]
3	#x[654]
3	#x[655]
3	#x[656]
3	#x[657]
3	#x[658]
3	#x[659]
3	#x[660]
3	#x[661]
3	#x[662]
3	#x[663]
3	#x[664]
3	#x[665]
3	#x[666]
3	#x[667]
3	#x[668]
3	#x[669]
3	#x[670]
3	#x[671]
3	#x[672]
3	#x[673]
3	#x[674]
3	#x[675]
3	#x[676]
3	#x[677]
3	#x[678]
3	#x[679]
3	#x[680]
3	#x[681]
3	#x[682]
3	#x[683]
3	#x[684]
3	#x[685]
3	#x[686]
3	#x[687]
3	#x[688]
3	#x[689]
3	#x[690]
3	#x[691]
3	#x[692]
3	#x[693]
3	#x[694]
3	#x[695]
3	#x[696]
3	#x[697]
3	#x[698]
3	#x[699]
3	#x[700]
3	#x[701]
3	#x[702]
3	#x[703]
3	#x[704]
3	#x[705]
3	#x[706]
3	#x[707]
3	#x[708]
3	#x[709]
3	#x[710]
3	#x[711]
3	#x[712]
3	#x[713]
3	#x[714]
3	#x[715]
3	#x[716]
3	#x[717]
3	#x[718]
3	#x[719]
3	#x[720]
3	#x[721]
3	#x[722]
3	#x[723]
3	#x[724]
3	#x[725]
3	#x[726]
3	#x[727]
3	#x[728]
3	#x[729]
3	#x[730]
3	#x[731]
3	#x[732]
3	#x[733]
3	#x[734]
3	#x[735]
3	#x[736]
3	#x[737]
3	#x[738]
3	#x[739]
3	#x[740]
3	#x[741]
3	#x[742]
3	#x[743]
3	#x[744]
3	#x[745]
3	#x[746]
3	#x[747]
3	#x[748]
3	#x[749]
3	#x[750]
3	#x[751]
3	#x[752]
3	#x[753]
3	#x[754]
3	#x[755]
3	#x[756]
3	#x[757]
3	#x[758]
3	#x[759]
3	#x[760]
3	#x[761]
3	#x[762]
3	#x[763]
3	#x[764]
3	#x[765]
3	#x[766]
3	#x[767]
3	#x[768]
3	#x[769]
3	#x[770]
3	#x[771]
3	#x[772]
3	#x[773]
3	#x[774]
3	#x[775]
3	#x[776]
3	#x[777]
3	#x[778]
3	#x[779]
3	#x[780]
3	#x[781]
3	#x[782]
3	#x[783]
3	#x[784]
3	#x[785]
3	#x[786]
3	#x[787]
3	#x[788]
3	#x[789]
3	#x[790]
3	#x[791]
3	#x[792]
3	#x[793]
3	#x[794]
3	#x[795]
3	#x[796]
3	#x[797]
3	#x[798]
3	#x[799]
3	#x[800]
3	#x[801]
3	#x[802]
3	#x[803]
3	#x[804]
3	#x[805]
3	#x[806]
3	#x[807]
3	#x[808]
3	#x[809]
3	#x[810]
3	#x[811]
3	#x[812]
3	#x[813]
3	#x[814]
3	#x[815]
3	#x[816]
3	#x[817]
3	#x[818]
3	#x[819]
3	#x[820]
3	#x[821]
3	#x[822]
3	#x[823]
3	#x[824]
3	#x[825]
3	#x[826]
3	#x[827]
3	#x[828]
3	#x[829]
3	#x[830]
3	#x[831]
3	#x[832]
3	#x[833]
3	#x[834]
3	#x[835]
3	#x[836]
3	#x[837]
3	#x[838]
3	#x[839]
3	#x[840]
3	#x[841]
3	#x[842]
3	#x[843]
3	#x[844]
3	#x[845]
3	#x[846]
3	#x[847]
3	#x[848]
3	#x[849]
3	#x[850]
3	#x[851]
3	#x[852]
3	#x[853]
3	#x[854]
3	#x[855]
3	#x[856]
3	#x[857]
3	#x[858]
3	#x[859]
3	#x[860]
3	#x[861]
3	#x[862]
3	#x[863]
3	#x[864]
3	#x[865]
3	#x[866]
3	#x[867]
3	#x[868]
3	#x[869]
3	#x[870]
3	#x[871]
3	#x[872]
3	#x[873]
3	#x[874]
3	#x[875]
3	#x[876]
3	#x[877]
3	#x[878]
3	#x[879]
3	#x[880]
3	#x[881]
3	#x[882]
3	#x[883]
3	#x[884]
3	#x[885]
3	#x[886]
3	#x[887]
3	#x[888]
3	#x[889]
3	#x[890]
3	#x[891]
3	#x[892]
3	#x[893]
3	#x[894]
3	#x[895]
3	#x[896]
3	#x[897]
3	#x[898]
3	#x[899]
3	#x[900]
3	#x[901]
3	#x[902]
3	#x[903]
3	#x[904]
3	#x[905]
3	#x[906]
3	#x[907]
3	#x[908]
3	#x[909]
3	#x[910]
3	#x[911]
3	#x[912]
3	#x[913]
3	#x[914]
3	#x[915]
3	#x[916]
3	#x[917]
3	#x[918]
3	#x[919]
3	#x[920]
3	#x[921]
3	#x[922]
3	#x[923]
3	#x[924]
3	#x[925]
3	#x[926]
3	#x[927]
3	#x[928]
3	#x[929]
3	#x[930]
3	#x[931]
3	#x[932]
3	#x[933]
3	#x[934]
3	#x[935]
3	#x[936]
3	#x[937]
3	#x[938]
3	#x[939]
3	#x[940]
3	#x[941]
3	#x[942]
3	#x[943]
3	#x[944]
3	#x[945]
3	#x[946]
3	#x[947]
3	#x[948]
3	#x[949]
3	#x[950]
3	#x[951]
3	#x[952]
3	#x[953]
3	#x[954]
3	#x[955]
3	#x[956]
3	#x[957]
3	#x[958]
3	#x[959]
3	#x[960]
3	#x[961]
3	#x[962]
3	#x[963]
3	#x[964]
3	#x[965]
3	#x[966]
3	#x[967]
3	#x[968]
3	#x[969]
3	#x[970]
3	#x[971]
3	#x[972]
3	#x[973]
3	#x[974]
3	#x[975]
3	#x[976]
3	#x[977]
3	#x[978]
3	#x[979]
3	#x[980]
3	#x[981]
3	#x[982]
3	#x[983]
3	#x[984]
3	#x[985]
3	#x[986]
3	#x[987]
3	#x[988]
3	#x[989]
3	#x[990]
3	#x[991]
3	#x[992]
3	#x[993]
3	#x[994]
3	#x[995]
3	#x[996]
3	#x[997]
3	#x[998]
3	#x[999]
3	#x[1000]
3	#x[1001]
3	#x[1002]
3	#x[1003]
3	#x[1004]
3	#x[1005]
3	#x[1006]
3	#x[1007]
3	#x[1008]
3	#x[1009]
3	#x[1010]
3	#x[1011]
3	#x[1012]
3	#x[1013]
3	#x[1014]
3	#x[1015]
3	#x[1016]
3	#x[1017]
3	#x[1018]
3	#x[1019]
3	#x[1020]
3	#x[1021]
3	#x[1022]
3	#x[1023]
3	#x[1024]
3	#x[1025]
3	#x[1026]
3	#x[1027]
3	#x[1028]
3	#x[1029]
3	#x[1030]
3	#x[1031]
3	#x[1032]
3	#x[1033]
3	#x[1034]
3	#x[1035]
3	#x[1036]
3	#x[1037]
3	#x[1038]
3	#x[1039]
3	#x[1040]
3	#x[1041]
3	#x[1042]
3	#x[1043]
3	#x[1044]
3	#x[1045]
3	#x[1046]
3	#x[1047]
3	#x[1048]
3	#x[1049]
3	#x[1050]
3	#x[1051]
3	#x[1052]
3	#x[1053]
3	#x[1054]
3	#x[1055]
3	#x[1056]
3	#x[1057]
3	#x[1058]
3	#x[1059]
3	#x[1060]
3	#x[1061]
3	#x[1062]
3	#x[1063]
3	#x[1064]
3	#x[1065]
3	#x[1066]
3	#x[1067]
3	#x[1068]
3	#x[1069]
3	#x[1070]
3	#x[1071]
3	#x[1072]
3	#x[1073]
3	#x[1074]
3	#x[1075]
3	#x[1076]
3	#x[1077]
3	#x[1078]
3	#x[1079]
3	#x[1080]
3	#x[1081]
3	#x[1082]
3	#x[1083]
3	#x[1084]
3	#x[1085]
3	#x[1086]
3	#x[1087]
3	#x[1088]
3	#x[1089]
3	#x[1090]
3	#x[1091]
3	#x[1092]
3	#x[1093]
3	#x[1094]
3	#x[1095]
3	#x[1096]
3	#x[1097]
3	#x[1098]
3	#x[1099]
3	#x[1100]
3	#x[1101]
3	#x[1102]
3	#x[1103]
3	#x[1104]
3	#x[1105]
3	#x[1106]
3	#x[1107]
3	#x[1108]
3	#x[1109]
3	#x[1110]
3	#x[1111]
3	#x[1112]
3	#x[1113]
3	#x[1114]
3	#x[1115]
3	#x[1116]
3	#x[1117]
3	#x[1118]
3	#x[1119]
3	#x[1120]
3	#x[1121]
3	#x[1122]
3	#x[1123]
3	#x[1124]
3	#x[1125]
3	#x[1126]
3	#x[1127]
3	#x[1128]
3	#x[1129]
3	#x[1130]
3	#x[1131]
3	#x[1132]
3	#x[1133]
3	#x[1134]
3	#x[1135]
3	#x[1136]
3	#x[1137]
3	#x[1138]
3	#x[1139]
3	#x[1140]
3	#x[1141]
3	#x[1142]
3	#x[1143]
3	#x[1144]
3	#x[1145]
3	#x[1146]
3	#x[1147]
3	#x[1148]
3	#x[1149]
3	#x[1150]
3	#x[1151]
3	#x[1152]
3	#x[1153]
3	#x[1154]
3	#x[1155]
3	#x[1156]
3	#x[1157]
3	#x[1158]
3	#x[1159]
3	#x[1160]
3	#x[1161]
3	#x[1162]
3	#x[1163]
3	#x[1164]
3	#x[1165]
3	#x[1166]
3	#x[1167]
3	#x[1168]
3	#x[1169]
3	#x[1170]
3	#x[1171]
3	#x[1172]
3	#x[1173]
3	#x[1174]
3	#x[1175]
3	#x[1176]
3	#x[1177]
3	#x[1178]
3	#x[1179]
3	#x[1180]
3	#x[1181]
3	#x[1182]
3	#x[1183]
3	#x[1184]
3	#x[1185]
3	#x[1186]
3	#x[1187]
3	#x[1188]
3	#x[1189]
3	#x[1190]
3	#x[1191]
3	#x[1192]
3	#x[1193]
3	#x[1194]
3	#x[1195]
3	#x[1196]
3	#x[1197]
3	#x[1198]
3	#x[1199]
3	#x[1200]
3	#x[1201]
3	#x[1202]
3	#x[1203]
3	#x[1204]
3	#x[1205]
3	#x[1206]
3	#x[1207]
3	#x[1208]
3	#x[1209]
3	#x[1210]
3	#x[1211]
3	#x[1212]
3	#x[1213]
3	#x[1214]
3	#x[1215]
3	#x[1216]
3	#x[1217]
3	#x[1218]
3	#x[1219]
3	#x[1220]
3	#x[1221]
3	#x[1222]
3	#x[1223]
3	#x[1224]
3	#x[1225]
3	#x[1226]
3	#x[1227]
3	#x[1228]
3	#x[1229]
3	#x[1230]
3	#x[1231]
3	#x[1232]
3	#x[1233]
3	#x[1234]
3	#x[1235]
3	#x[1236]
3	#x[1237]
3	#x[1238]
3	#x[1239]
3	#x[1240]
3	#x[1241]
3	#x[1242]
3	#x[1243]
3	#x[1244]
3	#x[1245]
3	#x[1246]
3	#x[1247]
3	#x[1248]
3	#x[1249]
3	#x[1250]
3	#x[1251]
3	#x[1252]
3	#x[1253]
3	#x[1254]
3	#x[1255]
3	#x[1256]
3	#x[1257]
3	#x[1258]
3	#x[1259]
3	#x[1260]
3	#x[1261]
3	#x[1262]
3	#x[1263]
3	#x[1264]
3	#x[1265]
3	#x[1266]
3	#x[1267]
3	#x[1268]
3	#x[1269]
3	#x[1270]
3	#x[1271]
3	#x[1272]
3	#x[1273]
3	#x[1274]
3	#x[1275]
3	#x[1276]
3	#x[1277]
3	#x[1278]
3	#x[1279]
3	#x[1280]
3	#x[1281]
3	#x[1282]
3	#x[1283]
3	#x[1284]
3	#x[1285]
3	#x[1286]
3	#x[1287]
3	#x[1288]
3	#x[1289]
3	#x[1290]
3	#x[1291]
3	#x[1292]
3	#x[1293]
3	#x[1294]
3	#x[1295]
3	#x[1296]
3	#x[1297]
3	#x[1298]
3	#x[1299]
3	#x[1300]
3	#x[1301]
3	#x[1302]
3	#x[1303]
3	#x[1304]
3	#x[1305]
3	#x[1306]
3	#x[1307]
3	#x[1308]
3	#x[1309]
3	#x[1310]
3	#x[1311]
3	#x[1312]
3	#x[1313]
3	#x[1314]
3	#x[1315]
3	#x[1316]
3	#x[1317]
3	#x[1318]
3	#x[1319]
3	#x[1320]
3	#x[1321]
3	#x[1322]
3	#x[1323]
3	#x[1324]
3	#x[1325]
3	#x[1326]
3	#x[1327]
3	#x[1328]
3	#x[1329]
3	#x[1330]
3	#x[1331]
3	#x[1332]
3	#x[1333]
3	#x[1334]
3	#x[1335]
3	#x[1336]
3	#x[1337]
3	#x[1338]
3	#x[1339]
3	#x[1340]
3	#x[1341]
3	#x[1342]
3	#x[1343]
3	#x[1344]
3	#x[1345]
3	#x[1346]
3	#x[1347]
3	#x[1348]
3	#x[1349]
3	#x[1350]
3	#x[1351]
3	#x[1352]
3	#x[1353]
3	#x[1354]
3	#x[1355]
3	#x[1356]
3	#x[1357]
3	#x[1358]
3	#x[1359]
3	#x[1360]
3	#x[1361]
3	#x[1362]
3	#x[1363]
3	#x[1364]
3	#x[1365]
3	#x[1366]
3	#x[1367]
3	#x[1368]
3	#x[1369]
3	#x[1370]
3	#x[1371]
3	#x[1372]
3	#x[1373]
3	#x[1374]
3	#x[1375]
3	#x[1376]
3	#x[1377]
3	#x[1378]
3	#x[1379]
3	#x[1380]
3	#x[1381]
3	#x[1382]
3	#x[1383]
3	#x[1384]
3	#x[1385]
3	#x[1386]
3	#x[1387]
3	#x[1388]
3	#x[1389]
3	#x[1390]
3	#x[1391]
3	#x[1392]
3	#x[1393]
3	#x[1394]
3	#x[1395]
3	#x[1396]
3	#x[1397]
3	#x[1398]
3	#x[1399]
3	#x[1400]
3	#x[1401]
3	#x[1402]
3	#x[1403]
3	#x[1404]
3	#x[1405]
3	#x[1406]
3	#x[1407]
3	#x[1408]
3	#x[1409]
3	#x[1410]
3	#x[1411]
3	#x[1412]
3	#x[1413]
3	#x[1414]
3	#x[1415]
3	#x[1416]
3	#x[1417]
3	#x[1418]
3	#x[1419]
3	#x[1420]
3	#x[1421]
3	#x[1422]
3	#x[1423]
3	#x[1424]
3	#x[1425]
3	#x[1426]
3	#x[1427]
3	#x[1428]
3	#x[1429]
3	#x[1430]
3	#x[1431]
3	#x[1432]
3	#x[1433]
3	#x[1434]
3	#x[1435]
3	#x[1436]
3	#x[1437]
3	#x[1438]
3	#x[1439]
3	#x[1440]
3	#x[1441]
3	#x[1442]
3	#x[1443]
3	#x[1444]
3	#x[1445]
3	#x[1446]
3	#x[1447]
3	#x[1448]
3	#x[1449]
3	#x[1450]
3	#x[1451]
3	#x[1452]
3	#x[1453]
3	#x[1454]
3	#x[1455]
3	#x[1456]
3	#x[1457]
3	#x[1458]
3	#x[1459]
3	#x[1460]
3	#x[1461]
3	#x[1462]
3	#x[1463]
3	#x[1464]
3	#x[1465]
3	#x[1466]
3	#x[1467]
3	#x[1468]
3	#x[1469]
3	#x[1470]
3	#x[1471]
3	#x[1472]
3	#x[1473]
3	#x[1474]
3	#x[1475]
3	#x[1476]
3	#x[1477]
3	#x[1478]
3	#x[1479]
3	#x[1480]
3	#x[1481]
3	#x[1482]
3	#x[1483]
3	#x[1484]
3	#x[1485]
3	#x[1486]
3	#x[1487]
3	#x[1488]
3	#x[1489]
3	#x[1490]
3	#x[1491]
3	#x[1492]
3	#x[1493]
3	#x[1494]
3	#x[1495]
3	#x[1496]
3	#x[1497]
3	#x[1498]
3	#x[1499]
3	#x[1500]
3	#x[1501]
3	#x[1502]
3	#x[1503]
3	#x[1504]
3	#x[1505]
3	#x[1506]
3	#x[1507]
3	#x[1508]
3	#x[1509]
3	#x[1510]
3	#x[1511]
3	#x[1512]
3	#x[1513]
3	#x[1514]
3	#x[1515]
3	#x[1516]
3	#x[1517]
3	#x[1518]
3	#x[1519]
3	#x[1520]
3	#x[1521]
3	#x[1522]
3	#x[1523]
3	#x[1524]
3	#x[1525]
3	#x[1526]
3	#x[1527]
3	#x[1528]
3	#x[1529]
3	#x[1530]
3	#x[1531]
3	#x[1532]
3	#x[1533]
3	#x[1534]
3	#x[1535]
3	#x[1536]
3	#x[1537]
3	#x[1538]
3	#x[1539]
3	#x[1540]
3	#x[1541]
3	#x[1542]
3	#x[1543]
3	#x[1544]
3	#x[1545]
3	#x[1546]
3	#x[1547]
3	#x[1548]
3	#x[1549]
3	#x[1550]
3	#x[1551]
3	#x[1552]
3	#x[1553]
3	#x[1554]
3	#x[1555]
3	#x[1556]
3	#x[1557]
3	#x[1558]
3	#x[1559]
3	#x[1560]
3	#x[1561]
3	#x[1562]
3	#x[1563]
3	#x[1564]
3	#x[1565]
3	#x[1566]
3	#x[1567]
3	#x[1568]
3	#x[1569]
3	#x[1570]
3	#x[1571]
3	#x[1572]
3	#x[1573]
3	#x[1574]
3	#x[1575]
3	#x[1576]
3	#x[1577]
3	#x[1578]
3	#x[1579]
3	#x[1580]
3	#x[1581]
3	#x[1582]
3	#x[1583]
3	#x[1584]
3	#x[1585]
3	#x[1586]
3	#x[1587]
3	#x[1588]
3	#x[1589]
3	#x[1590]
3	#x[1591]
3	#x[1592]
3	#x[1593]
3	#x[1594]
3	#x[1595]
3	#x[1596]
3	#x[1597]
3	#x[1598]
3	#x[1599]
3	#x[1600]
3	#x[1601]
3	#x[1602]
3	#x[1603]
3	#x[1604]
3	#x[1605]
3	#x[1606]
3	#x[1607]
3	#x[1608]
3	#x[1609]
3	#x[1610]
3	#x[1611]
3	#x[1612]
3	#x[1613]
3	#x[1614]
3	#x[1615]
3	#x[1616]
3	#x[1617]
3	#x[1618]
3	#x[1619]
3	#x[1620]
3	#x[1621]
3	#x[1622]
3	#x[1623]
3	#x[1624]
3	#x[1625]
3	#x[1626]
3	#x[1627]
3	#x[1628]
3	#x[1629]
3	#x[1630]
3	#x[1631]
3	#x[1632]
3	#x[1633]
3	#x[1634]
3	#x[1635]
3	#x[1636]
3	#x[1637]
3	#x[1638]
3	#x[1639]
3	#x[1640]
3	#x[1641]
3	#x[1642]
3	#x[1643]
3	#x[1644]
3	#x[1645]
3	#x[1646]
3	#x[1647]
3	#x[1648]
3	#x[1649]
3	#x[1650]
3	#x[1651]
3	#x[1652]
3	#x[1653]
3	#x[1654]
3	#x[1655]
3	#x[1656]
3	#x[1657]
3	#x[1658]
3	#x[1659]
3	#x[1660]
3	#x[1661]
3	#x[1662]
3	#x[1663]
3	#x[1664]
3	#x[1665]
3	#x[1666]
3	#x[1667]
3	#x[1668]
3	#x[1669]
3	#x[1670]
3	#x[1671]
3	#x[1672]
3	#x[1673]
3	#x[1674]
3	#x[1675]
3	#x[1676]
3	#x[1677]
3	#x[1678]
3	#x[1679]
3	#x[1680]
3	#x[1681]
3	#x[1682]
3	#x[1683]
3	#x[1684]
3	#x[1685]
3	#x[1686]
3	#x[1687]
3	#x[1688]
3	#x[1689]
3	#x[1690]
3	#x[1691]
3	#x[1692]
3	#x[1693]
3	#x[1694]
3	#x[1695]
3	#x[1696]
3	#x[1697]
3	#x[1698]
3	#x[1699]
3	#x[1700]
3	#x[1701]
3	#x[1702]
3	#x[1703]
3	#x[1704]
3	#x[1705]
3	#x[1706]
3	#x[1707]
3	#x[1708]
3	#x[1709]
3	#x[1710]
3	#x[1711]
3	#x[1712]
3	#x[1713]
3	#x[1714]
3	#x[1715]
3	#x[1716]
3	#x[1717]
3	#x[1718]
3	#x[1719]
3	#x[1720]
3	#x[1721]
3	#x[1722]
3	#x[1723]
3	#x[1724]
3	#x[1725]
3	#x[1726]
3	#x[1727]
3	#x[1728]
3	#x[1729]
3	#x[1730]
3	#x[1731]
3	#x[1732]
3	#x[1733]
3	#x[1734]
3	#x[1735]
3	#x[1736]
3	#x[1737]
3	#x[1738]
3	#x[1739]
3	#x[1740]
3	#x[1741]
3	#x[1742]
3	#x[1743]
3	#x[1744]
3	#x[1745]
3	#x[1746]
3	#x[1747]
3	#x[1748]
3	#x[1749]
3	#x[1750]
3	#x[1751]
3	#x[1752]
3	#x[1753]
3	#x[1754]
3	#x[1755]
3	#x[1756]
3	#x[1757]
3	#x[1758]
3	#x[1759]
3	#x[1760]
3	#x[1761]
3	#x[1762]
3	#x[1763]
3	#x[1764]
3	#x[1765]
3	#x[1766]
3	#x[1767]
3	#x[1768]
3	#x[1769]
3	#x[1770]
3	#x[1771]
3	#x[1772]
3	#x[1773]
3	#x[1774]
3	#x[1775]
3	#x[1776]
3	#x[1777]
3	#x[1778]
3	#x[1779]
3	#x[1780]
3	#x[1781]
3	#x[1782]
3	#x[1783]
3	#x[1784]
3	#x[1785]
3	#x[1786]
3	#x[1787]
3	#x[1788]
3	#x[1789]
3	#x[1790]
3	#x[1791]
3	#x[1792]
3	#x[1793]
3	#x[1794]
3	#x[1795]
3	#x[1796]
3	#x[1797]
3	#x[1798]
3	#x[1799]
3	#x[1800]
3	#x[1801]
3	#x[1802]
3	#x[1803]
3	#x[1804]
3	#x[1805]
3	#x[1806]
3	#x[1807]
3	#x[1808]
3	#x[1809]
3	#x[1810]
3	#x[1811]
3	#x[1812]
3	#x[1813]
3	#x[1814]
3	#x[1815]
3	#x[1816]
3	#x[1817]
3	#x[1818]
3	#x[1819]
3	#x[1820]
3	#x[1821]
3	#x[1822]
3	#x[1823]
3	#x[1824]
3	#x[1825]
3	#x[1826]
3	#x[1827]
3	#x[1828]
3	#x[1829]
3	#x[1830]
3	#x[1831]
3	#x[1832]
3	#x[1833]
3	#x[1834]
3	#x[1835]
3	#x[1836]
3	#x[1837]
3	#x[1838]
3	#x[1839]
3	#x[1840]
3	#x[1841]
3	#x[1842]
3	#x[1843]
3	#x[1844]
3	#x[1845]
3	#x[1846]
3	#x[1847]
3	#x[1848]
3	#x[1849]
3	#x[1850]
3	#x[1851]
3	#x[1852]
3	#x[1853]
3	#x[1854]
3	#x[1855]
3	#x[1856]
3	#x[1857]
3	#x[1858]
3	#x[1859]
3	#x[1860]
3	#x[1861]
3	#x[1862]
3	#x[1863]
3	#x[1864]
3	#x[1865]
3	#x[1866]
3	#x[1867]
3	#x[1868]
3	#x[1869]
3	#x[1870]
3	#x[1871]
3	#x[1872]
3	#x[1873]
3	#x[1874]
3	#x[1875]
3	#x[1876]
3	#x[1877]
3	#x[1878]
3	#x[1879]
3	#x[1880]
3	#x[1881]
3	#x[1882]
3	#x[1883]
3	#x[1884]
3	#x[1885]
3	#x[1886]
3	#x[1887]
3	#x[1888]
3	#x[1889]
3	#x[1890]
3	#x[1891]
3	#x[1892]
3	#x[1893]
3	#x[1894]
3	#x[1895]
3	#x[1896]
3	#x[1897]
3	#x[1898]
3	#x[1899]
3	#x[1900]
3	#x[1901]
3	#x[1902]
3	#x[1903]
3	#x[1904]
3	#x[1905]
3	#x[1906]
3	#x[1907]
3	#x[1908]
3	#x[1909]
3	#x[1910]
3	#x[1911]
3	#x[1912]
3	#x[1913]
3	#x[1914]
3	#x[1915]
3	#x[1916]
3	#x[1917]
3	#x[1918]
3	#x[1919]
3	#x[1920]
3	#x[1921]
3	#x[1922]
3	#x[1923]
3	#x[1924]
3	#x[1925]
3	#x[1926]
3	#x[1927]
3	#x[1928]
3	#x[1929]
3	#x[1930]
3	#x[1931]
3	#x[1932]
3	#x[1933]
3	#x[1934]
3	#x[1935]
3	#x[1936]
3	#x[1937]
3	#x[1938]
3	#x[1939]
3	#x[1940]
3	#x[1941]
3	#x[1942]
3	#x[1943]
3	#x[1944]
3	#x[1945]
3	#x[1946]
3	#x[1947]
3	#x[1948]
3	#x[1949]
3	#x[1950]
3	#x[1951]
3	#x[1952]
3	#x[1953]
3	#x[1954]
3	#x[1955]
3	#x[1956]
3	#x[1957]
3	#x[1958]
3	#x[1959]
3	#x[1960]
3	#x[1961]
3	#x[1962]
3	#x[1963]
3	#x[1964]
3	#x[1965]
3	#x[1966]
3	#x[1967]
3	#x[1968]
3	#x[1969]
3	#x[1970]
3	#x[1971]
3	#x[1972]
3	#x[1973]
3	#x[1974]
3	#x[1975]
3	#x[1976]
3	#x[1977]
3	#x[1978]
3	#x[1979]
3	#x[1980]
3	#x[1981]
3	#x[1982]
3	#x[1983]
3	#x[1984]
3	#x[1985]
3	#x[1986]
3	#x[1987]
3	#x[1988]
3	#x[1989]
3	#x[1990]
3	#x[1991]
3	#x[1992]
3	#x[1993]
3	#x[1994]
3	#x[1995]
3	#x[1996]
3	#x[1997]
3	#x[1998]
3	#x[1999]
3	#x[2000]
3	#x[2001]
3	#x[2002]
3	#x[2003]
3	#x[2004]
3	#x[2005]
3	#x[2006]
3	#x[2007]
3	#x[2008]
3	#x[2009]
3	#x[2010]
3	#x[2011]
3	#x[2012]
3	#x[2013]
3	#x[2014]
3	#x[2015]
3	#x[2016]
3	#x[2017]
3	#x[2018]
3	#x[2019]
3	#x[2020]
3	#x[2021]
3	#x[2022]
3	#x[2023]
3	#x[2024]
3	#x[2025]
3	#x[2026]
3	#x[2027]
3	#x[2028]
3	#x[2029]
3	#x[2030]
3	#x[2031]
3	#x[2032]
3	#x[2033]
3	#x[2034]
3	#x[2035]
3	#x[2036]
3	#x[2037]
3	#x[2038]
3	#x[2039]
3	#x[2040]
3	#x[2041]
3	#x[2042]
3	#x[2043]
3	#x[2044]
3	#x[2045]
3	#x[2046]
3	#x[2047]
3	#x[2048]
3	#x[2049]
3	#x[2050]
3	#x[2051]
3	#x[2052]
3	#x[2053]
3	#x[2054]
3	#x[2055]
3	#x[2056]
3	#x[2057]
3	#x[2058]
3	#x[2059]
3	#x[2060]
3	#x[2061]
3	#x[2062]
3	#x[2063]
3	#x[2064]
3	#x[2065]
3	#x[2066]
3	#x[2067]
3	#x[2068]
3	#x[2069]
3	#x[2070]
3	#x[2071]
3	#x[2072]
3	#x[2073]
3	#x[2074]
3	#x[2075]
3	#x[2076]
3	#x[2077]
3	#x[2078]
3	#x[2079]
3	#x[2080]
3	#x[2081]
3	#x[2082]
3	#x[2083]
3	#x[2084]
3	#x[2085]
3	#x[2086]
3	#x[2087]
3	#x[2088]
3	#x[2089]
3	#x[2090]
3	#x[2091]
3	#x[2092]
3	#x[2093]
3	#x[2094]
3	#x[2095]
3	#x[2096]
3	#x[2097]
3	#x[2098]
3	#x[2099]
3	#x[2100]
3	#x[2101]
3	#x[2102]
3	#x[2103]
3	#x[2104]
3	#x[2105]
3	#x[2106]
3	#x[2107]
3	#x[2108]
3	#x[2109]
3	#x[2110]
3	#x[2111]
3	#x[2112]
3	#x[2113]
3	#x[2114]
3	#x[2115]
3	#x[2116]
3	#x[2117]
3	#x[2118]
3	#x[2119]
3	#x[2120]
3	#x[2121]
3	#x[2122]
3	#x[2123]
3	#x[2124]
3	#x[2125]
3	#x[2126]
3	#x[2127]
3	#x[2128]
3	#x[2129]
3	#x[2130]
3	#x[2131]
3	#x[2132]
3	#x[2133]
3	#x[2134]
3	#x[2135]
3	#x[2136]
3	#x[2137]
3	#x[2138]
3	#x[2139]
3	#x[2140]
3	#x[2141]
3	#x[2142]
3	#x[2143]
3	#x[2144]
3	#x[2145]
3	#x[2146]
3	#x[2147]
3	#x[2148]
3	#x[2149]
3	#x[2150]
3	#x[2151]
3	#x[2152]
3	#x[2153]
3	#x[2154]
3	#x[2155]
3	#x[2156]
3	#x[2157]
3	#x[2158]
3	#x[2159]
3	#x[2160]
3	#x[2161]
3	#x[2162]
3	#x[2163]
3	#x[2164]
3	#x[2165]
3	#x[2166]
3	#x[2167]
3	#x[2168]
3	#x[2169]
3	#x[2170]
3	#x[2171]
3	#x[2172]
3	#x[2173]
3	#x[2174]
3	#x[2175]
3	#x[2176]
3	#x[2177]
3	#x[2178]
3	#x[2179]
3	#x[2180]
3	#x[2181]
3	#x[2182]
3	#x[2183]
3	#x[2184]
3	#x[2185]
3	#x[2186]
3	#x[2187]
3	#x[2188]
3	#x[2189]
3	#x[2190]
3	#x[2191]
3	#x[2192]
3	#x[2193]
3	#x[2194]
3	#x[2195]
3	#x[2196]
3	#x[2197]
3	#x[2198]
3	#x[2199]
3	#x[2200]
3	#x[2201]
3	#x[2202]
3	#x[2203]
3	#x[2204]
3	#x[2205]
3	#x[2206]
3	#x[2207]
3	#x[2208]
3	#x[2209]
3	#x[2210]
3	#x[2211]
3	#x[2212]
3	#x[2213]
3	#x[2214]
3	#x[2215]
3	#x[2216]
3	#x[2217]
3	#x[2218]
3	#x[2219]
3	#x[2220]
3	#x[2221]
3	#x[2222]
3	#x[2223]
3	#x[2224]
3	#x[2225]
3	#x[2226]
3	#x[2227]
3	#x[2228]
3	#x[2229]
3	#x[2230]
3	#x[2231]
3	#x[2232]
3	#x[2233]
3	#x[2234]
3	#x[2235]
3	#x[2236]
3	#x[2237]
3	#x[2238]
3	#x[2239]
3	#x[2240]
3	#x[2241]
3	#x[2242]
3	#x[2243]
3	#x[2244]
3	#x[2245]
3	#x[2246]
3	#x[2247]
3	#x[2248]
3	#x[2249]
3	#x[2250]
3	#x[2251]
3	#x[2252]
3	#x[2253]
3	#x[2254]
3	#x[2255]
3	#x[2256]
3	#x[2257]
3	#x[2258]
3	#x[2259]
3	#x[2260]
3	#x[2261]
3	#x[2262]
3	#x[2263]
3	#x[2264]
3	#x[2265]
3	#x[2266]
3	#x[2267]
3	#x[2268]
3	#x[2269]
3	#x[2270]
3	#x[2271]
3	#x[2272]
3	#x[2273]
3	#x[2274]
3	#x[2275]
3	#x[2276]
3	#x[2277]
3	#x[2278]
3	#x[2279]
3	#x[2280]
3	#x[2281]
3	#x[2282]
3	#x[2283]
3	#x[2284]
3	#x[2285]
3	#x[2286]
3	#x[2287]
3	#x[2288]
3	#x[2289]
3	#x[2290]
3	#x[2291]
3	#x[2292]
3	#x[2293]
3	#x[2294]
3	#x[2295]
3	#x[2296]
3	#x[2297]
3	#x[2298]
3	#x[2299]
3	#x[2300]
3	#x[2301]
3	#x[2302]
3	#x[2303]
3	#x[2304]
3	#x[2305]
3	#x[2306]
3	#x[2307]
3	#x[2308]
3	#x[2309]
3	#x[2310]
3	#x[2311]
3	#x[2312]
3	#x[2313]
3	#x[2314]
3	#x[2315]
3	#x[2316]
3	#x[2317]
3	#x[2318]
3	#x[2319]
3	#x[2320]
3	#x[2321]
3	#x[2322]
3	#x[2323]
3	#x[2324]
3	#x[2325]
3	#x[2326]
3	#x[2327]
3	#x[2328]
3	#x[2329]
3	#x[2330]
3	#x[2331]
3	#x[2332]
3	#x[2333]
3	#x[2334]
3	#x[2335]
3	#x[2336]
3	#x[2337]
3	#x[2338]
3	#x[2339]
3	#x[2340]
3	#x[2341]
3	#x[2342]
3	#x[2343]
3	#x[2344]
3	#x[2345]
3	#x[2346]
3	#x[2347]
3	#x[2348]
3	#x[2349]
3	#x[2350]
3	#x[2351]
3	#x[2352]
3	#x[2353]
3	#x[2354]
3	#x[2355]
3	#x[2356]
3	#x[2357]
3	#x[2358]
3	#x[2359]
3	#x[2360]
3	#x[2361]
3	#x[2362]
3	#x[2363]
3	#x[2364]
3	#x[2365]
3	#x[2366]
3	#x[2367]
3	#x[2368]
3	#x[2369]
3	#x[2370]
3	#x[2371]
3	#x[2372]
3	#x[2373]
3	#x[2374]
3	#x[2375]
3	#x[2376]
3	#x[2377]
3	#x[2378]
3	#x[2379]
3	#x[2380]
3	#x[2381]
3	#x[2382]
3	#x[2383]
3	#x[2384]
3	#x[2385]
3	#x[2386]
3	#x[2387]
3	#x[2388]
3	#x[2389]
3	#x[2390]
3	#x[2391]
3	#x[2392]
3	#x[2393]
3	#x[2394]
3	#x[2395]
3	#x[2396]
3	#x[2397]
3	#x[2398]
3	#x[2399]
3	#x[2400]
3	#x[2401]
3	#x[2402]
3	#x[2403]
3	#x[2404]
3	#x[2405]
3	#x[2406]
3	#x[2407]
3	#x[2408]
3	#x[2409]
3	#x[2410]
3	#x[2411]
3	#x[2412]
3	#x[2413]
3	#x[2414]
3	#x[2415]
3	#x[2416]
3	#x[2417]
3	#x[2418]
3	#x[2419]
3	#x[2420]
3	#x[2421]
3	#x[2422]
3	#x[2423]
3	#x[2424]
3	#x[2425]
3	#x[2426]
3	#x[2427]
3	#x[2428]
3	#x[2429]
3	#x[2430]
3	#x[2431]
3	#x[2432]
3	#x[2433]
3	#x[2434]
3	#x[2435]
3	#x[2436]
3	#x[2437]
3	#x[2438]
3	#x[2439]
3	#x[2440]
3	#x[2441]
3	#x[2442]
3	#x[2443]
3	#x[2444]
3	#x[2445]
3	#x[2446]
3	#x[2447]
3	#x[2448]
3	#x[2449]
3	#x[2450]
3	#x[2451]
3	#x[2452]
3	#x[2453]
3	#x[2454]
3	#x[2455]
3	#x[2456]
3	#x[2457]
3	#x[2458]
3	#x[2459]
3	#x[2460]
3	#x[2461]
3	#x[2462]
3	#x[2463]
3	#x[2464]
3	#x[2465]
3	#x[2466]
3	#x[2467]
3	#x[2468]
3	#x[2469]
3	#x[2470]
3	#x[2471]
3	#x[2472]
3	#x[2473]
3	#x[2474]
3	#x[2475]
3	#x[2476]
3	#x[2477]
3	#x[2478]
3	#x[2479]
3	#x[2480]
3	#x[2481]
3	#x[2482]
3	#x[2483]
3	#x[2484]
3	#x[2485]
3	#x[2486]
3	#x[2487]
3	#x[2488]
3	#x[2489]
3	#x[2490]
3	#x[2491]
3	#x[2492]
3	#x[2493]
3	#x[2494]
3	#x[2495]
3	#x[2496]
3	#x[2497]
3	#x[2498]
3	#x[2499]
3	#x[2500]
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
3	#u[501]
3	#u[502]
3	#u[503]
3	#u[504]
3	#u[505]
3	#u[506]
3	#u[507]
3	#u[508]
3	#u[509]
3	#u[510]
3	#u[511]
3	#u[512]
3	#u[513]
3	#u[514]
3	#u[515]
3	#u[516]
3	#u[517]
3	#u[518]
3	#u[519]
3	#u[520]
3	#u[521]
3	#u[522]
3	#u[523]
3	#u[524]
3	#u[525]
3	#u[526]
3	#u[527]
3	#u[528]
3	#u[529]
3	#u[530]
3	#u[531]
3	#u[532]
3	#u[533]
3	#u[534]
3	#u[535]
3	#u[536]
3	#u[537]
3	#u[538]
3	#u[539]
3	#u[540]
3	#u[541]
3	#u[542]
3	#u[543]
3	#u[544]
3	#u[545]
3	#u[546]
3	#u[547]
3	#u[548]
3	#u[549]
3	#u[550]
3	#u[551]
3	#u[552]
3	#u[553]
3	#u[554]
3	#u[555]
3	#u[556]
3	#u[557]
3	#u[558]
3	#u[559]
3	#u[560]
3	#u[561]
3	#u[562]
3	#u[563]
3	#u[564]
3	#u[565]
3	#u[566]
3	#u[567]
3	#u[568]
3	#u[569]
3	#u[570]
3	#u[571]
3	#u[572]
3	#u[573]
3	#u[574]
3	#u[575]
3	#u[576]
3	#u[577]
3	#u[578]
3	#u[579]
3	#u[580]
3	#u[581]
3	#u[582]
3	#u[583]
3	#u[584]
3	#u[585]
3	#u[586]
3	#u[587]
3	#u[588]
3	#u[589]
3	#u[590]
3	#u[591]
3	#u[592]
3	#u[593]
3	#u[594]
3	#u[595]
3	#u[596]
3	#u[597]
3	#u[598]
3	#u[599]
3	#u[600]
3	#u[601]
3	#u[602]
3	#u[603]
3	#u[604]
3	#u[605]
3	#u[606]
3	#u[607]
3	#u[608]
3	#u[609]
3	#u[610]
3	#u[611]
3	#u[612]
3	#u[613]
3	#u[614]
3	#u[615]
3	#u[616]
3	#u[617]
3	#u[618]
3	#u[619]
3	#u[620]
3	#u[621]
3	#u[622]
3	#u[623]
3	#u[624]
3	#u[625]
3	#u[626]
3	#u[627]
3	#u[628]
3	#u[629]
3	#u[630]
3	#u[631]
3	#u[632]
3	#u[633]
3	#u[634]
3	#u[635]
3	#u[636]
3	#u[637]
3	#u[638]
3	#u[639]
3	#u[640]
3	#u[641]
3	#u[642]
3	#u[643]
3	#u[644]
3	#u[645]
3	#u[646]
3	#u[647]
3	#u[648]
3	#u[649]
3	#u[650]
3	#u[651]
3	#u[652]
3	#u[653]
3	#u[654]
3	#u[655]
3	#u[656]
3	#u[657]
3	#u[658]
3	#u[659]
3	#u[660]
3	#u[661]
3	#u[662]
3	#u[663]
3	#u[664]
3	#u[665]
3	#u[666]
3	#u[667]
3	#u[668]
3	#u[669]
3	#u[670]
3	#u[671]
3	#u[672]
3	#u[673]
3	#u[674]
3	#u[675]
3	#u[676]
3	#u[677]
3	#u[678]
3	#u[679]
3	#u[680]
3	#u[681]
3	#u[682]
3	#u[683]
3	#u[684]
3	#u[685]
3	#u[686]
3	#u[687]
3	#u[688]
3	#u[689]
3	#u[690]
3	#u[691]
3	#u[692]
3	#u[693]
3	#u[694]
3	#u[695]
3	#u[696]
3	#u[697]
3	#u[698]
3	#u[699]
3	#u[700]
3	#u[701]
3	#u[702]
3	#u[703]
3	#u[704]
3	#u[705]
3	#u[706]
3	#u[707]
3	#u[708]
3	#u[709]
3	#u[710]
3	#u[711]
3	#u[712]
3	#u[713]
3	#u[714]
3	#u[715]
3	#u[716]
3	#u[717]
3	#u[718]
3	#u[719]
3	#u[720]
3	#u[721]
3	#u[722]
3	#u[723]
3	#u[724]
3	#u[725]
3	#u[726]
3	#u[727]
3	#u[728]
3	#u[729]
3	#u[730]
3	#u[731]
3	#u[732]
3	#u[733]
3	#u[734]
3	#u[735]
3	#u[736]
3	#u[737]
3	#u[738]
3	#u[739]
3	#u[740]
3	#u[741]
3	#u[742]
3	#u[743]
3	#u[744]
3	#u[745]
3	#u[746]
3	#u[747]
3	#u[748]
3	#u[749]
3	#u[750]
3	#u[751]
3	#u[752]
3	#u[753]
3	#u[754]
3	#u[755]
3	#u[756]
3	#u[757]
3	#u[758]
3	#u[759]
3	#u[760]
3	#u[761]
3	#u[762]
3	#u[763]
3	#u[764]
3	#u[765]
3	#u[766]
3	#u[767]
3	#u[768]
3	#u[769]
3	#u[770]
3	#u[771]
3	#u[772]
3	#u[773]
3	#u[774]
3	#u[775]
3	#u[776]
3	#u[777]
3	#u[778]
3	#u[779]
3	#u[780]
3	#u[781]
3	#u[782]
3	#u[783]
3	#u[784]
3	#u[785]
3	#u[786]
3	#u[787]
3	#u[788]
3	#u[789]
3	#u[790]
3	#u[791]
3	#u[792]
3	#u[793]
3	#u[794]
3	#u[795]
3	#u[796]
3	#u[797]
3	#u[798]
3	#u[799]
3	#u[800]
3	#u[801]
3	#u[802]
3	#u[803]
3	#u[804]
3	#u[805]
3	#u[806]
3	#u[807]
3	#u[808]
3	#u[809]
3	#u[810]
3	#u[811]
3	#u[812]
3	#u[813]
3	#u[814]
3	#u[815]
3	#u[816]
3	#u[817]
3	#u[818]
3	#u[819]
3	#u[820]
3	#u[821]
3	#u[822]
3	#u[823]
3	#u[824]
3	#u[825]
3	#u[826]
3	#u[827]
3	#u[828]
3	#u[829]
3	#u[830]
3	#u[831]
3	#u[832]
3	#u[833]
3	#u[834]
3	#u[835]
3	#u[836]
3	#u[837]
3	#u[838]
3	#u[839]
3	#u[840]
3	#u[841]
3	#u[842]
3	#u[843]
3	#u[844]
3	#u[845]
3	#u[846]
3	#u[847]
3	#u[848]
3	#u[849]
3	#u[850]
3	#u[851]
3	#u[852]
3	#u[853]
3	#u[854]
3	#u[855]
3	#u[856]
3	#u[857]
3	#u[858]
3	#u[859]
3	#u[860]
3	#u[861]
3	#u[862]
3	#u[863]
3	#u[864]
3	#u[865]
3	#u[866]
3	#u[867]
3	#u[868]
3	#u[869]
3	#u[870]
3	#u[871]
3	#u[872]
3	#u[873]
3	#u[874]
3	#u[875]
3	#u[876]
3	#u[877]
3	#u[878]
3	#u[879]
3	#u[880]
3	#u[881]
3	#u[882]
3	#u[883]
3	#u[884]
3	#u[885]
3	#u[886]
3	#u[887]
3	#u[888]
3	#u[889]
3	#u[890]
3	#u[891]
3	#u[892]
3	#u[893]
3	#u[894]
3	#u[895]
3	#u[896]
3	#u[897]
3	#u[898]
3	#u[899]
3	#u[900]
3	#u[901]
3	#u[902]
3	#u[903]
3	#u[904]
3	#u[905]
3	#u[906]
3	#u[907]
3	#u[908]
3	#u[909]
3	#u[910]
3	#u[911]
3	#u[912]
3	#u[913]
3	#u[914]
3	#u[915]
3	#u[916]
3	#u[917]
3	#u[918]
3	#u[919]
3	#u[920]
3	#u[921]
3	#u[922]
3	#u[923]
3	#u[924]
3	#u[925]
3	#u[926]
3	#u[927]
3	#u[928]
3	#u[929]
3	#u[930]
3	#u[931]
3	#u[932]
3	#u[933]
3	#u[934]
3	#u[935]
3	#u[936]
3	#u[937]
3	#u[938]
3	#u[939]
3	#u[940]
3	#u[941]
3	#u[942]
3	#u[943]
3	#u[944]
3	#u[945]
3	#u[946]
3	#u[947]
3	#u[948]
3	#u[949]
3	#u[950]
3	#u[951]
3	#u[952]
3	#u[953]
3	#u[954]
3	#u[955]
3	#u[956]
3	#u[957]
3	#u[958]
3	#u[959]
3	#u[960]
3	#u[961]
3	#u[962]
3	#u[963]
3	#u[964]
3	#u[965]
3	#u[966]
3	#u[967]
3	#u[968]
3	#u[969]
3	#u[970]
3	#u[971]
3	#u[972]
3	#u[973]
3	#u[974]
3	#u[975]
3	#u[976]
3	#u[977]
3	#u[978]
3	#u[979]
3	#u[980]
3	#u[981]
3	#u[982]
3	#u[983]
3	#u[984]
3	#u[985]
3	#u[986]
3	#u[987]
3	#u[988]
3	#u[989]
3	#u[990]
3	#u[991]
3	#u[992]
3	#u[993]
3	#u[994]
3	#u[995]
3	#u[996]
3	#u[997]
3	#u[998]
3	#u[999]
3	#u[1000]
3	#u[1001]
3	#u[1002]
3	#u[1003]
3	#u[1004]
3	#u[1005]
3	#u[1006]
3	#u[1007]
3	#u[1008]
3	#u[1009]
3	#u[1010]
3	#u[1011]
3	#u[1012]
3	#u[1013]
3	#u[1014]
3	#u[1015]
3	#u[1016]
3	#u[1017]
3	#u[1018]
3	#u[1019]
3	#u[1020]
3	#u[1021]
3	#u[1022]
3	#u[1023]
3	#u[1024]
3	#u[1025]
3	#u[1026]
3	#u[1027]
3	#u[1028]
3	#u[1029]
3	#u[1030]
3	#u[1031]
3	#u[1032]
3	#u[1033]
3	#u[1034]
3	#u[1035]
3	#u[1036]
3	#u[1037]
3	#u[1038]
3	#u[1039]
3	#u[1040]
3	#u[1041]
3	#u[1042]
3	#u[1043]
3	#u[1044]
3	#u[1045]
3	#u[1046]
3	#u[1047]
3	#u[1048]
3	#u[1049]
3	#u[1050]
3	#u[1051]
3	#u[1052]
3	#u[1053]
3	#u[1054]
3	#u[1055]
3	#u[1056]
3	#u[1057]
3	#u[1058]
3	#u[1059]
3	#u[1060]
3	#u[1061]
3	#u[1062]
3	#u[1063]
3	#u[1064]
3	#u[1065]
3	#u[1066]
3	#u[1067]
3	#u[1068]
3	#u[1069]
3	#u[1070]
3	#u[1071]
3	#u[1072]
3	#u[1073]
3	#u[1074]
3	#u[1075]
3	#u[1076]
3	#u[1077]
3	#u[1078]
3	#u[1079]
3	#u[1080]
3	#u[1081]
3	#u[1082]
3	#u[1083]
3	#u[1084]
3	#u[1085]
3	#u[1086]
3	#u[1087]
3	#u[1088]
3	#u[1089]
3	#u[1090]
3	#u[1091]
3	#u[1092]
3	#u[1093]
3	#u[1094]
3	#u[1095]
3	#u[1096]
3	#u[1097]
3	#u[1098]
3	#u[1099]
3	#u[1100]
3	#u[1101]
3	#u[1102]
3	#u[1103]
3	#u[1104]
3	#u[1105]
3	#u[1106]
3	#u[1107]
3	#u[1108]
3	#u[1109]
3	#u[1110]
3	#u[1111]
3	#u[1112]
3	#u[1113]
3	#u[1114]
3	#u[1115]
3	#u[1116]
3	#u[1117]
3	#u[1118]
3	#u[1119]
3	#u[1120]
3	#u[1121]
3	#u[1122]
3	#u[1123]
3	#u[1124]
3	#u[1125]
3	#u[1126]
3	#u[1127]
3	#u[1128]
3	#u[1129]
3	#u[1130]
3	#u[1131]
3	#u[1132]
3	#u[1133]
3	#u[1134]
3	#u[1135]
3	#u[1136]
3	#u[1137]
3	#u[1138]
3	#u[1139]
3	#u[1140]
3	#u[1141]
3	#u[1142]
3	#u[1143]
3	#u[1144]
3	#u[1145]
3	#u[1146]
3	#u[1147]
3	#u[1148]
3	#u[1149]
3	#u[1150]
3	#u[1151]
3	#u[1152]
3	#u[1153]
3	#u[1154]
3	#u[1155]
3	#u[1156]
3	#u[1157]
3	#u[1158]
3	#u[1159]
3	#u[1160]
3	#u[1161]
3	#u[1162]
3	#u[1163]
3	#u[1164]
3	#u[1165]
3	#u[1166]
3	#u[1167]
3	#u[1168]
3	#u[1169]
3	#u[1170]
3	#u[1171]
3	#u[1172]
3	#u[1173]
3	#u[1174]
3	#u[1175]
3	#u[1176]
3	#u[1177]
3	#u[1178]
3	#u[1179]
3	#u[1180]
3	#u[1181]
3	#u[1182]
3	#u[1183]
3	#u[1184]
3	#u[1185]
3	#u[1186]
3	#u[1187]
3	#u[1188]
3	#u[1189]
3	#u[1190]
3	#u[1191]
3	#u[1192]
3	#u[1193]
3	#u[1194]
3	#u[1195]
3	#u[1196]
3	#u[1197]
3	#u[1198]
3	#u[1199]
3	#u[1200]
3	#u[1201]
3	#u[1202]
3	#u[1203]
3	#u[1204]
3	#u[1205]
3	#u[1206]
3	#u[1207]
3	#u[1208]
3	#u[1209]
3	#u[1210]
3	#u[1211]
3	#u[1212]
3	#u[1213]
3	#u[1214]
3	#u[1215]
3	#u[1216]
3	#u[1217]
3	#u[1218]
3	#u[1219]
3	#u[1220]
3	#u[1221]
3	#u[1222]
3	#u[1223]
3	#u[1224]
3	#u[1225]
3	#u[1226]
3	#u[1227]
3	#u[1228]
3	#u[1229]
3	#u[1230]
3	#u[1231]
3	#u[1232]
3	#u[1233]
3	#u[1234]
3	#u[1235]
3	#u[1236]
3	#u[1237]
3	#u[1238]
3	#u[1239]
3	#u[1240]
3	#u[1241]
3	#u[1242]
3	#u[1243]
3	#u[1244]
3	#u[1245]
3	#u[1246]
3	#u[1247]
3	#u[1248]
3	#u[1249]
3	#u[1250]
3	#u[1251]
3	#u[1252]
3	#u[1253]
3	#u[1254]
3	#u[1255]
3	#u[1256]
3	#u[1257]
3	#u[1258]
3	#u[1259]
3	#u[1260]
3	#u[1261]
3	#u[1262]
3	#u[1263]
3	#u[1264]
3	#u[1265]
3	#u[1266]
3	#u[1267]
3	#u[1268]
3	#u[1269]
3	#u[1270]
3	#u[1271]
3	#u[1272]
3	#u[1273]
3	#u[1274]
3	#u[1275]
3	#u[1276]
3	#u[1277]
3	#u[1278]
3	#u[1279]
3	#u[1280]
3	#u[1281]
3	#u[1282]
3	#u[1283]
3	#u[1284]
3	#u[1285]
3	#u[1286]
3	#u[1287]
3	#u[1288]
3	#u[1289]
3	#u[1290]
3	#u[1291]
3	#u[1292]
3	#u[1293]
3	#u[1294]
3	#u[1295]
3	#u[1296]
3	#u[1297]
3	#u[1298]
3	#u[1299]
3	#u[1300]
3	#u[1301]
3	#u[1302]
3	#u[1303]
3	#u[1304]
3	#u[1305]
3	#u[1306]
3	#u[1307]
3	#u[1308]
3	#u[1309]
3	#u[1310]
3	#u[1311]
3	#u[1312]
3	#u[1313]
3	#u[1314]
3	#u[1315]
3	#u[1316]
3	#u[1317]
3	#u[1318]
3	#u[1319]
3	#u[1320]
3	#u[1321]
3	#u[1322]
3	#u[1323]
3	#u[1324]
3	#u[1325]
3	#u[1326]
3	#u[1327]
3	#u[1328]
3	#u[1329]
3	#u[1330]
3	#u[1331]
3	#u[1332]
3	#u[1333]
3	#u[1334]
3	#u[1335]
3	#u[1336]
3	#u[1337]
3	#u[1338]
3	#u[1339]
3	#u[1340]
3	#u[1341]
3	#u[1342]
3	#u[1343]
3	#u[1344]
3	#u[1345]
3	#u[1346]
3	#u[1347]
3	#u[1348]
3	#u[1349]
3	#u[1350]
3	#u[1351]
3	#u[1352]
3	#u[1353]
3	#u[1354]
3	#u[1355]
3	#u[1356]
3	#u[1357]
3	#u[1358]
3	#u[1359]
3	#u[1360]
3	#u[1361]
3	#u[1362]
3	#u[1363]
3	#u[1364]
3	#u[1365]
3	#u[1366]
3	#u[1367]
3	#u[1368]
3	#u[1369]
3	#u[1370]
3	#u[1371]
3	#u[1372]
3	#u[1373]
3	#u[1374]
3	#u[1375]
3	#u[1376]
3	#u[1377]
3	#u[1378]
3	#u[1379]
3	#u[1380]
3	#u[1381]
3	#u[1382]
3	#u[1383]
3	#u[1384]
3	#u[1385]
3	#u[1386]
3	#u[1387]
3	#u[1388]
3	#u[1389]
3	#u[1390]
3	#u[1391]
3	#u[1392]
3	#u[1393]
3	#u[1394]
3	#u[1395]
3	#u[1396]
3	#u[1397]
3	#u[1398]
3	#u[1399]
3	#u[1400]
3	#u[1401]
3	#u[1402]
3	#u[1403]
3	#u[1404]
3	#u[1405]
3	#u[1406]
3	#u[1407]
3	#u[1408]
3	#u[1409]
3	#u[1410]
3	#u[1411]
3	#u[1412]
3	#u[1413]
3	#u[1414]
3	#u[1415]
3	#u[1416]
3	#u[1417]
3	#u[1418]
3	#u[1419]
3	#u[1420]
3	#u[1421]
3	#u[1422]
3	#u[1423]
3	#u[1424]
3	#u[1425]
3	#u[1426]
3	#u[1427]
3	#u[1428]
3	#u[1429]
3	#u[1430]
3	#u[1431]
3	#u[1432]
3	#u[1433]
3	#u[1434]
3	#u[1435]
3	#u[1436]
3	#u[1437]
3	#u[1438]
3	#u[1439]
3	#u[1440]
3	#u[1441]
3	#u[1442]
3	#u[1443]
3	#u[1444]
3	#u[1445]
3	#u[1446]
3	#u[1447]
3	#u[1448]
3	#u[1449]
3	#u[1450]
3	#u[1451]
3	#u[1452]
3	#u[1453]
3	#u[1454]
3	#u[1455]
3	#u[1456]
3	#u[1457]
3	#u[1458]
3	#u[1459]
3	#u[1460]
3	#u[1461]
3	#u[1462]
3	#u[1463]
3	#u[1464]
3	#u[1465]
3	#u[1466]
3	#u[1467]
3	#u[1468]
3	#u[1469]
3	#u[1470]
3	#u[1471]
3	#u[1472]
3	#u[1473]
3	#u[1474]
3	#u[1475]
3	#u[1476]
3	#u[1477]
3	#u[1478]
3	#u[1479]
3	#u[1480]
3	#u[1481]
3	#u[1482]
3	#u[1483]
3	#u[1484]
3	#u[1485]
3	#u[1486]
3	#u[1487]
3	#u[1488]
3	#u[1489]
3	#u[1490]
3	#u[1491]
3	#u[1492]
3	#u[1493]
3	#u[1494]
3	#u[1495]
3	#u[1496]
3	#u[1497]
3	#u[1498]
3	#u[1499]
3	#u[1500]
3	#u[1501]
3	#u[1502]
3	#u[1503]
3	#u[1504]
3	#u[1505]
3	#u[1506]
3	#u[1507]
3	#u[1508]
3	#u[1509]
3	#u[1510]
3	#u[1511]
3	#u[1512]
3	#u[1513]
3	#u[1514]
3	#u[1515]
3	#u[1516]
3	#u[1517]
3	#u[1518]
3	#u[1519]
3	#u[1520]
3	#u[1521]
3	#u[1522]
3	#u[1523]
3	#u[1524]
3	#u[1525]
3	#u[1526]
3	#u[1527]
3	#u[1528]
3	#u[1529]
3	#u[1530]
3	#u[1531]
3	#u[1532]
3	#u[1533]
3	#u[1534]
3	#u[1535]
3	#u[1536]
3	#u[1537]
3	#u[1538]
3	#u[1539]
3	#u[1540]
3	#u[1541]
3	#u[1542]
3	#u[1543]
3	#u[1544]
3	#u[1545]
3	#u[1546]
3	#u[1547]
3	#u[1548]
3	#u[1549]
3	#u[1550]
3	#u[1551]
3	#u[1552]
3	#u[1553]
3	#u[1554]
3	#u[1555]
3	#u[1556]
3	#u[1557]
3	#u[1558]
3	#u[1559]
3	#u[1560]
3	#u[1561]
3	#u[1562]
3	#u[1563]
3	#u[1564]
3	#u[1565]
3	#u[1566]
3	#u[1567]
3	#u[1568]
3	#u[1569]
3	#u[1570]
3	#u[1571]
3	#u[1572]
3	#u[1573]
3	#u[1574]
3	#u[1575]
3	#u[1576]
3	#u[1577]
3	#u[1578]
3	#u[1579]
3	#u[1580]
3	#u[1581]
3	#u[1582]
3	#u[1583]
3	#u[1584]
3	#u[1585]
3	#u[1586]
3	#u[1587]
3	#u[1588]
3	#u[1589]
3	#u[1590]
3	#u[1591]
3	#u[1592]
3	#u[1593]
3	#u[1594]
3	#u[1595]
3	#u[1596]
3	#u[1597]
3	#u[1598]
3	#u[1599]
3	#u[1600]
3	#u[1601]
3	#u[1602]
3	#u[1603]
3	#u[1604]
3	#u[1605]
3	#u[1606]
3	#u[1607]
3	#u[1608]
3	#u[1609]
3	#u[1610]
3	#u[1611]
3	#u[1612]
3	#u[1613]
3	#u[1614]
3	#u[1615]
3	#u[1616]
3	#u[1617]
3	#u[1618]
3	#u[1619]
3	#u[1620]
3	#u[1621]
3	#u[1622]
3	#u[1623]
3	#u[1624]
3	#u[1625]
3	#u[1626]
3	#u[1627]
3	#u[1628]
3	#u[1629]
3	#u[1630]
3	#u[1631]
3	#u[1632]
3	#u[1633]
3	#u[1634]
3	#u[1635]
3	#u[1636]
3	#u[1637]
3	#u[1638]
3	#u[1639]
3	#u[1640]
3	#u[1641]
3	#u[1642]
3	#u[1643]
3	#u[1644]
3	#u[1645]
3	#u[1646]
3	#u[1647]
3	#u[1648]
3	#u[1649]
3	#u[1650]
3	#u[1651]
3	#u[1652]
3	#u[1653]
3	#u[1654]
3	#u[1655]
3	#u[1656]
3	#u[1657]
3	#u[1658]
3	#u[1659]
3	#u[1660]
3	#u[1661]
3	#u[1662]
3	#u[1663]
3	#u[1664]
3	#u[1665]
3	#u[1666]
3	#u[1667]
3	#u[1668]
3	#u[1669]
3	#u[1670]
3	#u[1671]
3	#u[1672]
3	#u[1673]
3	#u[1674]
3	#u[1675]
3	#u[1676]
3	#u[1677]
3	#u[1678]
3	#u[1679]
3	#u[1680]
3	#u[1681]
3	#u[1682]
3	#u[1683]
3	#u[1684]
3	#u[1685]
3	#u[1686]
3	#u[1687]
3	#u[1688]
3	#u[1689]
3	#u[1690]
3	#u[1691]
3	#u[1692]
3	#u[1693]
3	#u[1694]
3	#u[1695]
3	#u[1696]
3	#u[1697]
3	#u[1698]
3	#u[1699]
3	#u[1700]
3	#u[1701]
3	#u[1702]
3	#u[1703]
3	#u[1704]
3	#u[1705]
3	#u[1706]
3	#u[1707]
3	#u[1708]
3	#u[1709]
3	#u[1710]
3	#u[1711]
3	#u[1712]
3	#u[1713]
3	#u[1714]
3	#u[1715]
3	#u[1716]
3	#u[1717]
3	#u[1718]
3	#u[1719]
3	#u[1720]
3	#u[1721]
3	#u[1722]
3	#u[1723]
3	#u[1724]
3	#u[1725]
3	#u[1726]
3	#u[1727]
3	#u[1728]
3	#u[1729]
3	#u[1730]
3	#u[1731]
3	#u[1732]
3	#u[1733]
3	#u[1734]
3	#u[1735]
3	#u[1736]
3	#u[1737]
3	#u[1738]
3	#u[1739]
3	#u[1740]
3	#u[1741]
3	#u[1742]
3	#u[1743]
3	#u[1744]
3	#u[1745]
3	#u[1746]
3	#u[1747]
3	#u[1748]
3	#u[1749]
3	#u[1750]
3	#u[1751]
3	#u[1752]
3	#u[1753]
3	#u[1754]
3	#u[1755]
3	#u[1756]
3	#u[1757]
3	#u[1758]
3	#u[1759]
3	#u[1760]
3	#u[1761]
3	#u[1762]
3	#u[1763]
3	#u[1764]
3	#u[1765]
3	#u[1766]
3	#u[1767]
3	#u[1768]
3	#u[1769]
3	#u[1770]
3	#u[1771]
3	#u[1772]
3	#u[1773]
3	#u[1774]
3	#u[1775]
3	#u[1776]
3	#u[1777]
3	#u[1778]
3	#u[1779]
3	#u[1780]
3	#u[1781]
3	#u[1782]
3	#u[1783]
3	#u[1784]
3	#u[1785]
3	#u[1786]
3	#u[1787]
3	#u[1788]
3	#u[1789]
3	#u[1790]
3	#u[1791]
3	#u[1792]
3	#u[1793]
3	#u[1794]
3	#u[1795]
3	#u[1796]
3	#u[1797]
3	#u[1798]
3	#u[1799]
3	#u[1800]
3	#u[1801]
3	#u[1802]
3	#u[1803]
3	#u[1804]
3	#u[1805]
3	#u[1806]
3	#u[1807]
3	#u[1808]
3	#u[1809]
3	#u[1810]
3	#u[1811]
3	#u[1812]
3	#u[1813]
3	#u[1814]
3	#u[1815]
3	#u[1816]
3	#u[1817]
3	#u[1818]
3	#u[1819]
3	#u[1820]
3	#u[1821]
3	#u[1822]
3	#u[1823]
3	#u[1824]
3	#u[1825]
3	#u[1826]
3	#u[1827]
3	#u[1828]
3	#u[1829]
3	#u[1830]
3	#u[1831]
3	#u[1832]
3	#u[1833]
3	#u[1834]
3	#u[1835]
3	#u[1836]
3	#u[1837]
3	#u[1838]
3	#u[1839]
3	#u[1840]
3	#u[1841]
3	#u[1842]
3	#u[1843]
3	#u[1844]
3	#u[1845]
3	#u[1846]
3	#u[1847]
3	#u[1848]
3	#u[1849]
3	#u[1850]
3	#u[1851]
3	#u[1852]
3	#u[1853]
3	#u[1854]
3	#u[1855]
3	#u[1856]
3	#u[1857]
3	#u[1858]
3	#u[1859]
3	#u[1860]
3	#u[1861]
3	#u[1862]
3	#u[1863]
3	#u[1864]
3	#u[1865]
3	#u[1866]
3	#u[1867]
3	#u[1868]
3	#u[1869]
3	#u[1870]
3	#u[1871]
3	#u[1872]
3	#u[1873]
3	#u[1874]
3	#u[1875]
3	#u[1876]
3	#u[1877]
3	#u[1878]
3	#u[1879]
3	#u[1880]
3	#u[1881]
3	#u[1882]
3	#u[1883]
3	#u[1884]
3	#u[1885]
3	#u[1886]
3	#u[1887]
3	#u[1888]
3	#u[1889]
3	#u[1890]
3	#u[1891]
3	#u[1892]
3	#u[1893]
3	#u[1894]
3	#u[1895]
3	#u[1896]
3	#u[1897]
3	#u[1898]
3	#u[1899]
3	#u[1900]
3	#u[1901]
3	#u[1902]
3	#u[1903]
3	#u[1904]
3	#u[1905]
3	#u[1906]
3	#u[1907]
3	#u[1908]
3	#u[1909]
3	#u[1910]
3	#u[1911]
3	#u[1912]
3	#u[1913]
3	#u[1914]
3	#u[1915]
3	#u[1916]
3	#u[1917]
3	#u[1918]
3	#u[1919]
3	#u[1920]
3	#u[1921]
3	#u[1922]
3	#u[1923]
3	#u[1924]
3	#u[1925]
3	#u[1926]
3	#u[1927]
3	#u[1928]
3	#u[1929]
3	#u[1930]
3	#u[1931]
3	#u[1932]
3	#u[1933]
3	#u[1934]
3	#u[1935]
3	#u[1936]
3	#u[1937]
3	#u[1938]
3	#u[1939]
3	#u[1940]
3	#u[1941]
3	#u[1942]
3	#u[1943]
3	#u[1944]
3	#u[1945]
3	#u[1946]
3	#u[1947]
3	#u[1948]
3	#u[1949]
3	#u[1950]
3	#u[1951]
3	#u[1952]
3	#u[1953]
3	#u[1954]
3	#u[1955]
3	#u[1956]
3	#u[1957]
3	#u[1958]
3	#u[1959]
3	#u[1960]
3	#u[1961]
3	#u[1962]
3	#u[1963]
3	#u[1964]
3	#u[1965]
3	#u[1966]
3	#u[1967]
3	#u[1968]
3	#u[1969]
3	#u[1970]
3	#u[1971]
3	#u[1972]
3	#u[1973]
3	#u[1974]
3	#u[1975]
3	#u[1976]
3	#u[1977]
3	#u[1978]
3	#u[1979]
3	#u[1980]
3	#u[1981]
3	#u[1982]
3	#u[1983]
3	#u[1984]
3	#u[1985]
3	#u[1986]
3	#u[1987]
3	#u[1988]
3	#u[1989]
3	#u[1990]
3	#u[1991]
3	#u[1992]
3	#u[1993]
3	#u[1994]
3	#u[1995]
3	#u[1996]
3	#u[1997]
3	#u[1998]
3	#u[1999]
3	#u[2000]
3	#u[2001]
3	#u[2002]
3	#u[2003]
3	#u[2004]
3	#u[2005]
3	#u[2006]
3	#u[2007]
3	#u[2008]
3	#u[2009]
3	#u[2010]
3	#u[2011]
3	#u[2012]
3	#u[2013]
3	#u[2014]
3	#u[2015]
3	#u[2016]
3	#u[2017]
3	#u[2018]
3	#u[2019]
3	#u[2020]
3	#u[2021]
3	#u[2022]
3	#u[2023]
3	#u[2024]
3	#u[2025]
3	#u[2026]
3	#u[2027]
3	#u[2028]
3	#u[2029]
3	#u[2030]
3	#u[2031]
3	#u[2032]
3	#u[2033]
3	#u[2034]
3	#u[2035]
3	#u[2036]
3	#u[2037]
3	#u[2038]
3	#u[2039]
3	#u[2040]
3	#u[2041]
3	#u[2042]
3	#u[2043]
3	#u[2044]
3	#u[2045]
3	#u[2046]
3	#u[2047]
3	#u[2048]
3	#u[2049]
3	#u[2050]
3	#u[2051]
3	#u[2052]
3	#u[2053]
3	#u[2054]
3	#u[2055]
3	#u[2056]
3	#u[2057]
3	#u[2058]
3	#u[2059]
3	#u[2060]
3	#u[2061]
3	#u[2062]
3	#u[2063]
3	#u[2064]
3	#u[2065]
3	#u[2066]
3	#u[2067]
3	#u[2068]
3	#u[2069]
3	#u[2070]
3	#u[2071]
3	#u[2072]
3	#u[2073]
3	#u[2074]
3	#u[2075]
3	#u[2076]
3	#u[2077]
3	#u[2078]
3	#u[2079]
3	#u[2080]
3	#u[2081]
3	#u[2082]
3	#u[2083]
3	#u[2084]
3	#u[2085]
3	#u[2086]
3	#u[2087]
3	#u[2088]
3	#u[2089]
3	#u[2090]
3	#u[2091]
3	#u[2092]
3	#u[2093]
3	#u[2094]
3	#u[2095]
3	#u[2096]
3	#u[2097]
3	#u[2098]
3	#u[2099]
3	#u[2100]
3	#u[2101]
3	#u[2102]
3	#u[2103]
3	#u[2104]
3	#u[2105]
3	#u[2106]
3	#u[2107]
3	#u[2108]
3	#u[2109]
3	#u[2110]
3	#u[2111]
3	#u[2112]
3	#u[2113]
3	#u[2114]
3	#u[2115]
3	#u[2116]
3	#u[2117]
3	#u[2118]
3	#u[2119]
3	#u[2120]
3	#u[2121]
3	#u[2122]
3	#u[2123]
3	#u[2124]
3	#u[2125]
3	#u[2126]
3	#u[2127]
3	#u[2128]
3	#u[2129]
3	#u[2130]
3	#u[2131]
3	#u[2132]
3	#u[2133]
3	#u[2134]
3	#u[2135]
3	#u[2136]
3	#u[2137]
3	#u[2138]
3	#u[2139]
3	#u[2140]
3	#u[2141]
3	#u[2142]
3	#u[2143]
3	#u[2144]
3	#u[2145]
3	#u[2146]
3	#u[2147]
3	#u[2148]
3	#u[2149]
3	#u[2150]
3	#u[2151]
3	#u[2152]
3	#u[2153]
3	#u[2154]
3	#u[2155]
3	#u[2156]
3	#u[2157]
3	#u[2158]
3	#u[2159]
3	#u[2160]
3	#u[2161]
3	#u[2162]
3	#u[2163]
3	#u[2164]
3	#u[2165]
3	#u[2166]
3	#u[2167]
3	#u[2168]
3	#u[2169]
3	#u[2170]
3	#u[2171]
3	#u[2172]
3	#u[2173]
3	#u[2174]
3	#u[2175]
3	#u[2176]
3	#u[2177]
3	#u[2178]
3	#u[2179]
3	#u[2180]
3	#u[2181]
3	#u[2182]
3	#u[2183]
3	#u[2184]
3	#u[2185]
3	#u[2186]
3	#u[2187]
3	#u[2188]
3	#u[2189]
3	#u[2190]
3	#u[2191]
3	#u[2192]
3	#u[2193]
3	#u[2194]
3	#u[2195]
3	#u[2196]
3	#u[2197]
3	#u[2198]
3	#u[2199]
3	#u[2200]
3	#u[2201]
3	#u[2202]
3	#u[2203]
3	#u[2204]
3	#u[2205]
3	#u[2206]
3	#u[2207]
3	#u[2208]
3	#u[2209]
3	#u[2210]
3	#u[2211]
3	#u[2212]
3	#u[2213]
3	#u[2214]
3	#u[2215]
3	#u[2216]
3	#u[2217]
3	#u[2218]
3	#u[2219]
3	#u[2220]
3	#u[2221]
3	#u[2222]
3	#u[2223]
3	#u[2224]
3	#u[2225]
3	#u[2226]
3	#u[2227]
3	#u[2228]
3	#u[2229]
3	#u[2230]
3	#u[2231]
3	#u[2232]
3	#u[2233]
3	#u[2234]
3	#u[2235]
3	#u[2236]
3	#u[2237]
3	#u[2238]
3	#u[2239]
3	#u[2240]
3	#u[2241]
3	#u[2242]
3	#u[2243]
3	#u[2244]
3	#u[2245]
3	#u[2246]
3	#u[2247]
3	#u[2248]
3	#u[2249]
3	#u[2250]
3	#u[2251]
3	#u[2252]
3	#u[2253]
3	#u[2254]
3	#u[2255]
3	#u[2256]
3	#u[2257]
3	#u[2258]
3	#u[2259]
3	#u[2260]
3	#u[2261]
3	#u[2262]
3	#u[2263]
3	#u[2264]
3	#u[2265]
3	#u[2266]
3	#u[2267]
3	#u[2268]
3	#u[2269]
3	#u[2270]
3	#u[2271]
3	#u[2272]
3	#u[2273]
3	#u[2274]
3	#u[2275]
3	#u[2276]
3	#u[2277]
3	#u[2278]
3	#u[2279]
3	#u[2280]
3	#u[2281]
3	#u[2282]
3	#u[2283]
3	#u[2284]
3	#u[2285]
3	#u[2286]
3	#u[2287]
3	#u[2288]
3	#u[2289]
3	#u[2290]
3	#u[2291]
3	#u[2292]
3	#u[2293]
3	#u[2294]
3	#u[2295]
3	#u[2296]
3	#u[2297]
3	#u[2298]
3	#u[2299]
3	#u[2300]
3	#u[2301]
3	#u[2302]
3	#u[2303]
3	#u[2304]
3	#u[2305]
3	#u[2306]
3	#u[2307]
3	#u[2308]
3	#u[2309]
3	#u[2310]
3	#u[2311]
3	#u[2312]
3	#u[2313]
3	#u[2314]
3	#u[2315]
3	#u[2316]
3	#u[2317]
3	#u[2318]
3	#u[2319]
3	#u[2320]
3	#u[2321]
3	#u[2322]
3	#u[2323]
3	#u[2324]
3	#u[2325]
3	#u[2326]
3	#u[2327]
3	#u[2328]
3	#u[2329]
3	#u[2330]
3	#u[2331]
3	#u[2332]
3	#u[2333]
3	#u[2334]
3	#u[2335]
3	#u[2336]
3	#u[2337]
3	#u[2338]
3	#u[2339]
3	#u[2340]
3	#u[2341]
3	#u[2342]
3	#u[2343]
3	#u[2344]
3	#u[2345]
3	#u[2346]
3	#u[2347]
3	#u[2348]
3	#u[2349]
3	#u[2350]
3	#u[2351]
3	#u[2352]
3	#u[2353]
3	#u[2354]
3	#u[2355]
3	#u[2356]
3	#u[2357]
3	#u[2358]
3	#u[2359]
3	#u[2360]
3	#u[2361]
3	#u[2362]
3	#u[2363]
3	#u[2364]
3	#u[2365]
3	#u[2366]
3	#u[2367]
3	#u[2368]
3	#u[2369]
3	#u[2370]
3	#u[2371]
3	#u[2372]
3	#u[2373]
3	#u[2374]
3	#u[2375]
3	#u[2376]
3	#u[2377]
3	#u[2378]
3	#u[2379]
3	#u[2380]
3	#u[2381]
3	#u[2382]
3	#u[2383]
3	#u[2384]
3	#u[2385]
3	#u[2386]
3	#u[2387]
3	#u[2388]
3	#u[2389]
3	#u[2390]
3	#u[2391]
3	#u[2392]
3	#u[2393]
3	#u[2394]
3	#u[2395]
3	#u[2396]
3	#u[2397]
3	#u[2398]
3	#u[2399]
3	#u[2400]
3	#u[2401]
3	#u[2402]
3	#u[2403]
3	#u[2404]
3	#u[2405]
3	#u[2406]
3	#u[2407]
3	#u[2408]
3	#u[2409]
3	#u[2410]
3	#u[2411]
3	#u[2412]
3	#u[2413]
3	#u[2414]
3	#u[2415]
3	#u[2416]
3	#u[2417]
3	#u[2418]
3	#u[2419]
3	#u[2420]
3	#u[2421]
3	#u[2422]
3	#u[2423]
3	#u[2424]
3	#u[2425]
3	#u[2426]
3	#u[2427]
3	#u[2428]
3	#u[2429]
3	#u[2430]
3	#u[2431]
3	#u[2432]
3	#u[2433]
3	#u[2434]
3	#u[2435]
3	#u[2436]
3	#u[2437]
3	#u[2438]
3	#u[2439]
3	#u[2440]
3	#u[2441]
3	#u[2442]
3	#u[2443]
3	#u[2444]
3	#u[2445]
3	#u[2446]
3	#u[2447]
3	#u[2448]
3	#u[2449]
3	#u[2450]
3	#u[2451]
3	#u[2452]
3	#u[2453]
3	#u[2454]
3	#u[2455]
3	#u[2456]
3	#u[2457]
3	#u[2458]
3	#u[2459]
3	#u[2460]
3	#u[2461]
3	#u[2462]
3	#u[2463]
3	#u[2464]
3	#u[2465]
3	#u[2466]
3	#u[2467]
3	#u[2468]
3	#u[2469]
3	#u[2470]
3	#u[2471]
3	#u[2472]
3	#u[2473]
3	#u[2474]
3	#u[2475]
3	#u[2476]
3	#u[2477]
3	#u[2478]
3	#u[2479]
3	#u[2480]
3	#u[2481]
3	#u[2482]
3	#u[2483]
3	#u[2484]
3	#u[2485]
3	#u[2486]
3	#u[2487]
3	#u[2488]
3	#u[2489]
3	#u[2490]
3	#u[2491]
3	#u[2492]
3	#u[2493]
3	#u[2494]
3	#u[2495]
3	#u[2496]
3	#u[2497]
3	#u[2498]
3	#u[2499]
3	#u[2500]
k4999	#intermediate Jacobian column lengths
2
4
6
8
10
12
14
16
18
20
22
24
26
28
30
32
34
36
38
40
42
44
46
48
50
52
54
56
58
60
62
64
66
68
70
72
74
76
78
80
82
84
86
88
90
92
94
96
98
100
102
104
106
108
110
112
114
116
118
120
122
124
126
128
130
132
134
136
138
140
142
144
146
148
150
152
154
156
158
160
162
164
166
168
170
172
174
176
178
180
182
184
186
188
190
192
194
196
198
200
202
204
206
208
210
212
214
216
218
220
222
224
226
228
230
232
234
236
238
240
242
244
246
248
250
252
254
256
258
260
262
264
266
268
270
272
274
276
278
280
282
284
286
288
290
292
294
296
298
300
302
304
306
308
310
312
314
316
318
320
322
324
326
328
330
332
334
336
338
340
342
344
346
348
350
352
354
356
358
360
362
364
366
368
370
372
374
376
378
380
382
384
386
388
390
392
394
396
398
400
402
404
406
408
410
412
414
416
418
420
422
424
426
428
430
432
434
436
438
440
442
444
446
448
450
452
454
456
458
460
462
464
466
468
470
472
474
476
478
480
482
484
486
488
490
492
494
496
498
500
502
504
506
508
510
512
514
516
518
520
522
524
526
528
530
532
534
536
538
540
542
544
546
548
550
552
554
556
558
560
562
564
566
568
570
572
574
576
578
580
582
584
586
588
590
592
594
596
598
600
602
604
606
608
610
612
614
616
618
620
622
624
626
628
630
632
634
636
638
640
642
644
646
648
650
652
654
656
658
660
662
664
666
668
670
672
674
676
678
680
682
684
686
688
690
692
694
696
698
700
702
704
706
708
710
712
714
716
718
720
722
724
726
728
730
732
734
736
738
740
742
744
746
748
750
752
754
756
758
760
762
764
766
768
770
772
774
776
778
780
782
784
786
788
790
792
794
796
798
800
802
804
806
808
810
812
814
816
818
820
822
824
826
828
830
832
834
836
838
840
842
844
846
848
850
852
854
856
858
860
862
864
866
868
870
872
874
876
878
880
882
884
886
888
890
892
894
896
898
900
902
904
906
908
910
912
914
916
918
920
922
924
926
928
930
932
934
936
938
940
942
944
946
948
950
952
954
956
958
960
962
964
966
968
970
972
974
976
978
980
982
984
986
988
990
992
994
996
998
1000
1002
1004
1006
1008
1010
1012
1014
1016
1018
1020
1022
1024
1026
1028
1030
1032
1034
1036
1038
1040
1042
1044
1046
1048
1050
1052
1054
1056
1058
1060
1062
1064
1066
1068
1070
1072
1074
1076
1078
1080
1082
1084
1086
1088
1090
1092
1094
1096
1098
1100
1102
1104
1106
1108
1110
1112
1114
1116
1118
1120
1122
1124
1126
1128
1130
1132
1134
1136
1138
1140
1142
1144
1146
1148
1150
1152
1154
1156
1158
1160
1162
1164
1166
1168
1170
1172
1174
1176
1178
1180
1182
1184
1186
1188
1190
1192
1194
1196
1198
1200
1202
1204
1206
1208
1210
1212
1214
1216
1218
1220
1222
1224
1226
1228
1230
1232
1234
1236
1238
1240
1242
1244
1246
1248
1250
1252
1254
1256
1258
1260
1262
1264
1266
1268
1270
1272
1274
1276
1278
1280
1282
1284
1286
1288
1290
1292
1294
1296
1298
1300
1302
1304
1306
1308
1310
1312
1314
1316
1318
1320
1322
1324
1326
1328
1330
1332
1334
1336
1338
1340
1342
1344
1346
1348
1350
1352
1354
1356
1358
1360
1362
1364
1366
1368
1370
1372
1374
1376
1378
1380
1382
1384
1386
1388
1390
1392
1394
1396
1398
1400
1402
1404
1406
1408
1410
1412
1414
1416
1418
1420
1422
1424
1426
1428
1430
1432
1434
1436
1438
1440
1442
1444
1446
1448
1450
1452
1454
1456
1458
1460
1462
1464
1466
1468
1470
1472
1474
1476
1478
1480
1482
1484
1486
1488
1490
1492
1494
1496
1498
1500
1502
1504
1506
1508
1510
1512
1514
1516
1518
1520
1522
1524
1526
1528
1530
1532
1534
1536
1538
1540
1542
1544
1546
1548
1550
1552
1554
1556
1558
1560
1562
1564
1566
1568
1570
1572
1574
1576
1578
1580
1582
1584
1586
1588
1590
1592
1594
1596
1598
1600
1602
1604
1606
1608
1610
1612
1614
1616
1618
1620
1622
1624
1626
1628
1630
1632
1634
1636
1638
1640
1642
1644
1646
1648
1650
1652
1654
1656
1658
1660
1662
1664
1666
1668
1670
1672
1674
1676
1678
1680
1682
1684
1686
1688
1690
1692
1694
1696
1698
1700
1702
1704
1706
1708
1710
1712
1714
1716
1718
1720
1722
1724
1726
1728
1730
1732
1734
1736
1738
1740
1742
1744
1746
1748
1750
1752
1754
1756
1758
1760
1762
1764
1766
1768
1770
1772
1774
1776
1778
1780
1782
1784
1786
1788
1790
1792
1794
1796
1798
1800
1802
1804
1806
1808
1810
1812
1814
1816
1818
1820
1822
1824
1826
1828
1830
1832
1834
1836
1838
1840
1842
1844
1846
1848
1850
1852
1854
1856
1858
1860
1862
1864
1866
1868
1870
1872
1874
1876
1878
1880
1882
1884
1886
1888
1890
1892
1894
1896
1898
1900
1902
1904
1906
1908
1910
1912
1914
1916
1918
1920
1922
1924
1926
1928
1930
1932
1934
1936
1938
1940
1942
1944
1946
1948
1950
1952
1954
1956
1958
1960
1962
1964
1966
1968
1970
1972
1974
1976
1978
1980
1982
1984
1986
1988
1990
1992
1994
1996
1998
2000
2002
2004
2006
2008
2010
2012
2014
2016
2018
2020
2022
2024
2026
2028
2030
2032
2034
2036
2038
2040
2042
2044
2046
2048
2050
2052
2054
2056
2058
2060
2062
2064
2066
2068
2070
2072
2074
2076
2078
2080
2082
2084
2086
2088
2090
2092
2094
2096
2098
2100
2102
2104
2106
2108
2110
2112
2114
2116
2118
2120
2122
2124
2126
2128
2130
2132
2134
2136
2138
2140
2142
2144
2146
2148
2150
2152
2154
2156
2158
2160
2162
2164
2166
2168
2170
2172
2174
2176
2178
2180
2182
2184
2186
2188
2190
2192
2194
2196
2198
2200
2202
2204
2206
2208
2210
2212
2214
2216
2218
2220
2222
2224
2226
2228
2230
2232
2234
2236
2238
2240
2242
2244
2246
2248
2250
2252
2254
2256
2258
2260
2262
2264
2266
2268
2270
2272
2274
2276
2278
2280
2282
2284
2286
2288
2290
2292
2294
2296
2298
2300
2302
2304
2306
2308
2310
2312
2314
2316
2318
2320
2322
2324
2326
2328
2330
2332
2334
2336
2338
2340
2342
2344
2346
2348
2350
2352
2354
2356
2358
2360
2362
2364
2366
2368
2370
2372
2374
2376
2378
2380
2382
2384
2386
2388
2390
2392
2394
2396
2398
2400
2402
2404
2406
2408
2410
2412
2414
2416
2418
2420
2422
2424
2426
2428
2430
2432
2434
2436
2438
2440
2442
2444
2446
2448
2450
2452
2454
2456
2458
2460
2462
2464
2466
2468
2470
2472
2474
2476
2478
2480
2482
2484
2486
2488
2490
2492
2494
2496
2498
2500
2502
2504
2506
2508
2510
2512
2514
2516
2518
2520
2522
2524
2526
2528
2530
2532
2534
2536
2538
2540
2542
2544
2546
2548
2550
2552
2554
2556
2558
2560
2562
2564
2566
2568
2570
2572
2574
2576
2578
2580
2582
2584
2586
2588
2590
2592
2594
2596
2598
2600
2602
2604
2606
2608
2610
2612
2614
2616
2618
2620
2622
2624
2626
2628
2630
2632
2634
2636
2638
2640
2642
2644
2646
2648
2650
2652
2654
2656
2658
2660
2662
2664
2666
2668
2670
2672
2674
2676
2678
2680
2682
2684
2686
2688
2690
2692
2694
2696
2698
2700
2702
2704
2706
2708
2710
2712
2714
2716
2718
2720
2722
2724
2726
2728
2730
2732
2734
2736
2738
2740
2742
2744
2746
2748
2750
2752
2754
2756
2758
2760
2762
2764
2766
2768
2770
2772
2774
2776
2778
2780
2782
2784
2786
2788
2790
2792
2794
2796
2798
2800
2802
2804
2806
2808
2810
2812
2814
2816
2818
2820
2822
2824
2826
2828
2830
2832
2834
2836
2838
2840
2842
2844
2846
2848
2850
2852
2854
2856
2858
2860
2862
2864
2866
2868
2870
2872
2874
2876
2878
2880
2882
2884
2886
2888
2890
2892
2894
2896
2898
2900
2902
2904
2906
2908
2910
2912
2914
2916
2918
2920
2922
2924
2926
2928
2930
2932
2934
2936
2938
2940
2942
2944
2946
2948
2950
2952
2954
2956
2958
2960
2962
2964
2966
2968
2970
2972
2974
2976
2978
2980
2982
2984
2986
2988
2990
2992
2994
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
3994
3996
3998
4000
4002
4004
4006
4008
4010
4012
4014
4016
4018
4020
4022
4024
4026
4028
4030
4032
4034
4036
4038
4040
4042
4044
4046
4048
4050
4052
4054
4056
4058
4060
4062
4064
4066
4068
4070
4072
4074
4076
4078
4080
4082
4084
4086
4088
4090
4092
4094
4096
4098
4100
4102
4104
4106
4108
4110
4112
4114
4116
4118
4120
4122
4124
4126
4128
4130
4132
4134
4136
4138
4140
4142
4144
4146
4148
4150
4152
4154
4156
4158
4160
4162
4164
4166
4168
4170
4172
4174
4176
4178
4180
4182
4184
4186
4188
4190
4192
4194
4196
4198
4200
4202
4204
4206
4208
4210
4212
4214
4216
4218
4220
4222
4224
4226
4228
4230
4232
4234
4236
4238
4240
4242
4244
4246
4248
4250
4252
4254
4256
4258
4260
4262
4264
4266
4268
4270
4272
4274
4276
4278
4280
4282
4284
4286
4288
4290
4292
4294
4296
4298
4300
4302
4304
4306
4308
4310
4312
4314
4316
4318
4320
4322
4324
4326
4328
4330
4332
4334
4336
4338
4340
4342
4344
4346
4348
4350
4352
4354
4356
4358
4360
4362
4364
4366
4368
4370
4372
4374
4376
4378
4380
4382
4384
4386
4388
4390
4392
4394
4396
4398
4400
4402
4404
4406
4408
4410
4412
4414
4416
4418
4420
4422
4424
4426
4428
4430
4432
4434
4436
4438
4440
4442
4444
4446
4448
4450
4452
4454
4456
4458
4460
4462
4464
4466
4468
4470
4472
4474
4476
4478
4480
4482
4484
4486
4488
4490
4492
4494
4496
4498
4500
4502
4504
4506
4508
4510
4512
4514
4516
4518
4520
4522
4524
4526
4528
4530
4532
4534
4536
4538
4540
4542
4544
4546
4548
4550
4552
4554
4556
4558
4560
4562
4564
4566
4568
4570
4572
4574
4576
4578
4580
4582
4584
4586
4588
4590
4592
4594
4596
4598
4600
4602
4604
4606
4608
4610
4612
4614
4616
4618
4620
4622
4624
4626
4628
4630
4632
4634
4636
4638
4640
4642
4644
4646
4648
4650
4652
4654
4656
4658
4660
4662
4664
4666
4668
4670
4672
4674
4676
4678
4680
4682
4684
4686
4688
4690
4692
4694
4696
4698
4700
4702
4704
4706
4708
4710
4712
4714
4716
4718
4720
4722
4724
4726
4728
4730
4732
4734
4736
4738
4740
4742
4744
4746
4748
4750
4752
4754
4756
4758
4760
4762
4764
4766
4768
4770
4772
4774
4776
4778
4780
4782
4784
4786
4788
4790
4792
4794
4796
4798
4800
4802
4804
4806
4808
4810
4812
4814
4816
4818
4820
4822
4824
4826
4828
4830
4832
4834
4836
4838
4840
4842
4844
4846
4848
4850
4852
4854
4856
4858
4860
4862
4864
4866
4868
4870
4872
4874
4876
4878
4880
4882
4884
4886
4888
4890
4892
4894
4896
4898
4900
4902
4904
4906
4908
4910
4912
4914
4916
4918
4920
4922
4924
4926
4928
4930
4932
4934
4936
4938
4940
4942
4944
4946
4948
4950
4952
4954
4956
4958
4960
4962
4964
4966
4968
4970
4972
4974
4976
4978
4980
4982
4984
4986
4988
4990
4992
4994
4996
4998
4999
5000
5001
5002
5003
5004
5005
5006
5007
5008
5009
5010
5011
5012
5013
5014
5015
5016
5017
5018
5019
5020
5021
5022
5023
5024
5025
5026
5027
5028
5029
5030
5031
5032
5033
5034
5035
5036
5037
5038
5039
5040
5041
5042
5043
5044
5045
5046
5047
5048
5049
5050
5051
5052
5053
5054
5055
5056
5057
5058
5059
5060
5061
5062
5063
5064
5065
5066
5067
5068
5069
5070
5071
5072
5073
5074
5075
5076
5077
5078
5079
5080
5081
5082
5083
5084
5085
5086
5087
5088
5089
5090
5091
5092
5093
5094
5095
5096
5097
5098
5099
5100
5101
5102
5103
5104
5105
5106
5107
5108
5109
5110
5111
5112
5113
5114
5115
5116
5117
5118
5119
5120
5121
5122
5123
5124
5125
5126
5127
5128
5129
5130
5131
5132
5133
5134
5135
5136
5137
5138
5139
5140
5141
5142
5143
5144
5145
5146
5147
5148
5149
5150
5151
5152
5153
5154
5155
5156
5157
5158
5159
5160
5161
5162
5163
5164
5165
5166
5167
5168
5169
5170
5171
5172
5173
5174
5175
5176
5177
5178
5179
5180
5181
5182
5183
5184
5185
5186
5187
5188
5189
5190
5191
5192
5193
5194
5195
5196
5197
5198
5199
5200
5201
5202
5203
5204
5205
5206
5207
5208
5209
5210
5211
5212
5213
5214
5215
5216
5217
5218
5219
5220
5221
5222
5223
5224
5225
5226
5227
5228
5229
5230
5231
5232
5233
5234
5235
5236
5237
5238
5239
5240
5241
5242
5243
5244
5245
5246
5247
5248
5249
5250
5251
5252
5253
5254
5255
5256
5257
5258
5259
5260
5261
5262
5263
5264
5265
5266
5267
5268
5269
5270
5271
5272
5273
5274
5275
5276
5277
5278
5279
5280
5281
5282
5283
5284
5285
5286
5287
5288
5289
5290
5291
5292
5293
5294
5295
5296
5297
5298
5299
5300
5301
5302
5303
5304
5305
5306
5307
5308
5309
5310
5311
5312
5313
5314
5315
5316
5317
5318
5319
5320
5321
5322
5323
5324
5325
5326
5327
5328
5329
5330
5331
5332
5333
5334
5335
5336
5337
5338
5339
5340
5341
5342
5343
5344
5345
5346
5347
5348
5349
5350
5351
5352
5353
5354
5355
5356
5357
5358
5359
5360
5361
5362
5363
5364
5365
5366
5367
5368
5369
5370
5371
5372
5373
5374
5375
5376
5377
5378
5379
5380
5381
5382
5383
5384
5385
5386
5387
5388
5389
5390
5391
5392
5393
5394
5395
5396
5397
5398
5399
5400
5401
5402
5403
5404
5405
5406
5407
5408
5409
5410
5411
5412
5413
5414
5415
5416
5417
5418
5419
5420
5421
5422
5423
5424
5425
5426
5427
5428
5429
5430
5431
5432
5433
5434
5435
5436
5437
5438
5439
5440
5441
5442
5443
5444
5445
5446
5447
5448
5449
5450
5451
5452
5453
5454
5455
5456
5457
5458
5459
5460
5461
5462
5463
5464
5465
5466
5467
5468
5469
5470
5471
5472
5473
5474
5475
5476
5477
5478
5479
5480
5481
5482
5483
5484
5485
5486
5487
5488
5489
5490
5491
5492
5493
5494
5495
5496
5497
5498
5499
5500
5501
5502
5503
5504
5505
5506
5507
5508
5509
5510
5511
5512
5513
5514
5515
5516
5517
5518
5519
5520
5521
5522
5523
5524
5525
5526
5527
5528
5529
5530
5531
5532
5533
5534
5535
5536
5537
5538
5539
5540
5541
5542
5543
5544
5545
5546
5547
5548
5549
5550
5551
5552
5553
5554
5555
5556
5557
5558
5559
5560
5561
5562
5563
5564
5565
5566
5567
5568
5569
5570
5571
5572
5573
5574
5575
5576
5577
5578
5579
5580
5581
5582
5583
5584
5585
5586
5587
5588
5589
5590
5591
5592
5593
5594
5595
5596
5597
5598
5599
5600
5601
5602
5603
5604
5605
5606
5607
5608
5609
5610
5611
5612
5613
5614
5615
5616
5617
5618
5619
5620
5621
5622
5623
5624
5625
5626
5627
5628
5629
5630
5631
5632
5633
5634
5635
5636
5637
5638
5639
5640
5641
5642
5643
5644
5645
5646
5647
5648
5649
5650
5651
5652
5653
5654
5655
5656
5657
5658
5659
5660
5661
5662
5663
5664
5665
5666
5667
5668
5669
5670
5671
5672
5673
5674
5675
5676
5677
5678
5679
5680
5681
5682
5683
5684
5685
5686
5687
5688
5689
5690
5691
5692
5693
5694
5695
5696
5697
5698
5699
5700
5701
5702
5703
5704
5705
5706
5707
5708
5709
5710
5711
5712
5713
5714
5715
5716
5717
5718
5719
5720
5721
5722
5723
5724
5725
5726
5727
5728
5729
5730
5731
5732
5733
5734
5735
5736
5737
5738
5739
5740
5741
5742
5743
5744
5745
5746
5747
5748
5749
5750
5751
5752
5753
5754
5755
5756
5757
5758
5759
5760
5761
5762
5763
5764
5765
5766
5767
5768
5769
5770
5771
5772
5773
5774
5775
5776
5777
5778
5779
5780
5781
5782
5783
5784
5785
5786
5787
5788
5789
5790
5791
5792
5793
5794
5795
5796
5797
5798
5799
5800
5801
5802
5803
5804
5805
5806
5807
5808
5809
5810
5811
5812
5813
5814
5815
5816
5817
5818
5819
5820
5821
5822
5823
5824
5825
5826
5827
5828
5829
5830
5831
5832
5833
5834
5835
5836
5837
5838
5839
5840
5841
5842
5843
5844
5845
5846
5847
5848
5849
5850
5851
5852
5853
5854
5855
5856
5857
5858
5859
5860
5861
5862
5863
5864
5865
5866
5867
5868
5869
5870
5871
5872
5873
5874
5875
5876
5877
5878
5879
5880
5881
5882
5883
5884
5885
5886
5887
5888
5889
5890
5891
5892
5893
5894
5895
5896
5897
5898
5899
5900
5901
5902
5903
5904
5905
5906
5907
5908
5909
5910
5911
5912
5913
5914
5915
5916
5917
5918
5919
5920
5921
5922
5923
5924
5925
5926
5927
5928
5929
5930
5931
5932
5933
5934
5935
5936
5937
5938
5939
5940
5941
5942
5943
5944
5945
5946
5947
5948
5949
5950
5951
5952
5953
5954
5955
5956
5957
5958
5959
5960
5961
5962
5963
5964
5965
5966
5967
5968
5969
5970
5971
5972
5973
5974
5975
5976
5977
5978
5979
5980
5981
5982
5983
5984
5985
5986
5987
5988
5989
5990
5991
5992
5993
5994
5995
5996
5997
5998
5999
6000
6001
6002
6003
6004
6005
6006
6007
6008
6009
6010
6011
6012
6013
6014
6015
6016
6017
6018
6019
6020
6021
6022
6023
6024
6025
6026
6027
6028
6029
6030
6031
6032
6033
6034
6035
6036
6037
6038
6039
6040
6041
6042
6043
6044
6045
6046
6047
6048
6049
6050
6051
6052
6053
6054
6055
6056
6057
6058
6059
6060
6061
6062
6063
6064
6065
6066
6067
6068
6069
6070
6071
6072
6073
6074
6075
6076
6077
6078
6079
6080
6081
6082
6083
6084
6085
6086
6087
6088
6089
6090
6091
6092
6093
6094
6095
6096
6097
6098
6099
6100
6101
6102
6103
6104
6105
6106
6107
6108
6109
6110
6111
6112
6113
6114
6115
6116
6117
6118
6119
6120
6121
6122
6123
6124
6125
6126
6127
6128
6129
6130
6131
6132
6133
6134
6135
6136
6137
6138
6139
6140
6141
6142
6143
6144
6145
6146
6147
6148
6149
6150
6151
6152
6153
6154
6155
6156
6157
6158
6159
6160
6161
6162
6163
6164
6165
6166
6167
6168
6169
6170
6171
6172
6173
6174
6175
6176
6177
6178
6179
6180
6181
6182
6183
6184
6185
6186
6187
6188
6189
6190
6191
6192
6193
6194
6195
6196
6197
6198
6199
6200
6201
6202
6203
6204
6205
6206
6207
6208
6209
6210
6211
6212
6213
6214
6215
6216
6217
6218
6219
6220
6221
6222
6223
6224
6225
6226
6227
6228
6229
6230
6231
6232
6233
6234
6235
6236
6237
6238
6239
6240
6241
6242
6243
6244
6245
6246
6247
6248
6249
6250
6251
6252
6253
6254
6255
6256
6257
6258
6259
6260
6261
6262
6263
6264
6265
6266
6267
6268
6269
6270
6271
6272
6273
6274
6275
6276
6277
6278
6279
6280
6281
6282
6283
6284
6285
6286
6287
6288
6289
6290
6291
6292
6293
6294
6295
6296
6297
6298
6299
6300
6301
6302
6303
6304
6305
6306
6307
6308
6309
6310
6311
6312
6313
6314
6315
6316
6317
6318
6319
6320
6321
6322
6323
6324
6325
6326
6327
6328
6329
6330
6331
6332
6333
6334
6335
6336
6337
6338
6339
6340
6341
6342
6343
6344
6345
6346
6347
6348
6349
6350
6351
6352
6353
6354
6355
6356
6357
6358
6359
6360
6361
6362
6363
6364
6365
6366
6367
6368
6369
6370
6371
6372
6373
6374
6375
6376
6377
6378
6379
6380
6381
6382
6383
6384
6385
6386
6387
6388
6389
6390
6391
6392
6393
6394
6395
6396
6397
6398
6399
6400
6401
6402
6403
6404
6405
6406
6407
6408
6409
6410
6411
6412
6413
6414
6415
6416
6417
6418
6419
6420
6421
6422
6423
6424
6425
6426
6427
6428
6429
6430
6431
6432
6433
6434
6435
6436
6437
6438
6439
6440
6441
6442
6443
6444
6445
6446
6447
6448
6449
6450
6451
6452
6453
6454
6455
6456
6457
6458
6459
6460
6461
6462
6463
6464
6465
6466
6467
6468
6469
6470
6471
6472
6473
6474
6475
6476
6477
6478
6479
6480
6481
6482
6483
6484
6485
6486
6487
6488
6489
6490
6491
6492
6493
6494
6495
6496
6497
6498
6499
6500
6501
6502
6503
6504
6505
6506
6507
6508
6509
6510
6511
6512
6513
6514
6515
6516
6517
6518
6519
6520
6521
6522
6523
6524
6525
6526
6527
6528
6529
6530
6531
6532
6533
6534
6535
6536
6537
6538
6539
6540
6541
6542
6543
6544
6545
6546
6547
6548
6549
6550
6551
6552
6553
6554
6555
6556
6557
6558
6559
6560
6561
6562
6563
6564
6565
6566
6567
6568
6569
6570
6571
6572
6573
6574
6575
6576
6577
6578
6579
6580
6581
6582
6583
6584
6585
6586
6587
6588
6589
6590
6591
6592
6593
6594
6595
6596
6597
6598
6599
6600
6601
6602
6603
6604
6605
6606
6607
6608
6609
6610
6611
6612
6613
6614
6615
6616
6617
6618
6619
6620
6621
6622
6623
6624
6625
6626
6627
6628
6629
6630
6631
6632
6633
6634
6635
6636
6637
6638
6639
6640
6641
6642
6643
6644
6645
6646
6647
6648
6649
6650
6651
6652
6653
6654
6655
6656
6657
6658
6659
6660
6661
6662
6663
6664
6665
6666
6667
6668
6669
6670
6671
6672
6673
6674
6675
6676
6677
6678
6679
6680
6681
6682
6683
6684
6685
6686
6687
6688
6689
6690
6691
6692
6693
6694
6695
6696
6697
6698
6699
6700
6701
6702
6703
6704
6705
6706
6707
6708
6709
6710
6711
6712
6713
6714
6715
6716
6717
6718
6719
6720
6721
6722
6723
6724
6725
6726
6727
6728
6729
6730
6731
6732
6733
6734
6735
6736
6737
6738
6739
6740
6741
6742
6743
6744
6745
6746
6747
6748
6749
6750
6751
6752
6753
6754
6755
6756
6757
6758
6759
6760
6761
6762
6763
6764
6765
6766
6767
6768
6769
6770
6771
6772
6773
6774
6775
6776
6777
6778
6779
6780
6781
6782
6783
6784
6785
6786
6787
6788
6789
6790
6791
6792
6793
6794
6795
6796
6797
6798
6799
6800
6801
6802
6803
6804
6805
6806
6807
6808
6809
6810
6811
6812
6813
6814
6815
6816
6817
6818
6819
6820
6821
6822
6823
6824
6825
6826
6827
6828
6829
6830
6831
6832
6833
6834
6835
6836
6837
6838
6839
6840
6841
6842
6843
6844
6845
6846
6847
6848
6849
6850
6851
6852
6853
6854
6855
6856
6857
6858
6859
6860
6861
6862
6863
6864
6865
6866
6867
6868
6869
6870
6871
6872
6873
6874
6875
6876
6877
6878
6879
6880
6881
6882
6883
6884
6885
6886
6887
6888
6889
6890
6891
6892
6893
6894
6895
6896
6897
6898
6899
6900
6901
6902
6903
6904
6905
6906
6907
6908
6909
6910
6911
6912
6913
6914
6915
6916
6917
6918
6919
6920
6921
6922
6923
6924
6925
6926
6927
6928
6929
6930
6931
6932
6933
6934
6935
6936
6937
6938
6939
6940
6941
6942
6943
6944
6945
6946
6947
6948
6949
6950
6951
6952
6953
6954
6955
6956
6957
6958
6959
6960
6961
6962
6963
6964
6965
6966
6967
6968
6969
6970
6971
6972
6973
6974
6975
6976
6977
6978
6979
6980
6981
6982
6983
6984
6985
6986
6987
6988
6989
6990
6991
6992
6993
6994
6995
6996
6997
6998
6999
7000
7001
7002
7003
7004
7005
7006
7007
7008
7009
7010
7011
7012
7013
7014
7015
7016
7017
7018
7019
7020
7021
7022
7023
7024
7025
7026
7027
7028
7029
7030
7031
7032
7033
7034
7035
7036
7037
7038
7039
7040
7041
7042
7043
7044
7045
7046
7047
7048
7049
7050
7051
7052
7053
7054
7055
7056
7057
7058
7059
7060
7061
7062
7063
7064
7065
7066
7067
7068
7069
7070
7071
7072
7073
7074
7075
7076
7077
7078
7079
7080
7081
7082
7083
7084
7085
7086
7087
7088
7089
7090
7091
7092
7093
7094
7095
7096
7097
7098
7099
7100
7101
7102
7103
7104
7105
7106
7107
7108
7109
7110
7111
7112
7113
7114
7115
7116
7117
7118
7119
7120
7121
7122
7123
7124
7125
7126
7127
7128
7129
7130
7131
7132
7133
7134
7135
7136
7137
7138
7139
7140
7141
7142
7143
7144
7145
7146
7147
7148
7149
7150
7151
7152
7153
7154
7155
7156
7157
7158
7159
7160
7161
7162
7163
7164
7165
7166
7167
7168
7169
7170
7171
7172
7173
7174
7175
7176
7177
7178
7179
7180
7181
7182
7183
7184
7185
7186
7187
7188
7189
7190
7191
7192
7193
7194
7195
7196
7197
7198
7199
7200
7201
7202
7203
7204
7205
7206
7207
7208
7209
7210
7211
7212
7213
7214
7215
7216
7217
7218
7219
7220
7221
7222
7223
7224
7225
7226
7227
7228
7229
7230
7231
7232
7233
7234
7235
7236
7237
7238
7239
7240
7241
7242
7243
7244
7245
7246
7247
7248
7249
7250
7251
7252
7253
7254
7255
7256
7257
7258
7259
7260
7261
7262
7263
7264
7265
7266
7267
7268
7269
7270
7271
7272
7273
7274
7275
7276
7277
7278
7279
7280
7281
7282
7283
7284
7285
7286
7287
7288
7289
7290
7291
7292
7293
7294
7295
7296
7297
7298
7299
7300
7301
7302
7303
7304
7305
7306
7307
7308
7309
7310
7311
7312
7313
7314
7315
7316
7317
7318
7319
7320
7321
7322
7323
7324
7325
7326
7327
7328
7329
7330
7331
7332
7333
7334
7335
7336
7337
7338
7339
7340
7341
7342
7343
7344
7345
7346
7347
7348
7349
7350
7351
7352
7353
7354
7355
7356
7357
7358
7359
7360
7361
7362
7363
7364
7365
7366
7367
7368
7369
7370
7371
7372
7373
7374
7375
7376
7377
7378
7379
7380
7381
7382
7383
7384
7385
7386
7387
7388
7389
7390
7391
7392
7393
7394
7395
7396
7397
7398
7399
7400
7401
7402
7403
7404
7405
7406
7407
7408
7409
7410
7411
7412
7413
7414
7415
7416
7417
7418
7419
7420
7421
7422
7423
7424
7425
7426
7427
7428
7429
7430
7431
7432
7433
7434
7435
7436
7437
7438
7439
7440
7441
7442
7443
7444
7445
7446
7447
7448
7449
7450
7451
7452
7453
7454
7455
7456
7457
7458
7459
7460
7461
7462
7463
7464
7465
7466
7467
7468
7469
7470
7471
7472
7473
7474
7475
7476
7477
7478
7479
7480
7481
7482
7483
7484
7485
7486
7487
7488
7489
7490
7491
7492
7493
7494
7495
7496
7497
7498
J0 2	#cons1[1]
0 2499.75
2500 -1
J1 3	#cons1[2]
0 -2500.25
1 2499.75
2501 -1
J2 3	#cons1[3]
1 -2500.25
2 2499.75
2502 -1
J3 3	#cons1[4]
2 -2500.25
3 2499.75
2503 -1
J4 3	#cons1[5]
3 -2500.25
4 2499.75
2504 -1
J5 3	#cons1[6]
4 -2500.25
5 2499.75
2505 -1
J6 3	#cons1[7]
5 -2500.25
6 2499.75
2506 -1
J7 3	#cons1[8]
6 -2500.25
7 2499.75
2507 -1
J8 3	#cons1[9]
7 -2500.25
8 2499.75
2508 -1
J9 3	#cons1[10]
8 -2500.25
9 2499.75
2509 -1
J10 3	#cons1[11]
9 -2500.25
10 2499.75
2510 -1
J11 3	#cons1[12]
10 -2500.25
11 2499.75
2511 -1
J12 3	#cons1[13]
11 -2500.25
12 2499.75
2512 -1
J13 3	#cons1[14]
12 -2500.25
13 2499.75
2513 -1
J14 3	#cons1[15]
13 -2500.25
14 2499.75
2514 -1
J15 3	#cons1[16]
14 -2500.25
15 2499.75
2515 -1
J16 3	#cons1[17]
15 -2500.25
16 2499.75
2516 -1
J17 3	#cons1[18]
16 -2500.25
17 2499.75
2517 -1
J18 3	#cons1[19]
17 -2500.25
18 2499.75
2518 -1
J19 3	#cons1[20]
18 -2500.25
19 2499.75
2519 -1
J20 3	#cons1[21]
19 -2500.25
20 2499.75
2520 -1
J21 3	#cons1[22]
20 -2500.25
21 2499.75
2521 -1
J22 3	#cons1[23]
21 -2500.25
22 2499.75
2522 -1
J23 3	#cons1[24]
22 -2500.25
23 2499.75
2523 -1
J24 3	#cons1[25]
23 -2500.25
24 2499.75
2524 -1
J25 3	#cons1[26]
24 -2500.25
25 2499.75
2525 -1
J26 3	#cons1[27]
25 -2500.25
26 2499.75
2526 -1
J27 3	#cons1[28]
26 -2500.25
27 2499.75
2527 -1
J28 3	#cons1[29]
27 -2500.25
28 2499.75
2528 -1
J29 3	#cons1[30]
28 -2500.25
29 2499.75
2529 -1
J30 3	#cons1[31]
29 -2500.25
30 2499.75
2530 -1
J31 3	#cons1[32]
30 -2500.25
31 2499.75
2531 -1
J32 3	#cons1[33]
31 -2500.25
32 2499.75
2532 -1
J33 3	#cons1[34]
32 -2500.25
33 2499.75
2533 -1
J34 3	#cons1[35]
33 -2500.25
34 2499.75
2534 -1
J35 3	#cons1[36]
34 -2500.25
35 2499.75
2535 -1
J36 3	#cons1[37]
35 -2500.25
36 2499.75
2536 -1
J37 3	#cons1[38]
36 -2500.25
37 2499.75
2537 -1
J38 3	#cons1[39]
37 -2500.25
38 2499.75
2538 -1
J39 3	#cons1[40]
38 -2500.25
39 2499.75
2539 -1
J40 3	#cons1[41]
39 -2500.25
40 2499.75
2540 -1
J41 3	#cons1[42]
40 -2500.25
41 2499.75
2541 -1
J42 3	#cons1[43]
41 -2500.25
42 2499.75
2542 -1
J43 3	#cons1[44]
42 -2500.25
43 2499.75
2543 -1
J44 3	#cons1[45]
43 -2500.25
44 2499.75
2544 -1
J45 3	#cons1[46]
44 -2500.25
45 2499.75
2545 -1
J46 3	#cons1[47]
45 -2500.25
46 2499.75
2546 -1
J47 3	#cons1[48]
46 -2500.25
47 2499.75
2547 -1
J48 3	#cons1[49]
47 -2500.25
48 2499.75
2548 -1
J49 3	#cons1[50]
48 -2500.25
49 2499.75
2549 -1
J50 3	#cons1[51]
49 -2500.25
50 2499.75
2550 -1
J51 3	#cons1[52]
50 -2500.25
51 2499.75
2551 -1
J52 3	#cons1[53]
51 -2500.25
52 2499.75
2552 -1
J53 3	#cons1[54]
52 -2500.25
53 2499.75
2553 -1
J54 3	#cons1[55]
53 -2500.25
54 2499.75
2554 -1
J55 3	#cons1[56]
54 -2500.25
55 2499.75
2555 -1
J56 3	#cons1[57]
55 -2500.25
56 2499.75
2556 -1
J57 3	#cons1[58]
56 -2500.25
57 2499.75
2557 -1
J58 3	#cons1[59]
57 -2500.25
58 2499.75
2558 -1
J59 3	#cons1[60]
58 -2500.25
59 2499.75
2559 -1
J60 3	#cons1[61]
59 -2500.25
60 2499.75
2560 -1
J61 3	#cons1[62]
60 -2500.25
61 2499.75
2561 -1
J62 3	#cons1[63]
61 -2500.25
62 2499.75
2562 -1
J63 3	#cons1[64]
62 -2500.25
63 2499.75
2563 -1
J64 3	#cons1[65]
63 -2500.25
64 2499.75
2564 -1
J65 3	#cons1[66]
64 -2500.25
65 2499.75
2565 -1
J66 3	#cons1[67]
65 -2500.25
66 2499.75
2566 -1
J67 3	#cons1[68]
66 -2500.25
67 2499.75
2567 -1
J68 3	#cons1[69]
67 -2500.25
68 2499.75
2568 -1
J69 3	#cons1[70]
68 -2500.25
69 2499.75
2569 -1
J70 3	#cons1[71]
69 -2500.25
70 2499.75
2570 -1
J71 3	#cons1[72]
70 -2500.25
71 2499.75
2571 -1
J72 3	#cons1[73]
71 -2500.25
72 2499.75
2572 -1
J73 3	#cons1[74]
72 -2500.25
73 2499.75
2573 -1
J74 3	#cons1[75]
73 -2500.25
74 2499.75
2574 -1
J75 3	#cons1[76]
74 -2500.25
75 2499.75
2575 -1
J76 3	#cons1[77]
75 -2500.25
76 2499.75
2576 -1
J77 3	#cons1[78]
76 -2500.25
77 2499.75
2577 -1
J78 3	#cons1[79]
77 -2500.25
78 2499.75
2578 -1
J79 3	#cons1[80]
78 -2500.25
79 2499.75
2579 -1
J80 3	#cons1[81]
79 -2500.25
80 2499.75
2580 -1
J81 3	#cons1[82]
80 -2500.25
81 2499.75
2581 -1
J82 3	#cons1[83]
81 -2500.25
82 2499.75
2582 -1
J83 3	#cons1[84]
82 -2500.25
83 2499.75
2583 -1
J84 3	#cons1[85]
83 -2500.25
84 2499.75
2584 -1
J85 3	#cons1[86]
84 -2500.25
85 2499.75
2585 -1
J86 3	#cons1[87]
85 -2500.25
86 2499.75
2586 -1
J87 3	#cons1[88]
86 -2500.25
87 2499.75
2587 -1
J88 3	#cons1[89]
87 -2500.25
88 2499.75
2588 -1
J89 3	#cons1[90]
88 -2500.25
89 2499.75
2589 -1
J90 3	#cons1[91]
89 -2500.25
90 2499.75
2590 -1
J91 3	#cons1[92]
90 -2500.25
91 2499.75
2591 -1
J92 3	#cons1[93]
91 -2500.25
92 2499.75
2592 -1
J93 3	#cons1[94]
92 -2500.25
93 2499.75
2593 -1
J94 3	#cons1[95]
93 -2500.25
94 2499.75
2594 -1
J95 3	#cons1[96]
94 -2500.25
95 2499.75
2595 -1
J96 3	#cons1[97]
95 -2500.25
96 2499.75
2596 -1
J97 3	#cons1[98]
96 -2500.25
97 2499.75
2597 -1
J98 3	#cons1[99]
97 -2500.25
98 2499.75
2598 -1
J99 3	#cons1[100]
98 -2500.25
99 2499.75
2599 -1
J100 3	#cons1[101]
99 -2500.25
100 2499.75
2600 -1
J101 3	#cons1[102]
100 -2500.25
101 2499.75
2601 -1
J102 3	#cons1[103]
101 -2500.25
102 2499.75
2602 -1
J103 3	#cons1[104]
102 -2500.25
103 2499.75
2603 -1
J104 3	#cons1[105]
103 -2500.25
104 2499.75
2604 -1
J105 3	#cons1[106]
104 -2500.25
105 2499.75
2605 -1
J106 3	#cons1[107]
105 -2500.25
106 2499.75
2606 -1
J107 3	#cons1[108]
106 -2500.25
107 2499.75
2607 -1
J108 3	#cons1[109]
107 -2500.25
108 2499.75
2608 -1
J109 3	#cons1[110]
108 -2500.25
109 2499.75
2609 -1
J110 3	#cons1[111]
109 -2500.25
110 2499.75
2610 -1
J111 3	#cons1[112]
110 -2500.25
111 2499.75
2611 -1
J112 3	#cons1[113]
111 -2500.25
112 2499.75
2612 -1
J113 3	#cons1[114]
112 -2500.25
113 2499.75
2613 -1
J114 3	#cons1[115]
113 -2500.25
114 2499.75
2614 -1
J115 3	#cons1[116]
114 -2500.25
115 2499.75
2615 -1
J116 3	#cons1[117]
115 -2500.25
116 2499.75
2616 -1
J117 3	#cons1[118]
116 -2500.25
117 2499.75
2617 -1
J118 3	#cons1[119]
117 -2500.25
118 2499.75
2618 -1
J119 3	#cons1[120]
118 -2500.25
119 2499.75
2619 -1
J120 3	#cons1[121]
119 -2500.25
120 2499.75
2620 -1
J121 3	#cons1[122]
120 -2500.25
121 2499.75
2621 -1
J122 3	#cons1[123]
121 -2500.25
122 2499.75
2622 -1
J123 3	#cons1[124]
122 -2500.25
123 2499.75
2623 -1
J124 3	#cons1[125]
123 -2500.25
124 2499.75
2624 -1
J125 3	#cons1[126]
124 -2500.25
125 2499.75
2625 -1
J126 3	#cons1[127]
125 -2500.25
126 2499.75
2626 -1
J127 3	#cons1[128]
126 -2500.25
127 2499.75
2627 -1
J128 3	#cons1[129]
127 -2500.25
128 2499.75
2628 -1
J129 3	#cons1[130]
128 -2500.25
129 2499.75
2629 -1
J130 3	#cons1[131]
129 -2500.25
130 2499.75
2630 -1
J131 3	#cons1[132]
130 -2500.25
131 2499.75
2631 -1
J132 3	#cons1[133]
131 -2500.25
132 2499.75
2632 -1
J133 3	#cons1[134]
132 -2500.25
133 2499.75
2633 -1
J134 3	#cons1[135]
133 -2500.25
134 2499.75
2634 -1
J135 3	#cons1[136]
134 -2500.25
135 2499.75
2635 -1
J136 3	#cons1[137]
135 -2500.25
136 2499.75
2636 -1
J137 3	#cons1[138]
136 -2500.25
137 2499.75
2637 -1
J138 3	#cons1[139]
137 -2500.25
138 2499.75
2638 -1
J139 3	#cons1[140]
138 -2500.25
139 2499.75
2639 -1
J140 3	#cons1[141]
139 -2500.25
140 2499.75
2640 -1
J141 3	#cons1[142]
140 -2500.25
141 2499.75
2641 -1
J142 3	#cons1[143]
141 -2500.25
142 2499.75
2642 -1
J143 3	#cons1[144]
142 -2500.25
143 2499.75
2643 -1
J144 3	#cons1[145]
143 -2500.25
144 2499.75
2644 -1
J145 3	#cons1[146]
144 -2500.25
145 2499.75
2645 -1
J146 3	#cons1[147]
145 -2500.25
146 2499.75
2646 -1
J147 3	#cons1[148]
146 -2500.25
147 2499.75
2647 -1
J148 3	#cons1[149]
147 -2500.25
148 2499.75
2648 -1
J149 3	#cons1[150]
148 -2500.25
149 2499.75
2649 -1
J150 3	#cons1[151]
149 -2500.25
150 2499.75
2650 -1
J151 3	#cons1[152]
150 -2500.25
151 2499.75
2651 -1
J152 3	#cons1[153]
151 -2500.25
152 2499.75
2652 -1
J153 3	#cons1[154]
152 -2500.25
153 2499.75
2653 -1
J154 3	#cons1[155]
153 -2500.25
154 2499.75
2654 -1
J155 3	#cons1[156]
154 -2500.25
155 2499.75
2655 -1
J156 3	#cons1[157]
155 -2500.25
156 2499.75
2656 -1
J157 3	#cons1[158]
156 -2500.25
157 2499.75
2657 -1
J158 3	#cons1[159]
157 -2500.25
158 2499.75
2658 -1
J159 3	#cons1[160]
158 -2500.25
159 2499.75
2659 -1
J160 3	#cons1[161]
159 -2500.25
160 2499.75
2660 -1
J161 3	#cons1[162]
160 -2500.25
161 2499.75
2661 -1
J162 3	#cons1[163]
161 -2500.25
162 2499.75
2662 -1
J163 3	#cons1[164]
162 -2500.25
163 2499.75
2663 -1
J164 3	#cons1[165]
163 -2500.25
164 2499.75
2664 -1
J165 3	#cons1[166]
164 -2500.25
165 2499.75
2665 -1
J166 3	#cons1[167]
165 -2500.25
166 2499.75
2666 -1
J167 3	#cons1[168]
166 -2500.25
167 2499.75
2667 -1
J168 3	#cons1[169]
167 -2500.25
168 2499.75
2668 -1
J169 3	#cons1[170]
168 -2500.25
169 2499.75
2669 -1
J170 3	#cons1[171]
169 -2500.25
170 2499.75
2670 -1
J171 3	#cons1[172]
170 -2500.25
171 2499.75
2671 -1
J172 3	#cons1[173]
171 -2500.25
172 2499.75
2672 -1
J173 3	#cons1[174]
172 -2500.25
173 2499.75
2673 -1
J174 3	#cons1[175]
173 -2500.25
174 2499.75
2674 -1
J175 3	#cons1[176]
174 -2500.25
175 2499.75
2675 -1
J176 3	#cons1[177]
175 -2500.25
176 2499.75
2676 -1
J177 3	#cons1[178]
176 -2500.25
177 2499.75
2677 -1
J178 3	#cons1[179]
177 -2500.25
178 2499.75
2678 -1
J179 3	#cons1[180]
178 -2500.25
179 2499.75
2679 -1
J180 3	#cons1[181]
179 -2500.25
180 2499.75
2680 -1
J181 3	#cons1[182]
180 -2500.25
181 2499.75
2681 -1
J182 3	#cons1[183]
181 -2500.25
182 2499.75
2682 -1
J183 3	#cons1[184]
182 -2500.25
183 2499.75
2683 -1
J184 3	#cons1[185]
183 -2500.25
184 2499.75
2684 -1
J185 3	#cons1[186]
184 -2500.25
185 2499.75
2685 -1
J186 3	#cons1[187]
185 -2500.25
186 2499.75
2686 -1
J187 3	#cons1[188]
186 -2500.25
187 2499.75
2687 -1
J188 3	#cons1[189]
187 -2500.25
188 2499.75
2688 -1
J189 3	#cons1[190]
188 -2500.25
189 2499.75
2689 -1
J190 3	#cons1[191]
189 -2500.25
190 2499.75
2690 -1
J191 3	#cons1[192]
190 -2500.25
191 2499.75
2691 -1
J192 3	#cons1[193]
191 -2500.25
192 2499.75
2692 -1
J193 3	#cons1[194]
192 -2500.25
193 2499.75
2693 -1
J194 3	#cons1[195]
193 -2500.25
194 2499.75
2694 -1
J195 3	#cons1[196]
194 -2500.25
195 2499.75
2695 -1
J196 3	#cons1[197]
195 -2500.25
196 2499.75
2696 -1
J197 3	#cons1[198]
196 -2500.25
197 2499.75
2697 -1
J198 3	#cons1[199]
197 -2500.25
198 2499.75
2698 -1
J199 3	#cons1[200]
198 -2500.25
199 2499.75
2699 -1
J200 3	#cons1[201]
199 -2500.25
200 2499.75
2700 -1
J201 3	#cons1[202]
200 -2500.25
201 2499.75
2701 -1
J202 3	#cons1[203]
201 -2500.25
202 2499.75
2702 -1
J203 3	#cons1[204]
202 -2500.25
203 2499.75
2703 -1
J204 3	#cons1[205]
203 -2500.25
204 2499.75
2704 -1
J205 3	#cons1[206]
204 -2500.25
205 2499.75
2705 -1
J206 3	#cons1[207]
205 -2500.25
206 2499.75
2706 -1
J207 3	#cons1[208]
206 -2500.25
207 2499.75
2707 -1
J208 3	#cons1[209]
207 -2500.25
208 2499.75
2708 -1
J209 3	#cons1[210]
208 -2500.25
209 2499.75
2709 -1
J210 3	#cons1[211]
209 -2500.25
210 2499.75
2710 -1
J211 3	#cons1[212]
210 -2500.25
211 2499.75
2711 -1
J212 3	#cons1[213]
211 -2500.25
212 2499.75
2712 -1
J213 3	#cons1[214]
212 -2500.25
213 2499.75
2713 -1
J214 3	#cons1[215]
213 -2500.25
214 2499.75
2714 -1
J215 3	#cons1[216]
214 -2500.25
215 2499.75
2715 -1
J216 3	#cons1[217]
215 -2500.25
216 2499.75
2716 -1
J217 3	#cons1[218]
216 -2500.25
217 2499.75
2717 -1
J218 3	#cons1[219]
217 -2500.25
218 2499.75
2718 -1
J219 3	#cons1[220]
218 -2500.25
219 2499.75
2719 -1
J220 3	#cons1[221]
219 -2500.25
220 2499.75
2720 -1
J221 3	#cons1[222]
220 -2500.25
221 2499.75
2721 -1
J222 3	#cons1[223]
221 -2500.25
222 2499.75
2722 -1
J223 3	#cons1[224]
222 -2500.25
223 2499.75
2723 -1
J224 3	#cons1[225]
223 -2500.25
224 2499.75
2724 -1
J225 3	#cons1[226]
224 -2500.25
225 2499.75
2725 -1
J226 3	#cons1[227]
225 -2500.25
226 2499.75
2726 -1
J227 3	#cons1[228]
226 -2500.25
227 2499.75
2727 -1
J228 3	#cons1[229]
227 -2500.25
228 2499.75
2728 -1
J229 3	#cons1[230]
228 -2500.25
229 2499.75
2729 -1
J230 3	#cons1[231]
229 -2500.25
230 2499.75
2730 -1
J231 3	#cons1[232]
230 -2500.25
231 2499.75
2731 -1
J232 3	#cons1[233]
231 -2500.25
232 2499.75
2732 -1
J233 3	#cons1[234]
232 -2500.25
233 2499.75
2733 -1
J234 3	#cons1[235]
233 -2500.25
234 2499.75
2734 -1
J235 3	#cons1[236]
234 -2500.25
235 2499.75
2735 -1
J236 3	#cons1[237]
235 -2500.25
236 2499.75
2736 -1
J237 3	#cons1[238]
236 -2500.25
237 2499.75
2737 -1
J238 3	#cons1[239]
237 -2500.25
238 2499.75
2738 -1
J239 3	#cons1[240]
238 -2500.25
239 2499.75
2739 -1
J240 3	#cons1[241]
239 -2500.25
240 2499.75
2740 -1
J241 3	#cons1[242]
240 -2500.25
241 2499.75
2741 -1
J242 3	#cons1[243]
241 -2500.25
242 2499.75
2742 -1
J243 3	#cons1[244]
242 -2500.25
243 2499.75
2743 -1
J244 3	#cons1[245]
243 -2500.25
244 2499.75
2744 -1
J245 3	#cons1[246]
244 -2500.25
245 2499.75
2745 -1
J246 3	#cons1[247]
245 -2500.25
246 2499.75
2746 -1
J247 3	#cons1[248]
246 -2500.25
247 2499.75
2747 -1
J248 3	#cons1[249]
247 -2500.25
248 2499.75
2748 -1
J249 3	#cons1[250]
248 -2500.25
249 2499.75
2749 -1
J250 3	#cons1[251]
249 -2500.25
250 2499.75
2750 -1
J251 3	#cons1[252]
250 -2500.25
251 2499.75
2751 -1
J252 3	#cons1[253]
251 -2500.25
252 2499.75
2752 -1
J253 3	#cons1[254]
252 -2500.25
253 2499.75
2753 -1
J254 3	#cons1[255]
253 -2500.25
254 2499.75
2754 -1
J255 3	#cons1[256]
254 -2500.25
255 2499.75
2755 -1
J256 3	#cons1[257]
255 -2500.25
256 2499.75
2756 -1
J257 3	#cons1[258]
256 -2500.25
257 2499.75
2757 -1
J258 3	#cons1[259]
257 -2500.25
258 2499.75
2758 -1
J259 3	#cons1[260]
258 -2500.25
259 2499.75
2759 -1
J260 3	#cons1[261]
259 -2500.25
260 2499.75
2760 -1
J261 3	#cons1[262]
260 -2500.25
261 2499.75
2761 -1
J262 3	#cons1[263]
261 -2500.25
262 2499.75
2762 -1
J263 3	#cons1[264]
262 -2500.25
263 2499.75
2763 -1
J264 3	#cons1[265]
263 -2500.25
264 2499.75
2764 -1
J265 3	#cons1[266]
264 -2500.25
265 2499.75
2765 -1
J266 3	#cons1[267]
265 -2500.25
266 2499.75
2766 -1
J267 3	#cons1[268]
266 -2500.25
267 2499.75
2767 -1
J268 3	#cons1[269]
267 -2500.25
268 2499.75
2768 -1
J269 3	#cons1[270]
268 -2500.25
269 2499.75
2769 -1
J270 3	#cons1[271]
269 -2500.25
270 2499.75
2770 -1
J271 3	#cons1[272]
270 -2500.25
271 2499.75
2771 -1
J272 3	#cons1[273]
271 -2500.25
272 2499.75
2772 -1
J273 3	#cons1[274]
272 -2500.25
273 2499.75
2773 -1
J274 3	#cons1[275]
273 -2500.25
274 2499.75
2774 -1
J275 3	#cons1[276]
274 -2500.25
275 2499.75
2775 -1
J276 3	#cons1[277]
275 -2500.25
276 2499.75
2776 -1
J277 3	#cons1[278]
276 -2500.25
277 2499.75
2777 -1
J278 3	#cons1[279]
277 -2500.25
278 2499.75
2778 -1
J279 3	#cons1[280]
278 -2500.25
279 2499.75
2779 -1
J280 3	#cons1[281]
279 -2500.25
280 2499.75
2780 -1
J281 3	#cons1[282]
280 -2500.25
281 2499.75
2781 -1
J282 3	#cons1[283]
281 -2500.25
282 2499.75
2782 -1
J283 3	#cons1[284]
282 -2500.25
283 2499.75
2783 -1
J284 3	#cons1[285]
283 -2500.25
284 2499.75
2784 -1
J285 3	#cons1[286]
284 -2500.25
285 2499.75
2785 -1
J286 3	#cons1[287]
285 -2500.25
286 2499.75
2786 -1
J287 3	#cons1[288]
286 -2500.25
287 2499.75
2787 -1
J288 3	#cons1[289]
287 -2500.25
288 2499.75
2788 -1
J289 3	#cons1[290]
288 -2500.25
289 2499.75
2789 -1
J290 3	#cons1[291]
289 -2500.25
290 2499.75
2790 -1
J291 3	#cons1[292]
290 -2500.25
291 2499.75
2791 -1
J292 3	#cons1[293]
291 -2500.25
292 2499.75
2792 -1
J293 3	#cons1[294]
292 -2500.25
293 2499.75
2793 -1
J294 3	#cons1[295]
293 -2500.25
294 2499.75
2794 -1
J295 3	#cons1[296]
294 -2500.25
295 2499.75
2795 -1
J296 3	#cons1[297]
295 -2500.25
296 2499.75
2796 -1
J297 3	#cons1[298]
296 -2500.25
297 2499.75
2797 -1
J298 3	#cons1[299]
297 -2500.25
298 2499.75
2798 -1
J299 3	#cons1[300]
298 -2500.25
299 2499.75
2799 -1
J300 3	#cons1[301]
299 -2500.25
300 2499.75
2800 -1
J301 3	#cons1[302]
300 -2500.25
301 2499.75
2801 -1
J302 3	#cons1[303]
301 -2500.25
302 2499.75
2802 -1
J303 3	#cons1[304]
302 -2500.25
303 2499.75
2803 -1
J304 3	#cons1[305]
303 -2500.25
304 2499.75
2804 -1
J305 3	#cons1[306]
304 -2500.25
305 2499.75
2805 -1
J306 3	#cons1[307]
305 -2500.25
306 2499.75
2806 -1
J307 3	#cons1[308]
306 -2500.25
307 2499.75
2807 -1
J308 3	#cons1[309]
307 -2500.25
308 2499.75
2808 -1
J309 3	#cons1[310]
308 -2500.25
309 2499.75
2809 -1
J310 3	#cons1[311]
309 -2500.25
310 2499.75
2810 -1
J311 3	#cons1[312]
310 -2500.25
311 2499.75
2811 -1
J312 3	#cons1[313]
311 -2500.25
312 2499.75
2812 -1
J313 3	#cons1[314]
312 -2500.25
313 2499.75
2813 -1
J314 3	#cons1[315]
313 -2500.25
314 2499.75
2814 -1
J315 3	#cons1[316]
314 -2500.25
315 2499.75
2815 -1
J316 3	#cons1[317]
315 -2500.25
316 2499.75
2816 -1
J317 3	#cons1[318]
316 -2500.25
317 2499.75
2817 -1
J318 3	#cons1[319]
317 -2500.25
318 2499.75
2818 -1
J319 3	#cons1[320]
318 -2500.25
319 2499.75
2819 -1
J320 3	#cons1[321]
319 -2500.25
320 2499.75
2820 -1
J321 3	#cons1[322]
320 -2500.25
321 2499.75
2821 -1
J322 3	#cons1[323]
321 -2500.25
322 2499.75
2822 -1
J323 3	#cons1[324]
322 -2500.25
323 2499.75
2823 -1
J324 3	#cons1[325]
323 -2500.25
324 2499.75
2824 -1
J325 3	#cons1[326]
324 -2500.25
325 2499.75
2825 -1
J326 3	#cons1[327]
325 -2500.25
326 2499.75
2826 -1
J327 3	#cons1[328]
326 -2500.25
327 2499.75
2827 -1
J328 3	#cons1[329]
327 -2500.25
328 2499.75
2828 -1
J329 3	#cons1[330]
328 -2500.25
329 2499.75
2829 -1
J330 3	#cons1[331]
329 -2500.25
330 2499.75
2830 -1
J331 3	#cons1[332]
330 -2500.25
331 2499.75
2831 -1
J332 3	#cons1[333]
331 -2500.25
332 2499.75
2832 -1
J333 3	#cons1[334]
332 -2500.25
333 2499.75
2833 -1
J334 3	#cons1[335]
333 -2500.25
334 2499.75
2834 -1
J335 3	#cons1[336]
334 -2500.25
335 2499.75
2835 -1
J336 3	#cons1[337]
335 -2500.25
336 2499.75
2836 -1
J337 3	#cons1[338]
336 -2500.25
337 2499.75
2837 -1
J338 3	#cons1[339]
337 -2500.25
338 2499.75
2838 -1
J339 3	#cons1[340]
338 -2500.25
339 2499.75
2839 -1
J340 3	#cons1[341]
339 -2500.25
340 2499.75
2840 -1
J341 3	#cons1[342]
340 -2500.25
341 2499.75
2841 -1
J342 3	#cons1[343]
341 -2500.25
342 2499.75
2842 -1
J343 3	#cons1[344]
342 -2500.25
343 2499.75
2843 -1
J344 3	#cons1[345]
343 -2500.25
344 2499.75
2844 -1
J345 3	#cons1[346]
344 -2500.25
345 2499.75
2845 -1
J346 3	#cons1[347]
345 -2500.25
346 2499.75
2846 -1
J347 3	#cons1[348]
346 -2500.25
347 2499.75
2847 -1
J348 3	#cons1[349]
347 -2500.25
348 2499.75
2848 -1
J349 3	#cons1[350]
348 -2500.25
349 2499.75
2849 -1
J350 3	#cons1[351]
349 -2500.25
350 2499.75
2850 -1
J351 3	#cons1[352]
350 -2500.25
351 2499.75
2851 -1
J352 3	#cons1[353]
351 -2500.25
352 2499.75
2852 -1
J353 3	#cons1[354]
352 -2500.25
353 2499.75
2853 -1
J354 3	#cons1[355]
353 -2500.25
354 2499.75
2854 -1
J355 3	#cons1[356]
354 -2500.25
355 2499.75
2855 -1
J356 3	#cons1[357]
355 -2500.25
356 2499.75
2856 -1
J357 3	#cons1[358]
356 -2500.25
357 2499.75
2857 -1
J358 3	#cons1[359]
357 -2500.25
358 2499.75
2858 -1
J359 3	#cons1[360]
358 -2500.25
359 2499.75
2859 -1
J360 3	#cons1[361]
359 -2500.25
360 2499.75
2860 -1
J361 3	#cons1[362]
360 -2500.25
361 2499.75
2861 -1
J362 3	#cons1[363]
361 -2500.25
362 2499.75
2862 -1
J363 3	#cons1[364]
362 -2500.25
363 2499.75
2863 -1
J364 3	#cons1[365]
363 -2500.25
364 2499.75
2864 -1
J365 3	#cons1[366]
364 -2500.25
365 2499.75
2865 -1
J366 3	#cons1[367]
365 -2500.25
366 2499.75
2866 -1
J367 3	#cons1[368]
366 -2500.25
367 2499.75
2867 -1
J368 3	#cons1[369]
367 -2500.25
368 2499.75
2868 -1
J369 3	#cons1[370]
368 -2500.25
369 2499.75
2869 -1
J370 3	#cons1[371]
369 -2500.25
370 2499.75
2870 -1
J371 3	#cons1[372]
370 -2500.25
371 2499.75
2871 -1
J372 3	#cons1[373]
371 -2500.25
372 2499.75
2872 -1
J373 3	#cons1[374]
372 -2500.25
373 2499.75
2873 -1
J374 3	#cons1[375]
373 -2500.25
374 2499.75
2874 -1
J375 3	#cons1[376]
374 -2500.25
375 2499.75
2875 -1
J376 3	#cons1[377]
375 -2500.25
376 2499.75
2876 -1
J377 3	#cons1[378]
376 -2500.25
377 2499.75
2877 -1
J378 3	#cons1[379]
377 -2500.25
378 2499.75
2878 -1
J379 3	#cons1[380]
378 -2500.25
379 2499.75
2879 -1
J380 3	#cons1[381]
379 -2500.25
380 2499.75
2880 -1
J381 3	#cons1[382]
380 -2500.25
381 2499.75
2881 -1
J382 3	#cons1[383]
381 -2500.25
382 2499.75
2882 -1
J383 3	#cons1[384]
382 -2500.25
383 2499.75
2883 -1
J384 3	#cons1[385]
383 -2500.25
384 2499.75
2884 -1
J385 3	#cons1[386]
384 -2500.25
385 2499.75
2885 -1
J386 3	#cons1[387]
385 -2500.25
386 2499.75
2886 -1
J387 3	#cons1[388]
386 -2500.25
387 2499.75
2887 -1
J388 3	#cons1[389]
387 -2500.25
388 2499.75
2888 -1
J389 3	#cons1[390]
388 -2500.25
389 2499.75
2889 -1
J390 3	#cons1[391]
389 -2500.25
390 2499.75
2890 -1
J391 3	#cons1[392]
390 -2500.25
391 2499.75
2891 -1
J392 3	#cons1[393]
391 -2500.25
392 2499.75
2892 -1
J393 3	#cons1[394]
392 -2500.25
393 2499.75
2893 -1
J394 3	#cons1[395]
393 -2500.25
394 2499.75
2894 -1
J395 3	#cons1[396]
394 -2500.25
395 2499.75
2895 -1
J396 3	#cons1[397]
395 -2500.25
396 2499.75
2896 -1
J397 3	#cons1[398]
396 -2500.25
397 2499.75
2897 -1
J398 3	#cons1[399]
397 -2500.25
398 2499.75
2898 -1
J399 3	#cons1[400]
398 -2500.25
399 2499.75
2899 -1
J400 3	#cons1[401]
399 -2500.25
400 2499.75
2900 -1
J401 3	#cons1[402]
400 -2500.25
401 2499.75
2901 -1
J402 3	#cons1[403]
401 -2500.25
402 2499.75
2902 -1
J403 3	#cons1[404]
402 -2500.25
403 2499.75
2903 -1
J404 3	#cons1[405]
403 -2500.25
404 2499.75
2904 -1
J405 3	#cons1[406]
404 -2500.25
405 2499.75
2905 -1
J406 3	#cons1[407]
405 -2500.25
406 2499.75
2906 -1
J407 3	#cons1[408]
406 -2500.25
407 2499.75
2907 -1
J408 3	#cons1[409]
407 -2500.25
408 2499.75
2908 -1
J409 3	#cons1[410]
408 -2500.25
409 2499.75
2909 -1
J410 3	#cons1[411]
409 -2500.25
410 2499.75
2910 -1
J411 3	#cons1[412]
410 -2500.25
411 2499.75
2911 -1
J412 3	#cons1[413]
411 -2500.25
412 2499.75
2912 -1
J413 3	#cons1[414]
412 -2500.25
413 2499.75
2913 -1
J414 3	#cons1[415]
413 -2500.25
414 2499.75
2914 -1
J415 3	#cons1[416]
414 -2500.25
415 2499.75
2915 -1
J416 3	#cons1[417]
415 -2500.25
416 2499.75
2916 -1
J417 3	#cons1[418]
416 -2500.25
417 2499.75
2917 -1
J418 3	#cons1[419]
417 -2500.25
418 2499.75
2918 -1
J419 3	#cons1[420]
418 -2500.25
419 2499.75
2919 -1
J420 3	#cons1[421]
419 -2500.25
420 2499.75
2920 -1
J421 3	#cons1[422]
420 -2500.25
421 2499.75
2921 -1
J422 3	#cons1[423]
421 -2500.25
422 2499.75
2922 -1
J423 3	#cons1[424]
422 -2500.25
423 2499.75
2923 -1
J424 3	#cons1[425]
423 -2500.25
424 2499.75
2924 -1
J425 3	#cons1[426]
424 -2500.25
425 2499.75
2925 -1
J426 3	#cons1[427]
425 -2500.25
426 2499.75
2926 -1
J427 3	#cons1[428]
426 -2500.25
427 2499.75
2927 -1
J428 3	#cons1[429]
427 -2500.25
428 2499.75
2928 -1
J429 3	#cons1[430]
428 -2500.25
429 2499.75
2929 -1
J430 3	#cons1[431]
429 -2500.25
430 2499.75
2930 -1
J431 3	#cons1[432]
430 -2500.25
431 2499.75
2931 -1
J432 3	#cons1[433]
431 -2500.25
432 2499.75
2932 -1
J433 3	#cons1[434]
432 -2500.25
433 2499.75
2933 -1
J434 3	#cons1[435]
433 -2500.25
434 2499.75
2934 -1
J435 3	#cons1[436]
434 -2500.25
435 2499.75
2935 -1
J436 3	#cons1[437]
435 -2500.25
436 2499.75
2936 -1
J437 3	#cons1[438]
436 -2500.25
437 2499.75
2937 -1
J438 3	#cons1[439]
437 -2500.25
438 2499.75
2938 -1
J439 3	#cons1[440]
438 -2500.25
439 2499.75
2939 -1
J440 3	#cons1[441]
439 -2500.25
440 2499.75
2940 -1
J441 3	#cons1[442]
440 -2500.25
441 2499.75
2941 -1
J442 3	#cons1[443]
441 -2500.25
442 2499.75
2942 -1
J443 3	#cons1[444]
442 -2500.25
443 2499.75
2943 -1
J444 3	#cons1[445]
443 -2500.25
444 2499.75
2944 -1
J445 3	#cons1[446]
444 -2500.25
445 2499.75
2945 -1
J446 3	#cons1[447]
445 -2500.25
446 2499.75
2946 -1
J447 3	#cons1[448]
446 -2500.25
447 2499.75
2947 -1
J448 3	#cons1[449]
447 -2500.25
448 2499.75
2948 -1
J449 3	#cons1[450]
448 -2500.25
449 2499.75
2949 -1
J450 3	#cons1[451]
449 -2500.25
450 2499.75
2950 -1
J451 3	#cons1[452]
450 -2500.25
451 2499.75
2951 -1
J452 3	#cons1[453]
451 -2500.25
452 2499.75
2952 -1
J453 3	#cons1[454]
452 -2500.25
453 2499.75
2953 -1
J454 3	#cons1[455]
453 -2500.25
454 2499.75
2954 -1
J455 3	#cons1[456]
454 -2500.25
455 2499.75
2955 -1
J456 3	#cons1[457]
455 -2500.25
456 2499.75
2956 -1
J457 3	#cons1[458]
456 -2500.25
457 2499.75
2957 -1
J458 3	#cons1[459]
457 -2500.25
458 2499.75
2958 -1
J459 3	#cons1[460]
458 -2500.25
459 2499.75
2959 -1
J460 3	#cons1[461]
459 -2500.25
460 2499.75
2960 -1
J461 3	#cons1[462]
460 -2500.25
461 2499.75
2961 -1
J462 3	#cons1[463]
461 -2500.25
462 2499.75
2962 -1
J463 3	#cons1[464]
462 -2500.25
463 2499.75
2963 -1
J464 3	#cons1[465]
463 -2500.25
464 2499.75
2964 -1
J465 3	#cons1[466]
464 -2500.25
465 2499.75
2965 -1
J466 3	#cons1[467]
465 -2500.25
466 2499.75
2966 -1
J467 3	#cons1[468]
466 -2500.25
467 2499.75
2967 -1
J468 3	#cons1[469]
467 -2500.25
468 2499.75
2968 -1
J469 3	#cons1[470]
468 -2500.25
469 2499.75
2969 -1
J470 3	#cons1[471]
469 -2500.25
470 2499.75
2970 -1
J471 3	#cons1[472]
470 -2500.25
471 2499.75
2971 -1
J472 3	#cons1[473]
471 -2500.25
472 2499.75
2972 -1
J473 3	#cons1[474]
472 -2500.25
473 2499.75
2973 -1
J474 3	#cons1[475]
473 -2500.25
474 2499.75
2974 -1
J475 3	#cons1[476]
474 -2500.25
475 2499.75
2975 -1
J476 3	#cons1[477]
475 -2500.25
476 2499.75
2976 -1
J477 3	#cons1[478]
476 -2500.25
477 2499.75
2977 -1
J478 3	#cons1[479]
477 -2500.25
478 2499.75
2978 -1
J479 3	#cons1[480]
478 -2500.25
479 2499.75
2979 -1
J480 3	#cons1[481]
479 -2500.25
480 2499.75
2980 -1
J481 3	#cons1[482]
480 -2500.25
481 2499.75
2981 -1
J482 3	#cons1[483]
481 -2500.25
482 2499.75
2982 -1
J483 3	#cons1[484]
482 -2500.25
483 2499.75
2983 -1
J484 3	#cons1[485]
483 -2500.25
484 2499.75
2984 -1
J485 3	#cons1[486]
484 -2500.25
485 2499.75
2985 -1
J486 3	#cons1[487]
485 -2500.25
486 2499.75
2986 -1
J487 3	#cons1[488]
486 -2500.25
487 2499.75
2987 -1
J488 3	#cons1[489]
487 -2500.25
488 2499.75
2988 -1
J489 3	#cons1[490]
488 -2500.25
489 2499.75
2989 -1
J490 3	#cons1[491]
489 -2500.25
490 2499.75
2990 -1
J491 3	#cons1[492]
490 -2500.25
491 2499.75
2991 -1
J492 3	#cons1[493]
491 -2500.25
492 2499.75
2992 -1
J493 3	#cons1[494]
492 -2500.25
493 2499.75
2993 -1
J494 3	#cons1[495]
493 -2500.25
494 2499.75
2994 -1
J495 3	#cons1[496]
494 -2500.25
495 2499.75
2995 -1
J496 3	#cons1[497]
495 -2500.25
496 2499.75
2996 -1
J497 3	#cons1[498]
496 -2500.25
497 2499.75
2997 -1
J498 3	#cons1[499]
497 -2500.25
498 2499.75
2998 -1
J499 3	#cons1[500]
498 -2500.25
499 2499.75
2999 -1
J500 3	#cons1[501]
499 -2500.25
500 2499.75
3000 -1
J501 3	#cons1[502]
500 -2500.25
501 2499.75
3001 -1
J502 3	#cons1[503]
501 -2500.25
502 2499.75
3002 -1
J503 3	#cons1[504]
502 -2500.25
503 2499.75
3003 -1
J504 3	#cons1[505]
503 -2500.25
504 2499.75
3004 -1
J505 3	#cons1[506]
504 -2500.25
505 2499.75
3005 -1
J506 3	#cons1[507]
505 -2500.25
506 2499.75
3006 -1
J507 3	#cons1[508]
506 -2500.25
507 2499.75
3007 -1
J508 3	#cons1[509]
507 -2500.25
508 2499.75
3008 -1
J509 3	#cons1[510]
508 -2500.25
509 2499.75
3009 -1
J510 3	#cons1[511]
509 -2500.25
510 2499.75
3010 -1
J511 3	#cons1[512]
510 -2500.25
511 2499.75
3011 -1
J512 3	#cons1[513]
511 -2500.25
512 2499.75
3012 -1
J513 3	#cons1[514]
512 -2500.25
513 2499.75
3013 -1
J514 3	#cons1[515]
513 -2500.25
514 2499.75
3014 -1
J515 3	#cons1[516]
514 -2500.25
515 2499.75
3015 -1
J516 3	#cons1[517]
515 -2500.25
516 2499.75
3016 -1
J517 3	#cons1[518]
516 -2500.25
517 2499.75
3017 -1
J518 3	#cons1[519]
517 -2500.25
518 2499.75
3018 -1
J519 3	#cons1[520]
518 -2500.25
519 2499.75
3019 -1
J520 3	#cons1[521]
519 -2500.25
520 2499.75
3020 -1
J521 3	#cons1[522]
520 -2500.25
521 2499.75
3021 -1
J522 3	#cons1[523]
521 -2500.25
522 2499.75
3022 -1
J523 3	#cons1[524]
522 -2500.25
523 2499.75
3023 -1
J524 3	#cons1[525]
523 -2500.25
524 2499.75
3024 -1
J525 3	#cons1[526]
524 -2500.25
525 2499.75
3025 -1
J526 3	#cons1[527]
525 -2500.25
526 2499.75
3026 -1
J527 3	#cons1[528]
526 -2500.25
527 2499.75
3027 -1
J528 3	#cons1[529]
527 -2500.25
528 2499.75
3028 -1
J529 3	#cons1[530]
528 -2500.25
529 2499.75
3029 -1
J530 3	#cons1[531]
529 -2500.25
530 2499.75
3030 -1
J531 3	#cons1[532]
530 -2500.25
531 2499.75
3031 -1
J532 3	#cons1[533]
531 -2500.25
532 2499.75
3032 -1
J533 3	#cons1[534]
532 -2500.25
533 2499.75
3033 -1
J534 3	#cons1[535]
533 -2500.25
534 2499.75
3034 -1
J535 3	#cons1[536]
534 -2500.25
535 2499.75
3035 -1
J536 3	#cons1[537]
535 -2500.25
536 2499.75
3036 -1
J537 3	#cons1[538]
536 -2500.25
537 2499.75
3037 -1
J538 3	#cons1[539]
537 -2500.25
538 2499.75
3038 -1
J539 3	#cons1[540]
538 -2500.25
539 2499.75
3039 -1
J540 3	#cons1[541]
539 -2500.25
540 2499.75
3040 -1
J541 3	#cons1[542]
540 -2500.25
541 2499.75
3041 -1
J542 3	#cons1[543]
541 -2500.25
542 2499.75
3042 -1
J543 3	#cons1[544]
542 -2500.25
543 2499.75
3043 -1
J544 3	#cons1[545]
543 -2500.25
544 2499.75
3044 -1
J545 3	#cons1[546]
544 -2500.25
545 2499.75
3045 -1
J546 3	#cons1[547]
545 -2500.25
546 2499.75
3046 -1
J547 3	#cons1[548]
546 -2500.25
547 2499.75
3047 -1
J548 3	#cons1[549]
547 -2500.25
548 2499.75
3048 -1
J549 3	#cons1[550]
548 -2500.25
549 2499.75
3049 -1
J550 3	#cons1[551]
549 -2500.25
550 2499.75
3050 -1
J551 3	#cons1[552]
550 -2500.25
551 2499.75
3051 -1
J552 3	#cons1[553]
551 -2500.25
552 2499.75
3052 -1
J553 3	#cons1[554]
552 -2500.25
553 2499.75
3053 -1
J554 3	#cons1[555]
553 -2500.25
554 2499.75
3054 -1
J555 3	#cons1[556]
554 -2500.25
555 2499.75
3055 -1
J556 3	#cons1[557]
555 -2500.25
556 2499.75
3056 -1
J557 3	#cons1[558]
556 -2500.25
557 2499.75
3057 -1
J558 3	#cons1[559]
557 -2500.25
558 2499.75
3058 -1
J559 3	#cons1[560]
558 -2500.25
559 2499.75
3059 -1
J560 3	#cons1[561]
559 -2500.25
560 2499.75
3060 -1
J561 3	#cons1[562]
560 -2500.25
561 2499.75
3061 -1
J562 3	#cons1[563]
561 -2500.25
562 2499.75
3062 -1
J563 3	#cons1[564]
562 -2500.25
563 2499.75
3063 -1
J564 3	#cons1[565]
563 -2500.25
564 2499.75
3064 -1
J565 3	#cons1[566]
564 -2500.25
565 2499.75
3065 -1
J566 3	#cons1[567]
565 -2500.25
566 2499.75
3066 -1
J567 3	#cons1[568]
566 -2500.25
567 2499.75
3067 -1
J568 3	#cons1[569]
567 -2500.25
568 2499.75
3068 -1
J569 3	#cons1[570]
568 -2500.25
569 2499.75
3069 -1
J570 3	#cons1[571]
569 -2500.25
570 2499.75
3070 -1
J571 3	#cons1[572]
570 -2500.25
571 2499.75
3071 -1
J572 3	#cons1[573]
571 -2500.25
572 2499.75
3072 -1
J573 3	#cons1[574]
572 -2500.25
573 2499.75
3073 -1
J574 3	#cons1[575]
573 -2500.25
574 2499.75
3074 -1
J575 3	#cons1[576]
574 -2500.25
575 2499.75
3075 -1
J576 3	#cons1[577]
575 -2500.25
576 2499.75
3076 -1
J577 3	#cons1[578]
576 -2500.25
577 2499.75
3077 -1
J578 3	#cons1[579]
577 -2500.25
578 2499.75
3078 -1
J579 3	#cons1[580]
578 -2500.25
579 2499.75
3079 -1
J580 3	#cons1[581]
579 -2500.25
580 2499.75
3080 -1
J581 3	#cons1[582]
580 -2500.25
581 2499.75
3081 -1
J582 3	#cons1[583]
581 -2500.25
582 2499.75
3082 -1
J583 3	#cons1[584]
582 -2500.25
583 2499.75
3083 -1
J584 3	#cons1[585]
583 -2500.25
584 2499.75
3084 -1
J585 3	#cons1[586]
584 -2500.25
585 2499.75
3085 -1
J586 3	#cons1[587]
585 -2500.25
586 2499.75
3086 -1
J587 3	#cons1[588]
586 -2500.25
587 2499.75
3087 -1
J588 3	#cons1[589]
587 -2500.25
588 2499.75
3088 -1
J589 3	#cons1[590]
588 -2500.25
589 2499.75
3089 -1
J590 3	#cons1[591]
589 -2500.25
590 2499.75
3090 -1
J591 3	#cons1[592]
590 -2500.25
591 2499.75
3091 -1
J592 3	#cons1[593]
591 -2500.25
592 2499.75
3092 -1
J593 3	#cons1[594]
592 -2500.25
593 2499.75
3093 -1
J594 3	#cons1[595]
593 -2500.25
594 2499.75
3094 -1
J595 3	#cons1[596]
594 -2500.25
595 2499.75
3095 -1
J596 3	#cons1[597]
595 -2500.25
596 2499.75
3096 -1
J597 3	#cons1[598]
596 -2500.25
597 2499.75
3097 -1
J598 3	#cons1[599]
597 -2500.25
598 2499.75
3098 -1
J599 3	#cons1[600]
598 -2500.25
599 2499.75
3099 -1
J600 3	#cons1[601]
599 -2500.25
600 2499.75
3100 -1
J601 3	#cons1[602]
600 -2500.25
601 2499.75
3101 -1
J602 3	#cons1[603]
601 -2500.25
602 2499.75
3102 -1
J603 3	#cons1[604]
602 -2500.25
603 2499.75
3103 -1
J604 3	#cons1[605]
603 -2500.25
604 2499.75
3104 -1
J605 3	#cons1[606]
604 -2500.25
605 2499.75
3105 -1
J606 3	#cons1[607]
605 -2500.25
606 2499.75
3106 -1
J607 3	#cons1[608]
606 -2500.25
607 2499.75
3107 -1
J608 3	#cons1[609]
607 -2500.25
608 2499.75
3108 -1
J609 3	#cons1[610]
608 -2500.25
609 2499.75
3109 -1
J610 3	#cons1[611]
609 -2500.25
610 2499.75
3110 -1
J611 3	#cons1[612]
610 -2500.25
611 2499.75
3111 -1
J612 3	#cons1[613]
611 -2500.25
612 2499.75
3112 -1
J613 3	#cons1[614]
612 -2500.25
613 2499.75
3113 -1
J614 3	#cons1[615]
613 -2500.25
614 2499.75
3114 -1
J615 3	#cons1[616]
614 -2500.25
615 2499.75
3115 -1
J616 3	#cons1[617]
615 -2500.25
616 2499.75
3116 -1
J617 3	#cons1[618]
616 -2500.25
617 2499.75
3117 -1
J618 3	#cons1[619]
617 -2500.25
618 2499.75
3118 -1
J619 3	#cons1[620]
618 -2500.25
619 2499.75
3119 -1
J620 3	#cons1[621]
619 -2500.25
620 2499.75
3120 -1
J621 3	#cons1[622]
620 -2500.25
621 2499.75
3121 -1
J622 3	#cons1[623]
621 -2500.25
622 2499.75
3122 -1
J623 3	#cons1[624]
622 -2500.25
623 2499.75
3123 -1
J624 3	#cons1[625]
623 -2500.25
624 2499.75
3124 -1
J625 3	#cons1[626]
624 -2500.25
625 2499.75
3125 -1
J626 3	#cons1[627]
625 -2500.25
626 2499.75
3126 -1
J627 3	#cons1[628]
626 -2500.25
627 2499.75
3127 -1
J628 3	#cons1[629]
627 -2500.25
628 2499.75
3128 -1
J629 3	#cons1[630]
628 -2500.25
629 2499.75
3129 -1
J630 3	#cons1[631]
629 -2500.25
630 2499.75
3130 -1
J631 3	#cons1[632]
630 -2500.25
631 2499.75
3131 -1
J632 3	#cons1[633]
631 -2500.25
632 2499.75
3132 -1
J633 3	#cons1[634]
632 -2500.25
633 2499.75
3133 -1
J634 3	#cons1[635]
633 -2500.25
634 2499.75
3134 -1
J635 3	#cons1[636]
634 -2500.25
635 2499.75
3135 -1
J636 3	#cons1[637]
635 -2500.25
636 2499.75
3136 -1
J637 3	#cons1[638]
636 -2500.25
637 2499.75
3137 -1
J638 3	#cons1[639]
637 -2500.25
638 2499.75
3138 -1
J639 3	#cons1[640]
638 -2500.25
639 2499.75
3139 -1
J640 3	#cons1[641]
639 -2500.25
640 2499.75
3140 -1
J641 3	#cons1[642]
640 -2500.25
641 2499.75
3141 -1
J642 3	#cons1[643]
641 -2500.25
642 2499.75
3142 -1
J643 3	#cons1[644]
642 -2500.25
643 2499.75
3143 -1
J644 3	#cons1[645]
643 -2500.25
644 2499.75
3144 -1
J645 3	#cons1[646]
644 -2500.25
645 2499.75
3145 -1
J646 3	#cons1[647]
645 -2500.25
646 2499.75
3146 -1
J647 3	#cons1[648]
646 -2500.25
647 2499.75
3147 -1
J648 3	#cons1[649]
647 -2500.25
648 2499.75
3148 -1
J649 3	#cons1[650]
648 -2500.25
649 2499.75
3149 -1
J650 3	#cons1[651]
649 -2500.25
650 2499.75
3150 -1
J651 3	#cons1[652]
650 -2500.25
651 2499.75
3151 -1
J652 3	#cons1[653]
651 -2500.25
652 2499.75
3152 -1
J653 3	#cons1[654]
652 -2500.25
653 2499.75
3153 -1
J654 3	#cons1[655]
653 -2500.25
654 2499.75
3154 -1
J655 3	#cons1[656]
654 -2500.25
655 2499.75
3155 -1
J656 3	#cons1[657]
655 -2500.25
656 2499.75
3156 -1
J657 3	#cons1[658]
656 -2500.25
657 2499.75
3157 -1
J658 3	#cons1[659]
657 -2500.25
658 2499.75
3158 -1
J659 3	#cons1[660]
658 -2500.25
659 2499.75
3159 -1
J660 3	#cons1[661]
659 -2500.25
660 2499.75
3160 -1
J661 3	#cons1[662]
660 -2500.25
661 2499.75
3161 -1
J662 3	#cons1[663]
661 -2500.25
662 2499.75
3162 -1
J663 3	#cons1[664]
662 -2500.25
663 2499.75
3163 -1
J664 3	#cons1[665]
663 -2500.25
664 2499.75
3164 -1
J665 3	#cons1[666]
664 -2500.25
665 2499.75
3165 -1
J666 3	#cons1[667]
665 -2500.25
666 2499.75
3166 -1
J667 3	#cons1[668]
666 -2500.25
667 2499.75
3167 -1
J668 3	#cons1[669]
667 -2500.25
668 2499.75
3168 -1
J669 3	#cons1[670]
668 -2500.25
669 2499.75
3169 -1
J670 3	#cons1[671]
669 -2500.25
670 2499.75
3170 -1
J671 3	#cons1[672]
670 -2500.25
671 2499.75
3171 -1
J672 3	#cons1[673]
671 -2500.25
672 2499.75
3172 -1
J673 3	#cons1[674]
672 -2500.25
673 2499.75
3173 -1
J674 3	#cons1[675]
673 -2500.25
674 2499.75
3174 -1
J675 3	#cons1[676]
674 -2500.25
675 2499.75
3175 -1
J676 3	#cons1[677]
675 -2500.25
676 2499.75
3176 -1
J677 3	#cons1[678]
676 -2500.25
677 2499.75
3177 -1
J678 3	#cons1[679]
677 -2500.25
678 2499.75
3178 -1
J679 3	#cons1[680]
678 -2500.25
679 2499.75
3179 -1
J680 3	#cons1[681]
679 -2500.25
680 2499.75
3180 -1
J681 3	#cons1[682]
680 -2500.25
681 2499.75
3181 -1
J682 3	#cons1[683]
681 -2500.25
682 2499.75
3182 -1
J683 3	#cons1[684]
682 -2500.25
683 2499.75
3183 -1
J684 3	#cons1[685]
683 -2500.25
684 2499.75
3184 -1
J685 3	#cons1[686]
684 -2500.25
685 2499.75
3185 -1
J686 3	#cons1[687]
685 -2500.25
686 2499.75
3186 -1
J687 3	#cons1[688]
686 -2500.25
687 2499.75
3187 -1
J688 3	#cons1[689]
687 -2500.25
688 2499.75
3188 -1
J689 3	#cons1[690]
688 -2500.25
689 2499.75
3189 -1
J690 3	#cons1[691]
689 -2500.25
690 2499.75
3190 -1
J691 3	#cons1[692]
690 -2500.25
691 2499.75
3191 -1
J692 3	#cons1[693]
691 -2500.25
692 2499.75
3192 -1
J693 3	#cons1[694]
692 -2500.25
693 2499.75
3193 -1
J694 3	#cons1[695]
693 -2500.25
694 2499.75
3194 -1
J695 3	#cons1[696]
694 -2500.25
695 2499.75
3195 -1
J696 3	#cons1[697]
695 -2500.25
696 2499.75
3196 -1
J697 3	#cons1[698]
696 -2500.25
697 2499.75
3197 -1
J698 3	#cons1[699]
697 -2500.25
698 2499.75
3198 -1
J699 3	#cons1[700]
698 -2500.25
699 2499.75
3199 -1
J700 3	#cons1[701]
699 -2500.25
700 2499.75
3200 -1
J701 3	#cons1[702]
700 -2500.25
701 2499.75
3201 -1
J702 3	#cons1[703]
701 -2500.25
702 2499.75
3202 -1
J703 3	#cons1[704]
702 -2500.25
703 2499.75
3203 -1
J704 3	#cons1[705]
703 -2500.25
704 2499.75
3204 -1
J705 3	#cons1[706]
704 -2500.25
705 2499.75
3205 -1
J706 3	#cons1[707]
705 -2500.25
706 2499.75
3206 -1
J707 3	#cons1[708]
706 -2500.25
707 2499.75
3207 -1
J708 3	#cons1[709]
707 -2500.25
708 2499.75
3208 -1
J709 3	#cons1[710]
708 -2500.25
709 2499.75
3209 -1
J710 3	#cons1[711]
709 -2500.25
710 2499.75
3210 -1
J711 3	#cons1[712]
710 -2500.25
711 2499.75
3211 -1
J712 3	#cons1[713]
711 -2500.25
712 2499.75
3212 -1
J713 3	#cons1[714]
712 -2500.25
713 2499.75
3213 -1
J714 3	#cons1[715]
713 -2500.25
714 2499.75
3214 -1
J715 3	#cons1[716]
714 -2500.25
715 2499.75
3215 -1
J716 3	#cons1[717]
715 -2500.25
716 2499.75
3216 -1
J717 3	#cons1[718]
716 -2500.25
717 2499.75
3217 -1
J718 3	#cons1[719]
717 -2500.25
718 2499.75
3218 -1
J719 3	#cons1[720]
718 -2500.25
719 2499.75
3219 -1
J720 3	#cons1[721]
719 -2500.25
720 2499.75
3220 -1
J721 3	#cons1[722]
720 -2500.25
721 2499.75
3221 -1
J722 3	#cons1[723]
721 -2500.25
722 2499.75
3222 -1
J723 3	#cons1[724]
722 -2500.25
723 2499.75
3223 -1
J724 3	#cons1[725]
723 -2500.25
724 2499.75
3224 -1
J725 3	#cons1[726]
724 -2500.25
725 2499.75
3225 -1
J726 3	#cons1[727]
725 -2500.25
726 2499.75
3226 -1
J727 3	#cons1[728]
726 -2500.25
727 2499.75
3227 -1
J728 3	#cons1[729]
727 -2500.25
728 2499.75
3228 -1
J729 3	#cons1[730]
728 -2500.25
729 2499.75
3229 -1
J730 3	#cons1[731]
729 -2500.25
730 2499.75
3230 -1
J731 3	#cons1[732]
730 -2500.25
731 2499.75
3231 -1
J732 3	#cons1[733]
731 -2500.25
732 2499.75
3232 -1
J733 3	#cons1[734]
732 -2500.25
733 2499.75
3233 -1
J734 3	#cons1[735]
733 -2500.25
734 2499.75
3234 -1
J735 3	#cons1[736]
734 -2500.25
735 2499.75
3235 -1
J736 3	#cons1[737]
735 -2500.25
736 2499.75
3236 -1
J737 3	#cons1[738]
736 -2500.25
737 2499.75
3237 -1
J738 3	#cons1[739]
737 -2500.25
738 2499.75
3238 -1
J739 3	#cons1[740]
738 -2500.25
739 2499.75
3239 -1
J740 3	#cons1[741]
739 -2500.25
740 2499.75
3240 -1
J741 3	#cons1[742]
740 -2500.25
741 2499.75
3241 -1
J742 3	#cons1[743]
741 -2500.25
742 2499.75
3242 -1
J743 3	#cons1[744]
742 -2500.25
743 2499.75
3243 -1
J744 3	#cons1[745]
743 -2500.25
744 2499.75
3244 -1
J745 3	#cons1[746]
744 -2500.25
745 2499.75
3245 -1
J746 3	#cons1[747]
745 -2500.25
746 2499.75
3246 -1
J747 3	#cons1[748]
746 -2500.25
747 2499.75
3247 -1
J748 3	#cons1[749]
747 -2500.25
748 2499.75
3248 -1
J749 3	#cons1[750]
748 -2500.25
749 2499.75
3249 -1
J750 3	#cons1[751]
749 -2500.25
750 2499.75
3250 -1
J751 3	#cons1[752]
750 -2500.25
751 2499.75
3251 -1
J752 3	#cons1[753]
751 -2500.25
752 2499.75
3252 -1
J753 3	#cons1[754]
752 -2500.25
753 2499.75
3253 -1
J754 3	#cons1[755]
753 -2500.25
754 2499.75
3254 -1
J755 3	#cons1[756]
754 -2500.25
755 2499.75
3255 -1
J756 3	#cons1[757]
755 -2500.25
756 2499.75
3256 -1
J757 3	#cons1[758]
756 -2500.25
757 2499.75
3257 -1
J758 3	#cons1[759]
757 -2500.25
758 2499.75
3258 -1
J759 3	#cons1[760]
758 -2500.25
759 2499.75
3259 -1
J760 3	#cons1[761]
759 -2500.25
760 2499.75
3260 -1
J761 3	#cons1[762]
760 -2500.25
761 2499.75
3261 -1
J762 3	#cons1[763]
761 -2500.25
762 2499.75
3262 -1
J763 3	#cons1[764]
762 -2500.25
763 2499.75
3263 -1
J764 3	#cons1[765]
763 -2500.25
764 2499.75
3264 -1
J765 3	#cons1[766]
764 -2500.25
765 2499.75
3265 -1
J766 3	#cons1[767]
765 -2500.25
766 2499.75
3266 -1
J767 3	#cons1[768]
766 -2500.25
767 2499.75
3267 -1
J768 3	#cons1[769]
767 -2500.25
768 2499.75
3268 -1
J769 3	#cons1[770]
768 -2500.25
769 2499.75
3269 -1
J770 3	#cons1[771]
769 -2500.25
770 2499.75
3270 -1
J771 3	#cons1[772]
770 -2500.25
771 2499.75
3271 -1
J772 3	#cons1[773]
771 -2500.25
772 2499.75
3272 -1
J773 3	#cons1[774]
772 -2500.25
773 2499.75
3273 -1
J774 3	#cons1[775]
773 -2500.25
774 2499.75
3274 -1
J775 3	#cons1[776]
774 -2500.25
775 2499.75
3275 -1
J776 3	#cons1[777]
775 -2500.25
776 2499.75
3276 -1
J777 3	#cons1[778]
776 -2500.25
777 2499.75
3277 -1
J778 3	#cons1[779]
777 -2500.25
778 2499.75
3278 -1
J779 3	#cons1[780]
778 -2500.25
779 2499.75
3279 -1
J780 3	#cons1[781]
779 -2500.25
780 2499.75
3280 -1
J781 3	#cons1[782]
780 -2500.25
781 2499.75
3281 -1
J782 3	#cons1[783]
781 -2500.25
782 2499.75
3282 -1
J783 3	#cons1[784]
782 -2500.25
783 2499.75
3283 -1
J784 3	#cons1[785]
783 -2500.25
784 2499.75
3284 -1
J785 3	#cons1[786]
784 -2500.25
785 2499.75
3285 -1
J786 3	#cons1[787]
785 -2500.25
786 2499.75
3286 -1
J787 3	#cons1[788]
786 -2500.25
787 2499.75
3287 -1
J788 3	#cons1[789]
787 -2500.25
788 2499.75
3288 -1
J789 3	#cons1[790]
788 -2500.25
789 2499.75
3289 -1
J790 3	#cons1[791]
789 -2500.25
790 2499.75
3290 -1
J791 3	#cons1[792]
790 -2500.25
791 2499.75
3291 -1
J792 3	#cons1[793]
791 -2500.25
792 2499.75
3292 -1
J793 3	#cons1[794]
792 -2500.25
793 2499.75
3293 -1
J794 3	#cons1[795]
793 -2500.25
794 2499.75
3294 -1
J795 3	#cons1[796]
794 -2500.25
795 2499.75
3295 -1
J796 3	#cons1[797]
795 -2500.25
796 2499.75
3296 -1
J797 3	#cons1[798]
796 -2500.25
797 2499.75
3297 -1
J798 3	#cons1[799]
797 -2500.25
798 2499.75
3298 -1
J799 3	#cons1[800]
798 -2500.25
799 2499.75
3299 -1
J800 3	#cons1[801]
799 -2500.25
800 2499.75
3300 -1
J801 3	#cons1[802]
800 -2500.25
801 2499.75
3301 -1
J802 3	#cons1[803]
801 -2500.25
802 2499.75
3302 -1
J803 3	#cons1[804]
802 -2500.25
803 2499.75
3303 -1
J804 3	#cons1[805]
803 -2500.25
804 2499.75
3304 -1
J805 3	#cons1[806]
804 -2500.25
805 2499.75
3305 -1
J806 3	#cons1[807]
805 -2500.25
806 2499.75
3306 -1
J807 3	#cons1[808]
806 -2500.25
807 2499.75
3307 -1
J808 3	#cons1[809]
807 -2500.25
808 2499.75
3308 -1
J809 3	#cons1[810]
808 -2500.25
809 2499.75
3309 -1
J810 3	#cons1[811]
809 -2500.25
810 2499.75
3310 -1
J811 3	#cons1[812]
810 -2500.25
811 2499.75
3311 -1
J812 3	#cons1[813]
811 -2500.25
812 2499.75
3312 -1
J813 3	#cons1[814]
812 -2500.25
813 2499.75
3313 -1
J814 3	#cons1[815]
813 -2500.25
814 2499.75
3314 -1
J815 3	#cons1[816]
814 -2500.25
815 2499.75
3315 -1
J816 3	#cons1[817]
815 -2500.25
816 2499.75
3316 -1
J817 3	#cons1[818]
816 -2500.25
817 2499.75
3317 -1
J818 3	#cons1[819]
817 -2500.25
818 2499.75
3318 -1
J819 3	#cons1[820]
818 -2500.25
819 2499.75
3319 -1
J820 3	#cons1[821]
819 -2500.25
820 2499.75
3320 -1
J821 3	#cons1[822]
820 -2500.25
821 2499.75
3321 -1
J822 3	#cons1[823]
821 -2500.25
822 2499.75
3322 -1
J823 3	#cons1[824]
822 -2500.25
823 2499.75
3323 -1
J824 3	#cons1[825]
823 -2500.25
824 2499.75
3324 -1
J825 3	#cons1[826]
824 -2500.25
825 2499.75
3325 -1
J826 3	#cons1[827]
825 -2500.25
826 2499.75
3326 -1
J827 3	#cons1[828]
826 -2500.25
827 2499.75
3327 -1
J828 3	#cons1[829]
827 -2500.25
828 2499.75
3328 -1
J829 3	#cons1[830]
828 -2500.25
829 2499.75
3329 -1
J830 3	#cons1[831]
829 -2500.25
830 2499.75
3330 -1
J831 3	#cons1[832]
830 -2500.25
831 2499.75
3331 -1
J832 3	#cons1[833]
831 -2500.25
832 2499.75
3332 -1
J833 3	#cons1[834]
832 -2500.25
833 2499.75
3333 -1
J834 3	#cons1[835]
833 -2500.25
834 2499.75
3334 -1
J835 3	#cons1[836]
834 -2500.25
835 2499.75
3335 -1
J836 3	#cons1[837]
835 -2500.25
836 2499.75
3336 -1
J837 3	#cons1[838]
836 -2500.25
837 2499.75
3337 -1
J838 3	#cons1[839]
837 -2500.25
838 2499.75
3338 -1
J839 3	#cons1[840]
838 -2500.25
839 2499.75
3339 -1
J840 3	#cons1[841]
839 -2500.25
840 2499.75
3340 -1
J841 3	#cons1[842]
840 -2500.25
841 2499.75
3341 -1
J842 3	#cons1[843]
841 -2500.25
842 2499.75
3342 -1
J843 3	#cons1[844]
842 -2500.25
843 2499.75
3343 -1
J844 3	#cons1[845]
843 -2500.25
844 2499.75
3344 -1
J845 3	#cons1[846]
844 -2500.25
845 2499.75
3345 -1
J846 3	#cons1[847]
845 -2500.25
846 2499.75
3346 -1
J847 3	#cons1[848]
846 -2500.25
847 2499.75
3347 -1
J848 3	#cons1[849]
847 -2500.25
848 2499.75
3348 -1
J849 3	#cons1[850]
848 -2500.25
849 2499.75
3349 -1
J850 3	#cons1[851]
849 -2500.25
850 2499.75
3350 -1
J851 3	#cons1[852]
850 -2500.25
851 2499.75
3351 -1
J852 3	#cons1[853]
851 -2500.25
852 2499.75
3352 -1
J853 3	#cons1[854]
852 -2500.25
853 2499.75
3353 -1
J854 3	#cons1[855]
853 -2500.25
854 2499.75
3354 -1
J855 3	#cons1[856]
854 -2500.25
855 2499.75
3355 -1
J856 3	#cons1[857]
855 -2500.25
856 2499.75
3356 -1
J857 3	#cons1[858]
856 -2500.25
857 2499.75
3357 -1
J858 3	#cons1[859]
857 -2500.25
858 2499.75
3358 -1
J859 3	#cons1[860]
858 -2500.25
859 2499.75
3359 -1
J860 3	#cons1[861]
859 -2500.25
860 2499.75
3360 -1
J861 3	#cons1[862]
860 -2500.25
861 2499.75
3361 -1
J862 3	#cons1[863]
861 -2500.25
862 2499.75
3362 -1
J863 3	#cons1[864]
862 -2500.25
863 2499.75
3363 -1
J864 3	#cons1[865]
863 -2500.25
864 2499.75
3364 -1
J865 3	#cons1[866]
864 -2500.25
865 2499.75
3365 -1
J866 3	#cons1[867]
865 -2500.25
866 2499.75
3366 -1
J867 3	#cons1[868]
866 -2500.25
867 2499.75
3367 -1
J868 3	#cons1[869]
867 -2500.25
868 2499.75
3368 -1
J869 3	#cons1[870]
868 -2500.25
869 2499.75
3369 -1
J870 3	#cons1[871]
869 -2500.25
870 2499.75
3370 -1
J871 3	#cons1[872]
870 -2500.25
871 2499.75
3371 -1
J872 3	#cons1[873]
871 -2500.25
872 2499.75
3372 -1
J873 3	#cons1[874]
872 -2500.25
873 2499.75
3373 -1
J874 3	#cons1[875]
873 -2500.25
874 2499.75
3374 -1
J875 3	#cons1[876]
874 -2500.25
875 2499.75
3375 -1
J876 3	#cons1[877]
875 -2500.25
876 2499.75
3376 -1
J877 3	#cons1[878]
876 -2500.25
877 2499.75
3377 -1
J878 3	#cons1[879]
877 -2500.25
878 2499.75
3378 -1
J879 3	#cons1[880]
878 -2500.25
879 2499.75
3379 -1
J880 3	#cons1[881]
879 -2500.25
880 2499.75
3380 -1
J881 3	#cons1[882]
880 -2500.25
881 2499.75
3381 -1
J882 3	#cons1[883]
881 -2500.25
882 2499.75
3382 -1
J883 3	#cons1[884]
882 -2500.25
883 2499.75
3383 -1
J884 3	#cons1[885]
883 -2500.25
884 2499.75
3384 -1
J885 3	#cons1[886]
884 -2500.25
885 2499.75
3385 -1
J886 3	#cons1[887]
885 -2500.25
886 2499.75
3386 -1
J887 3	#cons1[888]
886 -2500.25
887 2499.75
3387 -1
J888 3	#cons1[889]
887 -2500.25
888 2499.75
3388 -1
J889 3	#cons1[890]
888 -2500.25
889 2499.75
3389 -1
J890 3	#cons1[891]
889 -2500.25
890 2499.75
3390 -1
J891 3	#cons1[892]
890 -2500.25
891 2499.75
3391 -1
J892 3	#cons1[893]
891 -2500.25
892 2499.75
3392 -1
J893 3	#cons1[894]
892 -2500.25
893 2499.75
3393 -1
J894 3	#cons1[895]
893 -2500.25
894 2499.75
3394 -1
J895 3	#cons1[896]
894 -2500.25
895 2499.75
3395 -1
J896 3	#cons1[897]
895 -2500.25
896 2499.75
3396 -1
J897 3	#cons1[898]
896 -2500.25
897 2499.75
3397 -1
J898 3	#cons1[899]
897 -2500.25
898 2499.75
3398 -1
J899 3	#cons1[900]
898 -2500.25
899 2499.75
3399 -1
J900 3	#cons1[901]
899 -2500.25
900 2499.75
3400 -1
J901 3	#cons1[902]
900 -2500.25
901 2499.75
3401 -1
J902 3	#cons1[903]
901 -2500.25
902 2499.75
3402 -1
J903 3	#cons1[904]
902 -2500.25
903 2499.75
3403 -1
J904 3	#cons1[905]
903 -2500.25
904 2499.75
3404 -1
J905 3	#cons1[906]
904 -2500.25
905 2499.75
3405 -1
J906 3	#cons1[907]
905 -2500.25
906 2499.75
3406 -1
J907 3	#cons1[908]
906 -2500.25
907 2499.75
3407 -1
J908 3	#cons1[909]
907 -2500.25
908 2499.75
3408 -1
J909 3	#cons1[910]
908 -2500.25
909 2499.75
3409 -1
J910 3	#cons1[911]
909 -2500.25
910 2499.75
3410 -1
J911 3	#cons1[912]
910 -2500.25
911 2499.75
3411 -1
J912 3	#cons1[913]
911 -2500.25
912 2499.75
3412 -1
J913 3	#cons1[914]
912 -2500.25
913 2499.75
3413 -1
J914 3	#cons1[915]
913 -2500.25
914 2499.75
3414 -1
J915 3	#cons1[916]
914 -2500.25
915 2499.75
3415 -1
J916 3	#cons1[917]
915 -2500.25
916 2499.75
3416 -1
J917 3	#cons1[918]
916 -2500.25
917 2499.75
3417 -1
J918 3	#cons1[919]
917 -2500.25
918 2499.75
3418 -1
J919 3	#cons1[920]
918 -2500.25
919 2499.75
3419 -1
J920 3	#cons1[921]
919 -2500.25
920 2499.75
3420 -1
J921 3	#cons1[922]
920 -2500.25
921 2499.75
3421 -1
J922 3	#cons1[923]
921 -2500.25
922 2499.75
3422 -1
J923 3	#cons1[924]
922 -2500.25
923 2499.75
3423 -1
J924 3	#cons1[925]
923 -2500.25
924 2499.75
3424 -1
J925 3	#cons1[926]
924 -2500.25
925 2499.75
3425 -1
J926 3	#cons1[927]
925 -2500.25
926 2499.75
3426 -1
J927 3	#cons1[928]
926 -2500.25
927 2499.75
3427 -1
J928 3	#cons1[929]
927 -2500.25
928 2499.75
3428 -1
J929 3	#cons1[930]
928 -2500.25
929 2499.75
3429 -1
J930 3	#cons1[931]
929 -2500.25
930 2499.75
3430 -1
J931 3	#cons1[932]
930 -2500.25
931 2499.75
3431 -1
J932 3	#cons1[933]
931 -2500.25
932 2499.75
3432 -1
J933 3	#cons1[934]
932 -2500.25
933 2499.75
3433 -1
J934 3	#cons1[935]
933 -2500.25
934 2499.75
3434 -1
J935 3	#cons1[936]
934 -2500.25
935 2499.75
3435 -1
J936 3	#cons1[937]
935 -2500.25
936 2499.75
3436 -1
J937 3	#cons1[938]
936 -2500.25
937 2499.75
3437 -1
J938 3	#cons1[939]
937 -2500.25
938 2499.75
3438 -1
J939 3	#cons1[940]
938 -2500.25
939 2499.75
3439 -1
J940 3	#cons1[941]
939 -2500.25
940 2499.75
3440 -1
J941 3	#cons1[942]
940 -2500.25
941 2499.75
3441 -1
J942 3	#cons1[943]
941 -2500.25
942 2499.75
3442 -1
J943 3	#cons1[944]
942 -2500.25
943 2499.75
3443 -1
J944 3	#cons1[945]
943 -2500.25
944 2499.75
3444 -1
J945 3	#cons1[946]
944 -2500.25
945 2499.75
3445 -1
J946 3	#cons1[947]
945 -2500.25
946 2499.75
3446 -1
J947 3	#cons1[948]
946 -2500.25
947 2499.75
3447 -1
J948 3	#cons1[949]
947 -2500.25
948 2499.75
3448 -1
J949 3	#cons1[950]
948 -2500.25
949 2499.75
3449 -1
J950 3	#cons1[951]
949 -2500.25
950 2499.75
3450 -1
J951 3	#cons1[952]
950 -2500.25
951 2499.75
3451 -1
J952 3	#cons1[953]
951 -2500.25
952 2499.75
3452 -1
J953 3	#cons1[954]
952 -2500.25
953 2499.75
3453 -1
J954 3	#cons1[955]
953 -2500.25
954 2499.75
3454 -1
J955 3	#cons1[956]
954 -2500.25
955 2499.75
3455 -1
J956 3	#cons1[957]
955 -2500.25
956 2499.75
3456 -1
J957 3	#cons1[958]
956 -2500.25
957 2499.75
3457 -1
J958 3	#cons1[959]
957 -2500.25
958 2499.75
3458 -1
J959 3	#cons1[960]
958 -2500.25
959 2499.75
3459 -1
J960 3	#cons1[961]
959 -2500.25
960 2499.75
3460 -1
J961 3	#cons1[962]
960 -2500.25
961 2499.75
3461 -1
J962 3	#cons1[963]
961 -2500.25
962 2499.75
3462 -1
J963 3	#cons1[964]
962 -2500.25
963 2499.75
3463 -1
J964 3	#cons1[965]
963 -2500.25
964 2499.75
3464 -1
J965 3	#cons1[966]
964 -2500.25
965 2499.75
3465 -1
J966 3	#cons1[967]
965 -2500.25
966 2499.75
3466 -1
J967 3	#cons1[968]
966 -2500.25
967 2499.75
3467 -1
J968 3	#cons1[969]
967 -2500.25
968 2499.75
3468 -1
J969 3	#cons1[970]
968 -2500.25
969 2499.75
3469 -1
J970 3	#cons1[971]
969 -2500.25
970 2499.75
3470 -1
J971 3	#cons1[972]
970 -2500.25
971 2499.75
3471 -1
J972 3	#cons1[973]
971 -2500.25
972 2499.75
3472 -1
J973 3	#cons1[974]
972 -2500.25
973 2499.75
3473 -1
J974 3	#cons1[975]
973 -2500.25
974 2499.75
3474 -1
J975 3	#cons1[976]
974 -2500.25
975 2499.75
3475 -1
J976 3	#cons1[977]
975 -2500.25
976 2499.75
3476 -1
J977 3	#cons1[978]
976 -2500.25
977 2499.75
3477 -1
J978 3	#cons1[979]
977 -2500.25
978 2499.75
3478 -1
J979 3	#cons1[980]
978 -2500.25
979 2499.75
3479 -1
J980 3	#cons1[981]
979 -2500.25
980 2499.75
3480 -1
J981 3	#cons1[982]
980 -2500.25
981 2499.75
3481 -1
J982 3	#cons1[983]
981 -2500.25
982 2499.75
3482 -1
J983 3	#cons1[984]
982 -2500.25
983 2499.75
3483 -1
J984 3	#cons1[985]
983 -2500.25
984 2499.75
3484 -1
J985 3	#cons1[986]
984 -2500.25
985 2499.75
3485 -1
J986 3	#cons1[987]
985 -2500.25
986 2499.75
3486 -1
J987 3	#cons1[988]
986 -2500.25
987 2499.75
3487 -1
J988 3	#cons1[989]
987 -2500.25
988 2499.75
3488 -1
J989 3	#cons1[990]
988 -2500.25
989 2499.75
3489 -1
J990 3	#cons1[991]
989 -2500.25
990 2499.75
3490 -1
J991 3	#cons1[992]
990 -2500.25
991 2499.75
3491 -1
J992 3	#cons1[993]
991 -2500.25
992 2499.75
3492 -1
J993 3	#cons1[994]
992 -2500.25
993 2499.75
3493 -1
J994 3	#cons1[995]
993 -2500.25
994 2499.75
3494 -1
J995 3	#cons1[996]
994 -2500.25
995 2499.75
3495 -1
J996 3	#cons1[997]
995 -2500.25
996 2499.75
3496 -1
J997 3	#cons1[998]
996 -2500.25
997 2499.75
3497 -1
J998 3	#cons1[999]
997 -2500.25
998 2499.75
3498 -1
J999 3	#cons1[1000]
998 -2500.25
999 2499.75
3499 -1
J1000 3	#cons1[1001]
999 -2500.25
1000 2499.75
3500 -1
J1001 3	#cons1[1002]
1000 -2500.25
1001 2499.75
3501 -1
J1002 3	#cons1[1003]
1001 -2500.25
1002 2499.75
3502 -1
J1003 3	#cons1[1004]
1002 -2500.25
1003 2499.75
3503 -1
J1004 3	#cons1[1005]
1003 -2500.25
1004 2499.75
3504 -1
J1005 3	#cons1[1006]
1004 -2500.25
1005 2499.75
3505 -1
J1006 3	#cons1[1007]
1005 -2500.25
1006 2499.75
3506 -1
J1007 3	#cons1[1008]
1006 -2500.25
1007 2499.75
3507 -1
J1008 3	#cons1[1009]
1007 -2500.25
1008 2499.75
3508 -1
J1009 3	#cons1[1010]
1008 -2500.25
1009 2499.75
3509 -1
J1010 3	#cons1[1011]
1009 -2500.25
1010 2499.75
3510 -1
J1011 3	#cons1[1012]
1010 -2500.25
1011 2499.75
3511 -1
J1012 3	#cons1[1013]
1011 -2500.25
1012 2499.75
3512 -1
J1013 3	#cons1[1014]
1012 -2500.25
1013 2499.75
3513 -1
J1014 3	#cons1[1015]
1013 -2500.25
1014 2499.75
3514 -1
J1015 3	#cons1[1016]
1014 -2500.25
1015 2499.75
3515 -1
J1016 3	#cons1[1017]
1015 -2500.25
1016 2499.75
3516 -1
J1017 3	#cons1[1018]
1016 -2500.25
1017 2499.75
3517 -1
J1018 3	#cons1[1019]
1017 -2500.25
1018 2499.75
3518 -1
J1019 3	#cons1[1020]
1018 -2500.25
1019 2499.75
3519 -1
J1020 3	#cons1[1021]
1019 -2500.25
1020 2499.75
3520 -1
J1021 3	#cons1[1022]
1020 -2500.25
1021 2499.75
3521 -1
J1022 3	#cons1[1023]
1021 -2500.25
1022 2499.75
3522 -1
J1023 3	#cons1[1024]
1022 -2500.25
1023 2499.75
3523 -1
J1024 3	#cons1[1025]
1023 -2500.25
1024 2499.75
3524 -1
J1025 3	#cons1[1026]
1024 -2500.25
1025 2499.75
3525 -1
J1026 3	#cons1[1027]
1025 -2500.25
1026 2499.75
3526 -1
J1027 3	#cons1[1028]
1026 -2500.25
1027 2499.75
3527 -1
J1028 3	#cons1[1029]
1027 -2500.25
1028 2499.75
3528 -1
J1029 3	#cons1[1030]
1028 -2500.25
1029 2499.75
3529 -1
J1030 3	#cons1[1031]
1029 -2500.25
1030 2499.75
3530 -1
J1031 3	#cons1[1032]
1030 -2500.25
1031 2499.75
3531 -1
J1032 3	#cons1[1033]
1031 -2500.25
1032 2499.75
3532 -1
J1033 3	#cons1[1034]
1032 -2500.25
1033 2499.75
3533 -1
J1034 3	#cons1[1035]
1033 -2500.25
1034 2499.75
3534 -1
J1035 3	#cons1[1036]
1034 -2500.25
1035 2499.75
3535 -1
J1036 3	#cons1[1037]
1035 -2500.25
1036 2499.75
3536 -1
J1037 3	#cons1[1038]
1036 -2500.25
1037 2499.75
3537 -1
J1038 3	#cons1[1039]
1037 -2500.25
1038 2499.75
3538 -1
J1039 3	#cons1[1040]
1038 -2500.25
1039 2499.75
3539 -1
J1040 3	#cons1[1041]
1039 -2500.25
1040 2499.75
3540 -1
J1041 3	#cons1[1042]
1040 -2500.25
1041 2499.75
3541 -1
J1042 3	#cons1[1043]
1041 -2500.25
1042 2499.75
3542 -1
J1043 3	#cons1[1044]
1042 -2500.25
1043 2499.75
3543 -1
J1044 3	#cons1[1045]
1043 -2500.25
1044 2499.75
3544 -1
J1045 3	#cons1[1046]
1044 -2500.25
1045 2499.75
3545 -1
J1046 3	#cons1[1047]
1045 -2500.25
1046 2499.75
3546 -1
J1047 3	#cons1[1048]
1046 -2500.25
1047 2499.75
3547 -1
J1048 3	#cons1[1049]
1047 -2500.25
1048 2499.75
3548 -1
J1049 3	#cons1[1050]
1048 -2500.25
1049 2499.75
3549 -1
J1050 3	#cons1[1051]
1049 -2500.25
1050 2499.75
3550 -1
J1051 3	#cons1[1052]
1050 -2500.25
1051 2499.75
3551 -1
J1052 3	#cons1[1053]
1051 -2500.25
1052 2499.75
3552 -1
J1053 3	#cons1[1054]
1052 -2500.25
1053 2499.75
3553 -1
J1054 3	#cons1[1055]
1053 -2500.25
1054 2499.75
3554 -1
J1055 3	#cons1[1056]
1054 -2500.25
1055 2499.75
3555 -1
J1056 3	#cons1[1057]
1055 -2500.25
1056 2499.75
3556 -1
J1057 3	#cons1[1058]
1056 -2500.25
1057 2499.75
3557 -1
J1058 3	#cons1[1059]
1057 -2500.25
1058 2499.75
3558 -1
J1059 3	#cons1[1060]
1058 -2500.25
1059 2499.75
3559 -1
J1060 3	#cons1[1061]
1059 -2500.25
1060 2499.75
3560 -1
J1061 3	#cons1[1062]
1060 -2500.25
1061 2499.75
3561 -1
J1062 3	#cons1[1063]
1061 -2500.25
1062 2499.75
3562 -1
J1063 3	#cons1[1064]
1062 -2500.25
1063 2499.75
3563 -1
J1064 3	#cons1[1065]
1063 -2500.25
1064 2499.75
3564 -1
J1065 3	#cons1[1066]
1064 -2500.25
1065 2499.75
3565 -1
J1066 3	#cons1[1067]
1065 -2500.25
1066 2499.75
3566 -1
J1067 3	#cons1[1068]
1066 -2500.25
1067 2499.75
3567 -1
J1068 3	#cons1[1069]
1067 -2500.25
1068 2499.75
3568 -1
J1069 3	#cons1[1070]
1068 -2500.25
1069 2499.75
3569 -1
J1070 3	#cons1[1071]
1069 -2500.25
1070 2499.75
3570 -1
J1071 3	#cons1[1072]
1070 -2500.25
1071 2499.75
3571 -1
J1072 3	#cons1[1073]
1071 -2500.25
1072 2499.75
3572 -1
J1073 3	#cons1[1074]
1072 -2500.25
1073 2499.75
3573 -1
J1074 3	#cons1[1075]
1073 -2500.25
1074 2499.75
3574 -1
J1075 3	#cons1[1076]
1074 -2500.25
1075 2499.75
3575 -1
J1076 3	#cons1[1077]
1075 -2500.25
1076 2499.75
3576 -1
J1077 3	#cons1[1078]
1076 -2500.25
1077 2499.75
3577 -1
J1078 3	#cons1[1079]
1077 -2500.25
1078 2499.75
3578 -1
J1079 3	#cons1[1080]
1078 -2500.25
1079 2499.75
3579 -1
J1080 3	#cons1[1081]
1079 -2500.25
1080 2499.75
3580 -1
J1081 3	#cons1[1082]
1080 -2500.25
1081 2499.75
3581 -1
J1082 3	#cons1[1083]
1081 -2500.25
1082 2499.75
3582 -1
J1083 3	#cons1[1084]
1082 -2500.25
1083 2499.75
3583 -1
J1084 3	#cons1[1085]
1083 -2500.25
1084 2499.75
3584 -1
J1085 3	#cons1[1086]
1084 -2500.25
1085 2499.75
3585 -1
J1086 3	#cons1[1087]
1085 -2500.25
1086 2499.75
3586 -1
J1087 3	#cons1[1088]
1086 -2500.25
1087 2499.75
3587 -1
J1088 3	#cons1[1089]
1087 -2500.25
1088 2499.75
3588 -1
J1089 3	#cons1[1090]
1088 -2500.25
1089 2499.75
3589 -1
J1090 3	#cons1[1091]
1089 -2500.25
1090 2499.75
3590 -1
J1091 3	#cons1[1092]
1090 -2500.25
1091 2499.75
3591 -1
J1092 3	#cons1[1093]
1091 -2500.25
1092 2499.75
3592 -1
J1093 3	#cons1[1094]
1092 -2500.25
1093 2499.75
3593 -1
J1094 3	#cons1[1095]
1093 -2500.25
1094 2499.75
3594 -1
J1095 3	#cons1[1096]
1094 -2500.25
1095 2499.75
3595 -1
J1096 3	#cons1[1097]
1095 -2500.25
1096 2499.75
3596 -1
J1097 3	#cons1[1098]
1096 -2500.25
1097 2499.75
3597 -1
J1098 3	#cons1[1099]
1097 -2500.25
1098 2499.75
3598 -1
J1099 3	#cons1[1100]
1098 -2500.25
1099 2499.75
3599 -1
J1100 3	#cons1[1101]
1099 -2500.25
1100 2499.75
3600 -1
J1101 3	#cons1[1102]
1100 -2500.25
1101 2499.75
3601 -1
J1102 3	#cons1[1103]
1101 -2500.25
1102 2499.75
3602 -1
J1103 3	#cons1[1104]
1102 -2500.25
1103 2499.75
3603 -1
J1104 3	#cons1[1105]
1103 -2500.25
1104 2499.75
3604 -1
J1105 3	#cons1[1106]
1104 -2500.25
1105 2499.75
3605 -1
J1106 3	#cons1[1107]
1105 -2500.25
1106 2499.75
3606 -1
J1107 3	#cons1[1108]
1106 -2500.25
1107 2499.75
3607 -1
J1108 3	#cons1[1109]
1107 -2500.25
1108 2499.75
3608 -1
J1109 3	#cons1[1110]
1108 -2500.25
1109 2499.75
3609 -1
J1110 3	#cons1[1111]
1109 -2500.25
1110 2499.75
3610 -1
J1111 3	#cons1[1112]
1110 -2500.25
1111 2499.75
3611 -1
J1112 3	#cons1[1113]
1111 -2500.25
1112 2499.75
3612 -1
J1113 3	#cons1[1114]
1112 -2500.25
1113 2499.75
3613 -1
J1114 3	#cons1[1115]
1113 -2500.25
1114 2499.75
3614 -1
J1115 3	#cons1[1116]
1114 -2500.25
1115 2499.75
3615 -1
J1116 3	#cons1[1117]
1115 -2500.25
1116 2499.75
3616 -1
J1117 3	#cons1[1118]
1116 -2500.25
1117 2499.75
3617 -1
J1118 3	#cons1[1119]
1117 -2500.25
1118 2499.75
3618 -1
J1119 3	#cons1[1120]
1118 -2500.25
1119 2499.75
3619 -1
J1120 3	#cons1[1121]
1119 -2500.25
1120 2499.75
3620 -1
J1121 3	#cons1[1122]
1120 -2500.25
1121 2499.75
3621 -1
J1122 3	#cons1[1123]
1121 -2500.25
1122 2499.75
3622 -1
J1123 3	#cons1[1124]
1122 -2500.25
1123 2499.75
3623 -1
J1124 3	#cons1[1125]
1123 -2500.25
1124 2499.75
3624 -1
J1125 3	#cons1[1126]
1124 -2500.25
1125 2499.75
3625 -1
J1126 3	#cons1[1127]
1125 -2500.25
1126 2499.75
3626 -1
J1127 3	#cons1[1128]
1126 -2500.25
1127 2499.75
3627 -1
J1128 3	#cons1[1129]
1127 -2500.25
1128 2499.75
3628 -1
J1129 3	#cons1[1130]
1128 -2500.25
1129 2499.75
3629 -1
J1130 3	#cons1[1131]
1129 -2500.25
1130 2499.75
3630 -1
J1131 3	#cons1[1132]
1130 -2500.25
1131 2499.75
3631 -1
J1132 3	#cons1[1133]
1131 -2500.25
1132 2499.75
3632 -1
J1133 3	#cons1[1134]
1132 -2500.25
1133 2499.75
3633 -1
J1134 3	#cons1[1135]
1133 -2500.25
1134 2499.75
3634 -1
J1135 3	#cons1[1136]
1134 -2500.25
1135 2499.75
3635 -1
J1136 3	#cons1[1137]
1135 -2500.25
1136 2499.75
3636 -1
J1137 3	#cons1[1138]
1136 -2500.25
1137 2499.75
3637 -1
J1138 3	#cons1[1139]
1137 -2500.25
1138 2499.75
3638 -1
J1139 3	#cons1[1140]
1138 -2500.25
1139 2499.75
3639 -1
J1140 3	#cons1[1141]
1139 -2500.25
1140 2499.75
3640 -1
J1141 3	#cons1[1142]
1140 -2500.25
1141 2499.75
3641 -1
J1142 3	#cons1[1143]
1141 -2500.25
1142 2499.75
3642 -1
J1143 3	#cons1[1144]
1142 -2500.25
1143 2499.75
3643 -1
J1144 3	#cons1[1145]
1143 -2500.25
1144 2499.75
3644 -1
J1145 3	#cons1[1146]
1144 -2500.25
1145 2499.75
3645 -1
J1146 3	#cons1[1147]
1145 -2500.25
1146 2499.75
3646 -1
J1147 3	#cons1[1148]
1146 -2500.25
1147 2499.75
3647 -1
J1148 3	#cons1[1149]
1147 -2500.25
1148 2499.75
3648 -1
J1149 3	#cons1[1150]
1148 -2500.25
1149 2499.75
3649 -1
J1150 3	#cons1[1151]
1149 -2500.25
1150 2499.75
3650 -1
J1151 3	#cons1[1152]
1150 -2500.25
1151 2499.75
3651 -1
J1152 3	#cons1[1153]
1151 -2500.25
1152 2499.75
3652 -1
J1153 3	#cons1[1154]
1152 -2500.25
1153 2499.75
3653 -1
J1154 3	#cons1[1155]
1153 -2500.25
1154 2499.75
3654 -1
J1155 3	#cons1[1156]
1154 -2500.25
1155 2499.75
3655 -1
J1156 3	#cons1[1157]
1155 -2500.25
1156 2499.75
3656 -1
J1157 3	#cons1[1158]
1156 -2500.25
1157 2499.75
3657 -1
J1158 3	#cons1[1159]
1157 -2500.25
1158 2499.75
3658 -1
J1159 3	#cons1[1160]
1158 -2500.25
1159 2499.75
3659 -1
J1160 3	#cons1[1161]
1159 -2500.25
1160 2499.75
3660 -1
J1161 3	#cons1[1162]
1160 -2500.25
1161 2499.75
3661 -1
J1162 3	#cons1[1163]
1161 -2500.25
1162 2499.75
3662 -1
J1163 3	#cons1[1164]
1162 -2500.25
1163 2499.75
3663 -1
J1164 3	#cons1[1165]
1163 -2500.25
1164 2499.75
3664 -1
J1165 3	#cons1[1166]
1164 -2500.25
1165 2499.75
3665 -1
J1166 3	#cons1[1167]
1165 -2500.25
1166 2499.75
3666 -1
J1167 3	#cons1[1168]
1166 -2500.25
1167 2499.75
3667 -1
J1168 3	#cons1[1169]
1167 -2500.25
1168 2499.75
3668 -1
J1169 3	#cons1[1170]
1168 -2500.25
1169 2499.75
3669 -1
J1170 3	#cons1[1171]
1169 -2500.25
1170 2499.75
3670 -1
J1171 3	#cons1[1172]
1170 -2500.25
1171 2499.75
3671 -1
J1172 3	#cons1[1173]
1171 -2500.25
1172 2499.75
3672 -1
J1173 3	#cons1[1174]
1172 -2500.25
1173 2499.75
3673 -1
J1174 3	#cons1[1175]
1173 -2500.25
1174 2499.75
3674 -1
J1175 3	#cons1[1176]
1174 -2500.25
1175 2499.75
3675 -1
J1176 3	#cons1[1177]
1175 -2500.25
1176 2499.75
3676 -1
J1177 3	#cons1[1178]
1176 -2500.25
1177 2499.75
3677 -1
J1178 3	#cons1[1179]
1177 -2500.25
1178 2499.75
3678 -1
J1179 3	#cons1[1180]
1178 -2500.25
1179 2499.75
3679 -1
J1180 3	#cons1[1181]
1179 -2500.25
1180 2499.75
3680 -1
J1181 3	#cons1[1182]
1180 -2500.25
1181 2499.75
3681 -1
J1182 3	#cons1[1183]
1181 -2500.25
1182 2499.75
3682 -1
J1183 3	#cons1[1184]
1182 -2500.25
1183 2499.75
3683 -1
J1184 3	#cons1[1185]
1183 -2500.25
1184 2499.75
3684 -1
J1185 3	#cons1[1186]
1184 -2500.25
1185 2499.75
3685 -1
J1186 3	#cons1[1187]
1185 -2500.25
1186 2499.75
3686 -1
J1187 3	#cons1[1188]
1186 -2500.25
1187 2499.75
3687 -1
J1188 3	#cons1[1189]
1187 -2500.25
1188 2499.75
3688 -1
J1189 3	#cons1[1190]
1188 -2500.25
1189 2499.75
3689 -1
J1190 3	#cons1[1191]
1189 -2500.25
1190 2499.75
3690 -1
J1191 3	#cons1[1192]
1190 -2500.25
1191 2499.75
3691 -1
J1192 3	#cons1[1193]
1191 -2500.25
1192 2499.75
3692 -1
J1193 3	#cons1[1194]
1192 -2500.25
1193 2499.75
3693 -1
J1194 3	#cons1[1195]
1193 -2500.25
1194 2499.75
3694 -1
J1195 3	#cons1[1196]
1194 -2500.25
1195 2499.75
3695 -1
J1196 3	#cons1[1197]
1195 -2500.25
1196 2499.75
3696 -1
J1197 3	#cons1[1198]
1196 -2500.25
1197 2499.75
3697 -1
J1198 3	#cons1[1199]
1197 -2500.25
1198 2499.75
3698 -1
J1199 3	#cons1[1200]
1198 -2500.25
1199 2499.75
3699 -1
J1200 3	#cons1[1201]
1199 -2500.25
1200 2499.75
3700 -1
J1201 3	#cons1[1202]
1200 -2500.25
1201 2499.75
3701 -1
J1202 3	#cons1[1203]
1201 -2500.25
1202 2499.75
3702 -1
J1203 3	#cons1[1204]
1202 -2500.25
1203 2499.75
3703 -1
J1204 3	#cons1[1205]
1203 -2500.25
1204 2499.75
3704 -1
J1205 3	#cons1[1206]
1204 -2500.25
1205 2499.75
3705 -1
J1206 3	#cons1[1207]
1205 -2500.25
1206 2499.75
3706 -1
J1207 3	#cons1[1208]
1206 -2500.25
1207 2499.75
3707 -1
J1208 3	#cons1[1209]
1207 -2500.25
1208 2499.75
3708 -1
J1209 3	#cons1[1210]
1208 -2500.25
1209 2499.75
3709 -1
J1210 3	#cons1[1211]
1209 -2500.25
1210 2499.75
3710 -1
J1211 3	#cons1[1212]
1210 -2500.25
1211 2499.75
3711 -1
J1212 3	#cons1[1213]
1211 -2500.25
1212 2499.75
3712 -1
J1213 3	#cons1[1214]
1212 -2500.25
1213 2499.75
3713 -1
J1214 3	#cons1[1215]
1213 -2500.25
1214 2499.75
3714 -1
J1215 3	#cons1[1216]
1214 -2500.25
1215 2499.75
3715 -1
J1216 3	#cons1[1217]
1215 -2500.25
1216 2499.75
3716 -1
J1217 3	#cons1[1218]
1216 -2500.25
1217 2499.75
3717 -1
J1218 3	#cons1[1219]
1217 -2500.25
1218 2499.75
3718 -1
J1219 3	#cons1[1220]
1218 -2500.25
1219 2499.75
3719 -1
J1220 3	#cons1[1221]
1219 -2500.25
1220 2499.75
3720 -1
J1221 3	#cons1[1222]
1220 -2500.25
1221 2499.75
3721 -1
J1222 3	#cons1[1223]
1221 -2500.25
1222 2499.75
3722 -1
J1223 3	#cons1[1224]
1222 -2500.25
1223 2499.75
3723 -1
J1224 3	#cons1[1225]
1223 -2500.25
1224 2499.75
3724 -1
J1225 3	#cons1[1226]
1224 -2500.25
1225 2499.75
3725 -1
J1226 3	#cons1[1227]
1225 -2500.25
1226 2499.75
3726 -1
J1227 3	#cons1[1228]
1226 -2500.25
1227 2499.75
3727 -1
J1228 3	#cons1[1229]
1227 -2500.25
1228 2499.75
3728 -1
J1229 3	#cons1[1230]
1228 -2500.25
1229 2499.75
3729 -1
J1230 3	#cons1[1231]
1229 -2500.25
1230 2499.75
3730 -1
J1231 3	#cons1[1232]
1230 -2500.25
1231 2499.75
3731 -1
J1232 3	#cons1[1233]
1231 -2500.25
1232 2499.75
3732 -1
J1233 3	#cons1[1234]
1232 -2500.25
1233 2499.75
3733 -1
J1234 3	#cons1[1235]
1233 -2500.25
1234 2499.75
3734 -1
J1235 3	#cons1[1236]
1234 -2500.25
1235 2499.75
3735 -1
J1236 3	#cons1[1237]
1235 -2500.25
1236 2499.75
3736 -1
J1237 3	#cons1[1238]
1236 -2500.25
1237 2499.75
3737 -1
J1238 3	#cons1[1239]
1237 -2500.25
1238 2499.75
3738 -1
J1239 3	#cons1[1240]
1238 -2500.25
1239 2499.75
3739 -1
J1240 3	#cons1[1241]
1239 -2500.25
1240 2499.75
3740 -1
J1241 3	#cons1[1242]
1240 -2500.25
1241 2499.75
3741 -1
J1242 3	#cons1[1243]
1241 -2500.25
1242 2499.75
3742 -1
J1243 3	#cons1[1244]
1242 -2500.25
1243 2499.75
3743 -1
J1244 3	#cons1[1245]
1243 -2500.25
1244 2499.75
3744 -1
J1245 3	#cons1[1246]
1244 -2500.25
1245 2499.75
3745 -1
J1246 3	#cons1[1247]
1245 -2500.25
1246 2499.75
3746 -1
J1247 3	#cons1[1248]
1246 -2500.25
1247 2499.75
3747 -1
J1248 3	#cons1[1249]
1247 -2500.25
1248 2499.75
3748 -1
J1249 3	#cons1[1250]
1248 -2500.25
1249 2499.75
3749 -1
J1250 3	#cons1[1251]
1249 -2500.25
1250 2499.75
3750 -1
J1251 3	#cons1[1252]
1250 -2500.25
1251 2499.75
3751 -1
J1252 3	#cons1[1253]
1251 -2500.25
1252 2499.75
3752 -1
J1253 3	#cons1[1254]
1252 -2500.25
1253 2499.75
3753 -1
J1254 3	#cons1[1255]
1253 -2500.25
1254 2499.75
3754 -1
J1255 3	#cons1[1256]
1254 -2500.25
1255 2499.75
3755 -1
J1256 3	#cons1[1257]
1255 -2500.25
1256 2499.75
3756 -1
J1257 3	#cons1[1258]
1256 -2500.25
1257 2499.75
3757 -1
J1258 3	#cons1[1259]
1257 -2500.25
1258 2499.75
3758 -1
J1259 3	#cons1[1260]
1258 -2500.25
1259 2499.75
3759 -1
J1260 3	#cons1[1261]
1259 -2500.25
1260 2499.75
3760 -1
J1261 3	#cons1[1262]
1260 -2500.25
1261 2499.75
3761 -1
J1262 3	#cons1[1263]
1261 -2500.25
1262 2499.75
3762 -1
J1263 3	#cons1[1264]
1262 -2500.25
1263 2499.75
3763 -1
J1264 3	#cons1[1265]
1263 -2500.25
1264 2499.75
3764 -1
J1265 3	#cons1[1266]
1264 -2500.25
1265 2499.75
3765 -1
J1266 3	#cons1[1267]
1265 -2500.25
1266 2499.75
3766 -1
J1267 3	#cons1[1268]
1266 -2500.25
1267 2499.75
3767 -1
J1268 3	#cons1[1269]
1267 -2500.25
1268 2499.75
3768 -1
J1269 3	#cons1[1270]
1268 -2500.25
1269 2499.75
3769 -1
J1270 3	#cons1[1271]
1269 -2500.25
1270 2499.75
3770 -1
J1271 3	#cons1[1272]
1270 -2500.25
1271 2499.75
3771 -1
J1272 3	#cons1[1273]
1271 -2500.25
1272 2499.75
3772 -1
J1273 3	#cons1[1274]
1272 -2500.25
1273 2499.75
3773 -1
J1274 3	#cons1[1275]
1273 -2500.25
1274 2499.75
3774 -1
J1275 3	#cons1[1276]
1274 -2500.25
1275 2499.75
3775 -1
J1276 3	#cons1[1277]
1275 -2500.25
1276 2499.75
3776 -1
J1277 3	#cons1[1278]
1276 -2500.25
1277 2499.75
3777 -1
J1278 3	#cons1[1279]
1277 -2500.25
1278 2499.75
3778 -1
J1279 3	#cons1[1280]
1278 -2500.25
1279 2499.75
3779 -1
J1280 3	#cons1[1281]
1279 -2500.25
1280 2499.75
3780 -1
J1281 3	#cons1[1282]
1280 -2500.25
1281 2499.75
3781 -1
J1282 3	#cons1[1283]
1281 -2500.25
1282 2499.75
3782 -1
J1283 3	#cons1[1284]
1282 -2500.25
1283 2499.75
3783 -1
J1284 3	#cons1[1285]
1283 -2500.25
1284 2499.75
3784 -1
J1285 3	#cons1[1286]
1284 -2500.25
1285 2499.75
3785 -1
J1286 3	#cons1[1287]
1285 -2500.25
1286 2499.75
3786 -1
J1287 3	#cons1[1288]
1286 -2500.25
1287 2499.75
3787 -1
J1288 3	#cons1[1289]
1287 -2500.25
1288 2499.75
3788 -1
J1289 3	#cons1[1290]
1288 -2500.25
1289 2499.75
3789 -1
J1290 3	#cons1[1291]
1289 -2500.25
1290 2499.75
3790 -1
J1291 3	#cons1[1292]
1290 -2500.25
1291 2499.75
3791 -1
J1292 3	#cons1[1293]
1291 -2500.25
1292 2499.75
3792 -1
J1293 3	#cons1[1294]
1292 -2500.25
1293 2499.75
3793 -1
J1294 3	#cons1[1295]
1293 -2500.25
1294 2499.75
3794 -1
J1295 3	#cons1[1296]
1294 -2500.25
1295 2499.75
3795 -1
J1296 3	#cons1[1297]
1295 -2500.25
1296 2499.75
3796 -1
J1297 3	#cons1[1298]
1296 -2500.25
1297 2499.75
3797 -1
J1298 3	#cons1[1299]
1297 -2500.25
1298 2499.75
3798 -1
J1299 3	#cons1[1300]
1298 -2500.25
1299 2499.75
3799 -1
J1300 3	#cons1[1301]
1299 -2500.25
1300 2499.75
3800 -1
J1301 3	#cons1[1302]
1300 -2500.25
1301 2499.75
3801 -1
J1302 3	#cons1[1303]
1301 -2500.25
1302 2499.75
3802 -1
J1303 3	#cons1[1304]
1302 -2500.25
1303 2499.75
3803 -1
J1304 3	#cons1[1305]
1303 -2500.25
1304 2499.75
3804 -1
J1305 3	#cons1[1306]
1304 -2500.25
1305 2499.75
3805 -1
J1306 3	#cons1[1307]
1305 -2500.25
1306 2499.75
3806 -1
J1307 3	#cons1[1308]
1306 -2500.25
1307 2499.75
3807 -1
J1308 3	#cons1[1309]
1307 -2500.25
1308 2499.75
3808 -1
J1309 3	#cons1[1310]
1308 -2500.25
1309 2499.75
3809 -1
J1310 3	#cons1[1311]
1309 -2500.25
1310 2499.75
3810 -1
J1311 3	#cons1[1312]
1310 -2500.25
1311 2499.75
3811 -1
J1312 3	#cons1[1313]
1311 -2500.25
1312 2499.75
3812 -1
J1313 3	#cons1[1314]
1312 -2500.25
1313 2499.75
3813 -1
J1314 3	#cons1[1315]
1313 -2500.25
1314 2499.75
3814 -1
J1315 3	#cons1[1316]
1314 -2500.25
1315 2499.75
3815 -1
J1316 3	#cons1[1317]
1315 -2500.25
1316 2499.75
3816 -1
J1317 3	#cons1[1318]
1316 -2500.25
1317 2499.75
3817 -1
J1318 3	#cons1[1319]
1317 -2500.25
1318 2499.75
3818 -1
J1319 3	#cons1[1320]
1318 -2500.25
1319 2499.75
3819 -1
J1320 3	#cons1[1321]
1319 -2500.25
1320 2499.75
3820 -1
J1321 3	#cons1[1322]
1320 -2500.25
1321 2499.75
3821 -1
J1322 3	#cons1[1323]
1321 -2500.25
1322 2499.75
3822 -1
J1323 3	#cons1[1324]
1322 -2500.25
1323 2499.75
3823 -1
J1324 3	#cons1[1325]
1323 -2500.25
1324 2499.75
3824 -1
J1325 3	#cons1[1326]
1324 -2500.25
1325 2499.75
3825 -1
J1326 3	#cons1[1327]
1325 -2500.25
1326 2499.75
3826 -1
J1327 3	#cons1[1328]
1326 -2500.25
1327 2499.75
3827 -1
J1328 3	#cons1[1329]
1327 -2500.25
1328 2499.75
3828 -1
J1329 3	#cons1[1330]
1328 -2500.25
1329 2499.75
3829 -1
J1330 3	#cons1[1331]
1329 -2500.25
1330 2499.75
3830 -1
J1331 3	#cons1[1332]
1330 -2500.25
1331 2499.75
3831 -1
J1332 3	#cons1[1333]
1331 -2500.25
1332 2499.75
3832 -1
J1333 3	#cons1[1334]
1332 -2500.25
1333 2499.75
3833 -1
J1334 3	#cons1[1335]
1333 -2500.25
1334 2499.75
3834 -1
J1335 3	#cons1[1336]
1334 -2500.25
1335 2499.75
3835 -1
J1336 3	#cons1[1337]
1335 -2500.25
1336 2499.75
3836 -1
J1337 3	#cons1[1338]
1336 -2500.25
1337 2499.75
3837 -1
J1338 3	#cons1[1339]
1337 -2500.25
1338 2499.75
3838 -1
J1339 3	#cons1[1340]
1338 -2500.25
1339 2499.75
3839 -1
J1340 3	#cons1[1341]
1339 -2500.25
1340 2499.75
3840 -1
J1341 3	#cons1[1342]
1340 -2500.25
1341 2499.75
3841 -1
J1342 3	#cons1[1343]
1341 -2500.25
1342 2499.75
3842 -1
J1343 3	#cons1[1344]
1342 -2500.25
1343 2499.75
3843 -1
J1344 3	#cons1[1345]
1343 -2500.25
1344 2499.75
3844 -1
J1345 3	#cons1[1346]
1344 -2500.25
1345 2499.75
3845 -1
J1346 3	#cons1[1347]
1345 -2500.25
1346 2499.75
3846 -1
J1347 3	#cons1[1348]
1346 -2500.25
1347 2499.75
3847 -1
J1348 3	#cons1[1349]
1347 -2500.25
1348 2499.75
3848 -1
J1349 3	#cons1[1350]
1348 -2500.25
1349 2499.75
3849 -1
J1350 3	#cons1[1351]
1349 -2500.25
1350 2499.75
3850 -1
J1351 3	#cons1[1352]
1350 -2500.25
1351 2499.75
3851 -1
J1352 3	#cons1[1353]
1351 -2500.25
1352 2499.75
3852 -1
J1353 3	#cons1[1354]
1352 -2500.25
1353 2499.75
3853 -1
J1354 3	#cons1[1355]
1353 -2500.25
1354 2499.75
3854 -1
J1355 3	#cons1[1356]
1354 -2500.25
1355 2499.75
3855 -1
J1356 3	#cons1[1357]
1355 -2500.25
1356 2499.75
3856 -1
J1357 3	#cons1[1358]
1356 -2500.25
1357 2499.75
3857 -1
J1358 3	#cons1[1359]
1357 -2500.25
1358 2499.75
3858 -1
J1359 3	#cons1[1360]
1358 -2500.25
1359 2499.75
3859 -1
J1360 3	#cons1[1361]
1359 -2500.25
1360 2499.75
3860 -1
J1361 3	#cons1[1362]
1360 -2500.25
1361 2499.75
3861 -1
J1362 3	#cons1[1363]
1361 -2500.25
1362 2499.75
3862 -1
J1363 3	#cons1[1364]
1362 -2500.25
1363 2499.75
3863 -1
J1364 3	#cons1[1365]
1363 -2500.25
1364 2499.75
3864 -1
J1365 3	#cons1[1366]
1364 -2500.25
1365 2499.75
3865 -1
J1366 3	#cons1[1367]
1365 -2500.25
1366 2499.75
3866 -1
J1367 3	#cons1[1368]
1366 -2500.25
1367 2499.75
3867 -1
J1368 3	#cons1[1369]
1367 -2500.25
1368 2499.75
3868 -1
J1369 3	#cons1[1370]
1368 -2500.25
1369 2499.75
3869 -1
J1370 3	#cons1[1371]
1369 -2500.25
1370 2499.75
3870 -1
J1371 3	#cons1[1372]
1370 -2500.25
1371 2499.75
3871 -1
J1372 3	#cons1[1373]
1371 -2500.25
1372 2499.75
3872 -1
J1373 3	#cons1[1374]
1372 -2500.25
1373 2499.75
3873 -1
J1374 3	#cons1[1375]
1373 -2500.25
1374 2499.75
3874 -1
J1375 3	#cons1[1376]
1374 -2500.25
1375 2499.75
3875 -1
J1376 3	#cons1[1377]
1375 -2500.25
1376 2499.75
3876 -1
J1377 3	#cons1[1378]
1376 -2500.25
1377 2499.75
3877 -1
J1378 3	#cons1[1379]
1377 -2500.25
1378 2499.75
3878 -1
J1379 3	#cons1[1380]
1378 -2500.25
1379 2499.75
3879 -1
J1380 3	#cons1[1381]
1379 -2500.25
1380 2499.75
3880 -1
J1381 3	#cons1[1382]
1380 -2500.25
1381 2499.75
3881 -1
J1382 3	#cons1[1383]
1381 -2500.25
1382 2499.75
3882 -1
J1383 3	#cons1[1384]
1382 -2500.25
1383 2499.75
3883 -1
J1384 3	#cons1[1385]
1383 -2500.25
1384 2499.75
3884 -1
J1385 3	#cons1[1386]
1384 -2500.25
1385 2499.75
3885 -1
J1386 3	#cons1[1387]
1385 -2500.25
1386 2499.75
3886 -1
J1387 3	#cons1[1388]
1386 -2500.25
1387 2499.75
3887 -1
J1388 3	#cons1[1389]
1387 -2500.25
1388 2499.75
3888 -1
J1389 3	#cons1[1390]
1388 -2500.25
1389 2499.75
3889 -1
J1390 3	#cons1[1391]
1389 -2500.25
1390 2499.75
3890 -1
J1391 3	#cons1[1392]
1390 -2500.25
1391 2499.75
3891 -1
J1392 3	#cons1[1393]
1391 -2500.25
1392 2499.75
3892 -1
J1393 3	#cons1[1394]
1392 -2500.25
1393 2499.75
3893 -1
J1394 3	#cons1[1395]
1393 -2500.25
1394 2499.75
3894 -1
J1395 3	#cons1[1396]
1394 -2500.25
1395 2499.75
3895 -1
J1396 3	#cons1[1397]
1395 -2500.25
1396 2499.75
3896 -1
J1397 3	#cons1[1398]
1396 -2500.25
1397 2499.75
3897 -1
J1398 3	#cons1[1399]
1397 -2500.25
1398 2499.75
3898 -1
J1399 3	#cons1[1400]
1398 -2500.25
1399 2499.75
3899 -1
J1400 3	#cons1[1401]
1399 -2500.25
1400 2499.75
3900 -1
J1401 3	#cons1[1402]
1400 -2500.25
1401 2499.75
3901 -1
J1402 3	#cons1[1403]
1401 -2500.25
1402 2499.75
3902 -1
J1403 3	#cons1[1404]
1402 -2500.25
1403 2499.75
3903 -1
J1404 3	#cons1[1405]
1403 -2500.25
1404 2499.75
3904 -1
J1405 3	#cons1[1406]
1404 -2500.25
1405 2499.75
3905 -1
J1406 3	#cons1[1407]
1405 -2500.25
1406 2499.75
3906 -1
J1407 3	#cons1[1408]
1406 -2500.25
1407 2499.75
3907 -1
J1408 3	#cons1[1409]
1407 -2500.25
1408 2499.75
3908 -1
J1409 3	#cons1[1410]
1408 -2500.25
1409 2499.75
3909 -1
J1410 3	#cons1[1411]
1409 -2500.25
1410 2499.75
3910 -1
J1411 3	#cons1[1412]
1410 -2500.25
1411 2499.75
3911 -1
J1412 3	#cons1[1413]
1411 -2500.25
1412 2499.75
3912 -1
J1413 3	#cons1[1414]
1412 -2500.25
1413 2499.75
3913 -1
J1414 3	#cons1[1415]
1413 -2500.25
1414 2499.75
3914 -1
J1415 3	#cons1[1416]
1414 -2500.25
1415 2499.75
3915 -1
J1416 3	#cons1[1417]
1415 -2500.25
1416 2499.75
3916 -1
J1417 3	#cons1[1418]
1416 -2500.25
1417 2499.75
3917 -1
J1418 3	#cons1[1419]
1417 -2500.25
1418 2499.75
3918 -1
J1419 3	#cons1[1420]
1418 -2500.25
1419 2499.75
3919 -1
J1420 3	#cons1[1421]
1419 -2500.25
1420 2499.75
3920 -1
J1421 3	#cons1[1422]
1420 -2500.25
1421 2499.75
3921 -1
J1422 3	#cons1[1423]
1421 -2500.25
1422 2499.75
3922 -1
J1423 3	#cons1[1424]
1422 -2500.25
1423 2499.75
3923 -1
J1424 3	#cons1[1425]
1423 -2500.25
1424 2499.75
3924 -1
J1425 3	#cons1[1426]
1424 -2500.25
1425 2499.75
3925 -1
J1426 3	#cons1[1427]
1425 -2500.25
1426 2499.75
3926 -1
J1427 3	#cons1[1428]
1426 -2500.25
1427 2499.75
3927 -1
J1428 3	#cons1[1429]
1427 -2500.25
1428 2499.75
3928 -1
J1429 3	#cons1[1430]
1428 -2500.25
1429 2499.75
3929 -1
J1430 3	#cons1[1431]
1429 -2500.25
1430 2499.75
3930 -1
J1431 3	#cons1[1432]
1430 -2500.25
1431 2499.75
3931 -1
J1432 3	#cons1[1433]
1431 -2500.25
1432 2499.75
3932 -1
J1433 3	#cons1[1434]
1432 -2500.25
1433 2499.75
3933 -1
J1434 3	#cons1[1435]
1433 -2500.25
1434 2499.75
3934 -1
J1435 3	#cons1[1436]
1434 -2500.25
1435 2499.75
3935 -1
J1436 3	#cons1[1437]
1435 -2500.25
1436 2499.75
3936 -1
J1437 3	#cons1[1438]
1436 -2500.25
1437 2499.75
3937 -1
J1438 3	#cons1[1439]
1437 -2500.25
1438 2499.75
3938 -1
J1439 3	#cons1[1440]
1438 -2500.25
1439 2499.75
3939 -1
J1440 3	#cons1[1441]
1439 -2500.25
1440 2499.75
3940 -1
J1441 3	#cons1[1442]
1440 -2500.25
1441 2499.75
3941 -1
J1442 3	#cons1[1443]
1441 -2500.25
1442 2499.75
3942 -1
J1443 3	#cons1[1444]
1442 -2500.25
1443 2499.75
3943 -1
J1444 3	#cons1[1445]
1443 -2500.25
1444 2499.75
3944 -1
J1445 3	#cons1[1446]
1444 -2500.25
1445 2499.75
3945 -1
J1446 3	#cons1[1447]
1445 -2500.25
1446 2499.75
3946 -1
J1447 3	#cons1[1448]
1446 -2500.25
1447 2499.75
3947 -1
J1448 3	#cons1[1449]
1447 -2500.25
1448 2499.75
3948 -1
J1449 3	#cons1[1450]
1448 -2500.25
1449 2499.75
3949 -1
J1450 3	#cons1[1451]
1449 -2500.25
1450 2499.75
3950 -1
J1451 3	#cons1[1452]
1450 -2500.25
1451 2499.75
3951 -1
J1452 3	#cons1[1453]
1451 -2500.25
1452 2499.75
3952 -1
J1453 3	#cons1[1454]
1452 -2500.25
1453 2499.75
3953 -1
J1454 3	#cons1[1455]
1453 -2500.25
1454 2499.75
3954 -1
J1455 3	#cons1[1456]
1454 -2500.25
1455 2499.75
3955 -1
J1456 3	#cons1[1457]
1455 -2500.25
1456 2499.75
3956 -1
J1457 3	#cons1[1458]
1456 -2500.25
1457 2499.75
3957 -1
J1458 3	#cons1[1459]
1457 -2500.25
1458 2499.75
3958 -1
J1459 3	#cons1[1460]
1458 -2500.25
1459 2499.75
3959 -1
J1460 3	#cons1[1461]
1459 -2500.25
1460 2499.75
3960 -1
J1461 3	#cons1[1462]
1460 -2500.25
1461 2499.75
3961 -1
J1462 3	#cons1[1463]
1461 -2500.25
1462 2499.75
3962 -1
J1463 3	#cons1[1464]
1462 -2500.25
1463 2499.75
3963 -1
J1464 3	#cons1[1465]
1463 -2500.25
1464 2499.75
3964 -1
J1465 3	#cons1[1466]
1464 -2500.25
1465 2499.75
3965 -1
J1466 3	#cons1[1467]
1465 -2500.25
1466 2499.75
3966 -1
J1467 3	#cons1[1468]
1466 -2500.25
1467 2499.75
3967 -1
J1468 3	#cons1[1469]
1467 -2500.25
1468 2499.75
3968 -1
J1469 3	#cons1[1470]
1468 -2500.25
1469 2499.75
3969 -1
J1470 3	#cons1[1471]
1469 -2500.25
1470 2499.75
3970 -1
J1471 3	#cons1[1472]
1470 -2500.25
1471 2499.75
3971 -1
J1472 3	#cons1[1473]
1471 -2500.25
1472 2499.75
3972 -1
J1473 3	#cons1[1474]
1472 -2500.25
1473 2499.75
3973 -1
J1474 3	#cons1[1475]
1473 -2500.25
1474 2499.75
3974 -1
J1475 3	#cons1[1476]
1474 -2500.25
1475 2499.75
3975 -1
J1476 3	#cons1[1477]
1475 -2500.25
1476 2499.75
3976 -1
J1477 3	#cons1[1478]
1476 -2500.25
1477 2499.75
3977 -1
J1478 3	#cons1[1479]
1477 -2500.25
1478 2499.75
3978 -1
J1479 3	#cons1[1480]
1478 -2500.25
1479 2499.75
3979 -1
J1480 3	#cons1[1481]
1479 -2500.25
1480 2499.75
3980 -1
J1481 3	#cons1[1482]
1480 -2500.25
1481 2499.75
3981 -1
J1482 3	#cons1[1483]
1481 -2500.25
1482 2499.75
3982 -1
J1483 3	#cons1[1484]
1482 -2500.25
1483 2499.75
3983 -1
J1484 3	#cons1[1485]
1483 -2500.25
1484 2499.75
3984 -1
J1485 3	#cons1[1486]
1484 -2500.25
1485 2499.75
3985 -1
J1486 3	#cons1[1487]
1485 -2500.25
1486 2499.75
3986 -1
J1487 3	#cons1[1488]
1486 -2500.25
1487 2499.75
3987 -1
J1488 3	#cons1[1489]
1487 -2500.25
1488 2499.75
3988 -1
J1489 3	#cons1[1490]
1488 -2500.25
1489 2499.75
3989 -1
J1490 3	#cons1[1491]
1489 -2500.25
1490 2499.75
3990 -1
J1491 3	#cons1[1492]
1490 -2500.25
1491 2499.75
3991 -1
J1492 3	#cons1[1493]
1491 -2500.25
1492 2499.75
3992 -1
J1493 3	#cons1[1494]
1492 -2500.25
1493 2499.75
3993 -1
J1494 3	#cons1[1495]
1493 -2500.25
1494 2499.75
3994 -1
J1495 3	#cons1[1496]
1494 -2500.25
1495 2499.75
3995 -1
J1496 3	#cons1[1497]
1495 -2500.25
1496 2499.75
3996 -1
J1497 3	#cons1[1498]
1496 -2500.25
1497 2499.75
3997 -1
J1498 3	#cons1[1499]
1497 -2500.25
1498 2499.75
3998 -1
J1499 3	#cons1[1500]
1498 -2500.25
1499 2499.75
3999 -1
J1500 3	#cons1[1501]
1499 -2500.25
1500 2499.75
4000 -1
J1501 3	#cons1[1502]
1500 -2500.25
1501 2499.75
4001 -1
J1502 3	#cons1[1503]
1501 -2500.25
1502 2499.75
4002 -1
J1503 3	#cons1[1504]
1502 -2500.25
1503 2499.75
4003 -1
J1504 3	#cons1[1505]
1503 -2500.25
1504 2499.75
4004 -1
J1505 3	#cons1[1506]
1504 -2500.25
1505 2499.75
4005 -1
J1506 3	#cons1[1507]
1505 -2500.25
1506 2499.75
4006 -1
J1507 3	#cons1[1508]
1506 -2500.25
1507 2499.75
4007 -1
J1508 3	#cons1[1509]
1507 -2500.25
1508 2499.75
4008 -1
J1509 3	#cons1[1510]
1508 -2500.25
1509 2499.75
4009 -1
J1510 3	#cons1[1511]
1509 -2500.25
1510 2499.75
4010 -1
J1511 3	#cons1[1512]
1510 -2500.25
1511 2499.75
4011 -1
J1512 3	#cons1[1513]
1511 -2500.25
1512 2499.75
4012 -1
J1513 3	#cons1[1514]
1512 -2500.25
1513 2499.75
4013 -1
J1514 3	#cons1[1515]
1513 -2500.25
1514 2499.75
4014 -1
J1515 3	#cons1[1516]
1514 -2500.25
1515 2499.75
4015 -1
J1516 3	#cons1[1517]
1515 -2500.25
1516 2499.75
4016 -1
J1517 3	#cons1[1518]
1516 -2500.25
1517 2499.75
4017 -1
J1518 3	#cons1[1519]
1517 -2500.25
1518 2499.75
4018 -1
J1519 3	#cons1[1520]
1518 -2500.25
1519 2499.75
4019 -1
J1520 3	#cons1[1521]
1519 -2500.25
1520 2499.75
4020 -1
J1521 3	#cons1[1522]
1520 -2500.25
1521 2499.75
4021 -1
J1522 3	#cons1[1523]
1521 -2500.25
1522 2499.75
4022 -1
J1523 3	#cons1[1524]
1522 -2500.25
1523 2499.75
4023 -1
J1524 3	#cons1[1525]
1523 -2500.25
1524 2499.75
4024 -1
J1525 3	#cons1[1526]
1524 -2500.25
1525 2499.75
4025 -1
J1526 3	#cons1[1527]
1525 -2500.25
1526 2499.75
4026 -1
J1527 3	#cons1[1528]
1526 -2500.25
1527 2499.75
4027 -1
J1528 3	#cons1[1529]
1527 -2500.25
1528 2499.75
4028 -1
J1529 3	#cons1[1530]
1528 -2500.25
1529 2499.75
4029 -1
J1530 3	#cons1[1531]
1529 -2500.25
1530 2499.75
4030 -1
J1531 3	#cons1[1532]
1530 -2500.25
1531 2499.75
4031 -1
J1532 3	#cons1[1533]
1531 -2500.25
1532 2499.75
4032 -1
J1533 3	#cons1[1534]
1532 -2500.25
1533 2499.75
4033 -1
J1534 3	#cons1[1535]
1533 -2500.25
1534 2499.75
4034 -1
J1535 3	#cons1[1536]
1534 -2500.25
1535 2499.75
4035 -1
J1536 3	#cons1[1537]
1535 -2500.25
1536 2499.75
4036 -1
J1537 3	#cons1[1538]
1536 -2500.25
1537 2499.75
4037 -1
J1538 3	#cons1[1539]
1537 -2500.25
1538 2499.75
4038 -1
J1539 3	#cons1[1540]
1538 -2500.25
1539 2499.75
4039 -1
J1540 3	#cons1[1541]
1539 -2500.25
1540 2499.75
4040 -1
J1541 3	#cons1[1542]
1540 -2500.25
1541 2499.75
4041 -1
J1542 3	#cons1[1543]
1541 -2500.25
1542 2499.75
4042 -1
J1543 3	#cons1[1544]
1542 -2500.25
1543 2499.75
4043 -1
J1544 3	#cons1[1545]
1543 -2500.25
1544 2499.75
4044 -1
J1545 3	#cons1[1546]
1544 -2500.25
1545 2499.75
4045 -1
J1546 3	#cons1[1547]
1545 -2500.25
1546 2499.75
4046 -1
J1547 3	#cons1[1548]
1546 -2500.25
1547 2499.75
4047 -1
J1548 3	#cons1[1549]
1547 -2500.25
1548 2499.75
4048 -1
J1549 3	#cons1[1550]
1548 -2500.25
1549 2499.75
4049 -1
J1550 3	#cons1[1551]
1549 -2500.25
1550 2499.75
4050 -1
J1551 3	#cons1[1552]
1550 -2500.25
1551 2499.75
4051 -1
J1552 3	#cons1[1553]
1551 -2500.25
1552 2499.75
4052 -1
J1553 3	#cons1[1554]
1552 -2500.25
1553 2499.75
4053 -1
J1554 3	#cons1[1555]
1553 -2500.25
1554 2499.75
4054 -1
J1555 3	#cons1[1556]
1554 -2500.25
1555 2499.75
4055 -1
J1556 3	#cons1[1557]
1555 -2500.25
1556 2499.75
4056 -1
J1557 3	#cons1[1558]
1556 -2500.25
1557 2499.75
4057 -1
J1558 3	#cons1[1559]
1557 -2500.25
1558 2499.75
4058 -1
J1559 3	#cons1[1560]
1558 -2500.25
1559 2499.75
4059 -1
J1560 3	#cons1[1561]
1559 -2500.25
1560 2499.75
4060 -1
J1561 3	#cons1[1562]
1560 -2500.25
1561 2499.75
4061 -1
J1562 3	#cons1[1563]
1561 -2500.25
1562 2499.75
4062 -1
J1563 3	#cons1[1564]
1562 -2500.25
1563 2499.75
4063 -1
J1564 3	#cons1[1565]
1563 -2500.25
1564 2499.75
4064 -1
J1565 3	#cons1[1566]
1564 -2500.25
1565 2499.75
4065 -1
J1566 3	#cons1[1567]
1565 -2500.25
1566 2499.75
4066 -1
J1567 3	#cons1[1568]
1566 -2500.25
1567 2499.75
4067 -1
J1568 3	#cons1[1569]
1567 -2500.25
1568 2499.75
4068 -1
J1569 3	#cons1[1570]
1568 -2500.25
1569 2499.75
4069 -1
J1570 3	#cons1[1571]
1569 -2500.25
1570 2499.75
4070 -1
J1571 3	#cons1[1572]
1570 -2500.25
1571 2499.75
4071 -1
J1572 3	#cons1[1573]
1571 -2500.25
1572 2499.75
4072 -1
J1573 3	#cons1[1574]
1572 -2500.25
1573 2499.75
4073 -1
J1574 3	#cons1[1575]
1573 -2500.25
1574 2499.75
4074 -1
J1575 3	#cons1[1576]
1574 -2500.25
1575 2499.75
4075 -1
J1576 3	#cons1[1577]
1575 -2500.25
1576 2499.75
4076 -1
J1577 3	#cons1[1578]
1576 -2500.25
1577 2499.75
4077 -1
J1578 3	#cons1[1579]
1577 -2500.25
1578 2499.75
4078 -1
J1579 3	#cons1[1580]
1578 -2500.25
1579 2499.75
4079 -1
J1580 3	#cons1[1581]
1579 -2500.25
1580 2499.75
4080 -1
J1581 3	#cons1[1582]
1580 -2500.25
1581 2499.75
4081 -1
J1582 3	#cons1[1583]
1581 -2500.25
1582 2499.75
4082 -1
J1583 3	#cons1[1584]
1582 -2500.25
1583 2499.75
4083 -1
J1584 3	#cons1[1585]
1583 -2500.25
1584 2499.75
4084 -1
J1585 3	#cons1[1586]
1584 -2500.25
1585 2499.75
4085 -1
J1586 3	#cons1[1587]
1585 -2500.25
1586 2499.75
4086 -1
J1587 3	#cons1[1588]
1586 -2500.25
1587 2499.75
4087 -1
J1588 3	#cons1[1589]
1587 -2500.25
1588 2499.75
4088 -1
J1589 3	#cons1[1590]
1588 -2500.25
1589 2499.75
4089 -1
J1590 3	#cons1[1591]
1589 -2500.25
1590 2499.75
4090 -1
J1591 3	#cons1[1592]
1590 -2500.25
1591 2499.75
4091 -1
J1592 3	#cons1[1593]
1591 -2500.25
1592 2499.75
4092 -1
J1593 3	#cons1[1594]
1592 -2500.25
1593 2499.75
4093 -1
J1594 3	#cons1[1595]
1593 -2500.25
1594 2499.75
4094 -1
J1595 3	#cons1[1596]
1594 -2500.25
1595 2499.75
4095 -1
J1596 3	#cons1[1597]
1595 -2500.25
1596 2499.75
4096 -1
J1597 3	#cons1[1598]
1596 -2500.25
1597 2499.75
4097 -1
J1598 3	#cons1[1599]
1597 -2500.25
1598 2499.75
4098 -1
J1599 3	#cons1[1600]
1598 -2500.25
1599 2499.75
4099 -1
J1600 3	#cons1[1601]
1599 -2500.25
1600 2499.75
4100 -1
J1601 3	#cons1[1602]
1600 -2500.25
1601 2499.75
4101 -1
J1602 3	#cons1[1603]
1601 -2500.25
1602 2499.75
4102 -1
J1603 3	#cons1[1604]
1602 -2500.25
1603 2499.75
4103 -1
J1604 3	#cons1[1605]
1603 -2500.25
1604 2499.75
4104 -1
J1605 3	#cons1[1606]
1604 -2500.25
1605 2499.75
4105 -1
J1606 3	#cons1[1607]
1605 -2500.25
1606 2499.75
4106 -1
J1607 3	#cons1[1608]
1606 -2500.25
1607 2499.75
4107 -1
J1608 3	#cons1[1609]
1607 -2500.25
1608 2499.75
4108 -1
J1609 3	#cons1[1610]
1608 -2500.25
1609 2499.75
4109 -1
J1610 3	#cons1[1611]
1609 -2500.25
1610 2499.75
4110 -1
J1611 3	#cons1[1612]
1610 -2500.25
1611 2499.75
4111 -1
J1612 3	#cons1[1613]
1611 -2500.25
1612 2499.75
4112 -1
J1613 3	#cons1[1614]
1612 -2500.25
1613 2499.75
4113 -1
J1614 3	#cons1[1615]
1613 -2500.25
1614 2499.75
4114 -1
J1615 3	#cons1[1616]
1614 -2500.25
1615 2499.75
4115 -1
J1616 3	#cons1[1617]
1615 -2500.25
1616 2499.75
4116 -1
J1617 3	#cons1[1618]
1616 -2500.25
1617 2499.75
4117 -1
J1618 3	#cons1[1619]
1617 -2500.25
1618 2499.75
4118 -1
J1619 3	#cons1[1620]
1618 -2500.25
1619 2499.75
4119 -1
J1620 3	#cons1[1621]
1619 -2500.25
1620 2499.75
4120 -1
J1621 3	#cons1[1622]
1620 -2500.25
1621 2499.75
4121 -1
J1622 3	#cons1[1623]
1621 -2500.25
1622 2499.75
4122 -1
J1623 3	#cons1[1624]
1622 -2500.25
1623 2499.75
4123 -1
J1624 3	#cons1[1625]
1623 -2500.25
1624 2499.75
4124 -1
J1625 3	#cons1[1626]
1624 -2500.25
1625 2499.75
4125 -1
J1626 3	#cons1[1627]
1625 -2500.25
1626 2499.75
4126 -1
J1627 3	#cons1[1628]
1626 -2500.25
1627 2499.75
4127 -1
J1628 3	#cons1[1629]
1627 -2500.25
1628 2499.75
4128 -1
J1629 3	#cons1[1630]
1628 -2500.25
1629 2499.75
4129 -1
J1630 3	#cons1[1631]
1629 -2500.25
1630 2499.75
4130 -1
J1631 3	#cons1[1632]
1630 -2500.25
1631 2499.75
4131 -1
J1632 3	#cons1[1633]
1631 -2500.25
1632 2499.75
4132 -1
J1633 3	#cons1[1634]
1632 -2500.25
1633 2499.75
4133 -1
J1634 3	#cons1[1635]
1633 -2500.25
1634 2499.75
4134 -1
J1635 3	#cons1[1636]
1634 -2500.25
1635 2499.75
4135 -1
J1636 3	#cons1[1637]
1635 -2500.25
1636 2499.75
4136 -1
J1637 3	#cons1[1638]
1636 -2500.25
1637 2499.75
4137 -1
J1638 3	#cons1[1639]
1637 -2500.25
1638 2499.75
4138 -1
J1639 3	#cons1[1640]
1638 -2500.25
1639 2499.75
4139 -1
J1640 3	#cons1[1641]
1639 -2500.25
1640 2499.75
4140 -1
J1641 3	#cons1[1642]
1640 -2500.25
1641 2499.75
4141 -1
J1642 3	#cons1[1643]
1641 -2500.25
1642 2499.75
4142 -1
J1643 3	#cons1[1644]
1642 -2500.25
1643 2499.75
4143 -1
J1644 3	#cons1[1645]
1643 -2500.25
1644 2499.75
4144 -1
J1645 3	#cons1[1646]
1644 -2500.25
1645 2499.75
4145 -1
J1646 3	#cons1[1647]
1645 -2500.25
1646 2499.75
4146 -1
J1647 3	#cons1[1648]
1646 -2500.25
1647 2499.75
4147 -1
J1648 3	#cons1[1649]
1647 -2500.25
1648 2499.75
4148 -1
J1649 3	#cons1[1650]
1648 -2500.25
1649 2499.75
4149 -1
J1650 3	#cons1[1651]
1649 -2500.25
1650 2499.75
4150 -1
J1651 3	#cons1[1652]
1650 -2500.25
1651 2499.75
4151 -1
J1652 3	#cons1[1653]
1651 -2500.25
1652 2499.75
4152 -1
J1653 3	#cons1[1654]
1652 -2500.25
1653 2499.75
4153 -1
J1654 3	#cons1[1655]
1653 -2500.25
1654 2499.75
4154 -1
J1655 3	#cons1[1656]
1654 -2500.25
1655 2499.75
4155 -1
J1656 3	#cons1[1657]
1655 -2500.25
1656 2499.75
4156 -1
J1657 3	#cons1[1658]
1656 -2500.25
1657 2499.75
4157 -1
J1658 3	#cons1[1659]
1657 -2500.25
1658 2499.75
4158 -1
J1659 3	#cons1[1660]
1658 -2500.25
1659 2499.75
4159 -1
J1660 3	#cons1[1661]
1659 -2500.25
1660 2499.75
4160 -1
J1661 3	#cons1[1662]
1660 -2500.25
1661 2499.75
4161 -1
J1662 3	#cons1[1663]
1661 -2500.25
1662 2499.75
4162 -1
J1663 3	#cons1[1664]
1662 -2500.25
1663 2499.75
4163 -1
J1664 3	#cons1[1665]
1663 -2500.25
1664 2499.75
4164 -1
J1665 3	#cons1[1666]
1664 -2500.25
1665 2499.75
4165 -1
J1666 3	#cons1[1667]
1665 -2500.25
1666 2499.75
4166 -1
J1667 3	#cons1[1668]
1666 -2500.25
1667 2499.75
4167 -1
J1668 3	#cons1[1669]
1667 -2500.25
1668 2499.75
4168 -1
J1669 3	#cons1[1670]
1668 -2500.25
1669 2499.75
4169 -1
J1670 3	#cons1[1671]
1669 -2500.25
1670 2499.75
4170 -1
J1671 3	#cons1[1672]
1670 -2500.25
1671 2499.75
4171 -1
J1672 3	#cons1[1673]
1671 -2500.25
1672 2499.75
4172 -1
J1673 3	#cons1[1674]
1672 -2500.25
1673 2499.75
4173 -1
J1674 3	#cons1[1675]
1673 -2500.25
1674 2499.75
4174 -1
J1675 3	#cons1[1676]
1674 -2500.25
1675 2499.75
4175 -1
J1676 3	#cons1[1677]
1675 -2500.25
1676 2499.75
4176 -1
J1677 3	#cons1[1678]
1676 -2500.25
1677 2499.75
4177 -1
J1678 3	#cons1[1679]
1677 -2500.25
1678 2499.75
4178 -1
J1679 3	#cons1[1680]
1678 -2500.25
1679 2499.75
4179 -1
J1680 3	#cons1[1681]
1679 -2500.25
1680 2499.75
4180 -1
J1681 3	#cons1[1682]
1680 -2500.25
1681 2499.75
4181 -1
J1682 3	#cons1[1683]
1681 -2500.25
1682 2499.75
4182 -1
J1683 3	#cons1[1684]
1682 -2500.25
1683 2499.75
4183 -1
J1684 3	#cons1[1685]
1683 -2500.25
1684 2499.75
4184 -1
J1685 3	#cons1[1686]
1684 -2500.25
1685 2499.75
4185 -1
J1686 3	#cons1[1687]
1685 -2500.25
1686 2499.75
4186 -1
J1687 3	#cons1[1688]
1686 -2500.25
1687 2499.75
4187 -1
J1688 3	#cons1[1689]
1687 -2500.25
1688 2499.75
4188 -1
J1689 3	#cons1[1690]
1688 -2500.25
1689 2499.75
4189 -1
J1690 3	#cons1[1691]
1689 -2500.25
1690 2499.75
4190 -1
J1691 3	#cons1[1692]
1690 -2500.25
1691 2499.75
4191 -1
J1692 3	#cons1[1693]
1691 -2500.25
1692 2499.75
4192 -1
J1693 3	#cons1[1694]
1692 -2500.25
1693 2499.75
4193 -1
J1694 3	#cons1[1695]
1693 -2500.25
1694 2499.75
4194 -1
J1695 3	#cons1[1696]
1694 -2500.25
1695 2499.75
4195 -1
J1696 3	#cons1[1697]
1695 -2500.25
1696 2499.75
4196 -1
J1697 3	#cons1[1698]
1696 -2500.25
1697 2499.75
4197 -1
J1698 3	#cons1[1699]
1697 -2500.25
1698 2499.75
4198 -1
J1699 3	#cons1[1700]
1698 -2500.25
1699 2499.75
4199 -1
J1700 3	#cons1[1701]
1699 -2500.25
1700 2499.75
4200 -1
J1701 3	#cons1[1702]
1700 -2500.25
1701 2499.75
4201 -1
J1702 3	#cons1[1703]
1701 -2500.25
1702 2499.75
4202 -1
J1703 3	#cons1[1704]
1702 -2500.25
1703 2499.75
4203 -1
J1704 3	#cons1[1705]
1703 -2500.25
1704 2499.75
4204 -1
J1705 3	#cons1[1706]
1704 -2500.25
1705 2499.75
4205 -1
J1706 3	#cons1[1707]
1705 -2500.25
1706 2499.75
4206 -1
J1707 3	#cons1[1708]
1706 -2500.25
1707 2499.75
4207 -1
J1708 3	#cons1[1709]
1707 -2500.25
1708 2499.75
4208 -1
J1709 3	#cons1[1710]
1708 -2500.25
1709 2499.75
4209 -1
J1710 3	#cons1[1711]
1709 -2500.25
1710 2499.75
4210 -1
J1711 3	#cons1[1712]
1710 -2500.25
1711 2499.75
4211 -1
J1712 3	#cons1[1713]
1711 -2500.25
1712 2499.75
4212 -1
J1713 3	#cons1[1714]
1712 -2500.25
1713 2499.75
4213 -1
J1714 3	#cons1[1715]
1713 -2500.25
1714 2499.75
4214 -1
J1715 3	#cons1[1716]
1714 -2500.25
1715 2499.75
4215 -1
J1716 3	#cons1[1717]
1715 -2500.25
1716 2499.75
4216 -1
J1717 3	#cons1[1718]
1716 -2500.25
1717 2499.75
4217 -1
J1718 3	#cons1[1719]
1717 -2500.25
1718 2499.75
4218 -1
J1719 3	#cons1[1720]
1718 -2500.25
1719 2499.75
4219 -1
J1720 3	#cons1[1721]
1719 -2500.25
1720 2499.75
4220 -1
J1721 3	#cons1[1722]
1720 -2500.25
1721 2499.75
4221 -1
J1722 3	#cons1[1723]
1721 -2500.25
1722 2499.75
4222 -1
J1723 3	#cons1[1724]
1722 -2500.25
1723 2499.75
4223 -1
J1724 3	#cons1[1725]
1723 -2500.25
1724 2499.75
4224 -1
J1725 3	#cons1[1726]
1724 -2500.25
1725 2499.75
4225 -1
J1726 3	#cons1[1727]
1725 -2500.25
1726 2499.75
4226 -1
J1727 3	#cons1[1728]
1726 -2500.25
1727 2499.75
4227 -1
J1728 3	#cons1[1729]
1727 -2500.25
1728 2499.75
4228 -1
J1729 3	#cons1[1730]
1728 -2500.25
1729 2499.75
4229 -1
J1730 3	#cons1[1731]
1729 -2500.25
1730 2499.75
4230 -1
J1731 3	#cons1[1732]
1730 -2500.25
1731 2499.75
4231 -1
J1732 3	#cons1[1733]
1731 -2500.25
1732 2499.75
4232 -1
J1733 3	#cons1[1734]
1732 -2500.25
1733 2499.75
4233 -1
J1734 3	#cons1[1735]
1733 -2500.25
1734 2499.75
4234 -1
J1735 3	#cons1[1736]
1734 -2500.25
1735 2499.75
4235 -1
J1736 3	#cons1[1737]
1735 -2500.25
1736 2499.75
4236 -1
J1737 3	#cons1[1738]
1736 -2500.25
1737 2499.75
4237 -1
J1738 3	#cons1[1739]
1737 -2500.25
1738 2499.75
4238 -1
J1739 3	#cons1[1740]
1738 -2500.25
1739 2499.75
4239 -1
J1740 3	#cons1[1741]
1739 -2500.25
1740 2499.75
4240 -1
J1741 3	#cons1[1742]
1740 -2500.25
1741 2499.75
4241 -1
J1742 3	#cons1[1743]
1741 -2500.25
1742 2499.75
4242 -1
J1743 3	#cons1[1744]
1742 -2500.25
1743 2499.75
4243 -1
J1744 3	#cons1[1745]
1743 -2500.25
1744 2499.75
4244 -1
J1745 3	#cons1[1746]
1744 -2500.25
1745 2499.75
4245 -1
J1746 3	#cons1[1747]
1745 -2500.25
1746 2499.75
4246 -1
J1747 3	#cons1[1748]
1746 -2500.25
1747 2499.75
4247 -1
J1748 3	#cons1[1749]
1747 -2500.25
1748 2499.75
4248 -1
J1749 3	#cons1[1750]
1748 -2500.25
1749 2499.75
4249 -1
J1750 3	#cons1[1751]
1749 -2500.25
1750 2499.75
4250 -1
J1751 3	#cons1[1752]
1750 -2500.25
1751 2499.75
4251 -1
J1752 3	#cons1[1753]
1751 -2500.25
1752 2499.75
4252 -1
J1753 3	#cons1[1754]
1752 -2500.25
1753 2499.75
4253 -1
J1754 3	#cons1[1755]
1753 -2500.25
1754 2499.75
4254 -1
J1755 3	#cons1[1756]
1754 -2500.25
1755 2499.75
4255 -1
J1756 3	#cons1[1757]
1755 -2500.25
1756 2499.75
4256 -1
J1757 3	#cons1[1758]
1756 -2500.25
1757 2499.75
4257 -1
J1758 3	#cons1[1759]
1757 -2500.25
1758 2499.75
4258 -1
J1759 3	#cons1[1760]
1758 -2500.25
1759 2499.75
4259 -1
J1760 3	#cons1[1761]
1759 -2500.25
1760 2499.75
4260 -1
J1761 3	#cons1[1762]
1760 -2500.25
1761 2499.75
4261 -1
J1762 3	#cons1[1763]
1761 -2500.25
1762 2499.75
4262 -1
J1763 3	#cons1[1764]
1762 -2500.25
1763 2499.75
4263 -1
J1764 3	#cons1[1765]
1763 -2500.25
1764 2499.75
4264 -1
J1765 3	#cons1[1766]
1764 -2500.25
1765 2499.75
4265 -1
J1766 3	#cons1[1767]
1765 -2500.25
1766 2499.75
4266 -1
J1767 3	#cons1[1768]
1766 -2500.25
1767 2499.75
4267 -1
J1768 3	#cons1[1769]
1767 -2500.25
1768 2499.75
4268 -1
J1769 3	#cons1[1770]
1768 -2500.25
1769 2499.75
4269 -1
J1770 3	#cons1[1771]
1769 -2500.25
1770 2499.75
4270 -1
J1771 3	#cons1[1772]
1770 -2500.25
1771 2499.75
4271 -1
J1772 3	#cons1[1773]
1771 -2500.25
1772 2499.75
4272 -1
J1773 3	#cons1[1774]
1772 -2500.25
1773 2499.75
4273 -1
J1774 3	#cons1[1775]
1773 -2500.25
1774 2499.75
4274 -1
J1775 3	#cons1[1776]
1774 -2500.25
1775 2499.75
4275 -1
J1776 3	#cons1[1777]
1775 -2500.25
1776 2499.75
4276 -1
J1777 3	#cons1[1778]
1776 -2500.25
1777 2499.75
4277 -1
J1778 3	#cons1[1779]
1777 -2500.25
1778 2499.75
4278 -1
J1779 3	#cons1[1780]
1778 -2500.25
1779 2499.75
4279 -1
J1780 3	#cons1[1781]
1779 -2500.25
1780 2499.75
4280 -1
J1781 3	#cons1[1782]
1780 -2500.25
1781 2499.75
4281 -1
J1782 3	#cons1[1783]
1781 -2500.25
1782 2499.75
4282 -1
J1783 3	#cons1[1784]
1782 -2500.25
1783 2499.75
4283 -1
J1784 3	#cons1[1785]
1783 -2500.25
1784 2499.75
4284 -1
J1785 3	#cons1[1786]
1784 -2500.25
1785 2499.75
4285 -1
J1786 3	#cons1[1787]
1785 -2500.25
1786 2499.75
4286 -1
J1787 3	#cons1[1788]
1786 -2500.25
1787 2499.75
4287 -1
J1788 3	#cons1[1789]
1787 -2500.25
1788 2499.75
4288 -1
J1789 3	#cons1[1790]
1788 -2500.25
1789 2499.75
4289 -1
J1790 3	#cons1[1791]
1789 -2500.25
1790 2499.75
4290 -1
J1791 3	#cons1[1792]
1790 -2500.25
1791 2499.75
4291 -1
J1792 3	#cons1[1793]
1791 -2500.25
1792 2499.75
4292 -1
J1793 3	#cons1[1794]
1792 -2500.25
1793 2499.75
4293 -1
J1794 3	#cons1[1795]
1793 -2500.25
1794 2499.75
4294 -1
J1795 3	#cons1[1796]
1794 -2500.25
1795 2499.75
4295 -1
J1796 3	#cons1[1797]
1795 -2500.25
1796 2499.75
4296 -1
J1797 3	#cons1[1798]
1796 -2500.25
1797 2499.75
4297 -1
J1798 3	#cons1[1799]
1797 -2500.25
1798 2499.75
4298 -1
J1799 3	#cons1[1800]
1798 -2500.25
1799 2499.75
4299 -1
J1800 3	#cons1[1801]
1799 -2500.25
1800 2499.75
4300 -1
J1801 3	#cons1[1802]
1800 -2500.25
1801 2499.75
4301 -1
J1802 3	#cons1[1803]
1801 -2500.25
1802 2499.75
4302 -1
J1803 3	#cons1[1804]
1802 -2500.25
1803 2499.75
4303 -1
J1804 3	#cons1[1805]
1803 -2500.25
1804 2499.75
4304 -1
J1805 3	#cons1[1806]
1804 -2500.25
1805 2499.75
4305 -1
J1806 3	#cons1[1807]
1805 -2500.25
1806 2499.75
4306 -1
J1807 3	#cons1[1808]
1806 -2500.25
1807 2499.75
4307 -1
J1808 3	#cons1[1809]
1807 -2500.25
1808 2499.75
4308 -1
J1809 3	#cons1[1810]
1808 -2500.25
1809 2499.75
4309 -1
J1810 3	#cons1[1811]
1809 -2500.25
1810 2499.75
4310 -1
J1811 3	#cons1[1812]
1810 -2500.25
1811 2499.75
4311 -1
J1812 3	#cons1[1813]
1811 -2500.25
1812 2499.75
4312 -1
J1813 3	#cons1[1814]
1812 -2500.25
1813 2499.75
4313 -1
J1814 3	#cons1[1815]
1813 -2500.25
1814 2499.75
4314 -1
J1815 3	#cons1[1816]
1814 -2500.25
1815 2499.75
4315 -1
J1816 3	#cons1[1817]
1815 -2500.25
1816 2499.75
4316 -1
J1817 3	#cons1[1818]
1816 -2500.25
1817 2499.75
4317 -1
J1818 3	#cons1[1819]
1817 -2500.25
1818 2499.75
4318 -1
J1819 3	#cons1[1820]
1818 -2500.25
1819 2499.75
4319 -1
J1820 3	#cons1[1821]
1819 -2500.25
1820 2499.75
4320 -1
J1821 3	#cons1[1822]
1820 -2500.25
1821 2499.75
4321 -1
J1822 3	#cons1[1823]
1821 -2500.25
1822 2499.75
4322 -1
J1823 3	#cons1[1824]
1822 -2500.25
1823 2499.75
4323 -1
J1824 3	#cons1[1825]
1823 -2500.25
1824 2499.75
4324 -1
J1825 3	#cons1[1826]
1824 -2500.25
1825 2499.75
4325 -1
J1826 3	#cons1[1827]
1825 -2500.25
1826 2499.75
4326 -1
J1827 3	#cons1[1828]
1826 -2500.25
1827 2499.75
4327 -1
J1828 3	#cons1[1829]
1827 -2500.25
1828 2499.75
4328 -1
J1829 3	#cons1[1830]
1828 -2500.25
1829 2499.75
4329 -1
J1830 3	#cons1[1831]
1829 -2500.25
1830 2499.75
4330 -1
J1831 3	#cons1[1832]
1830 -2500.25
1831 2499.75
4331 -1
J1832 3	#cons1[1833]
1831 -2500.25
1832 2499.75
4332 -1
J1833 3	#cons1[1834]
1832 -2500.25
1833 2499.75
4333 -1
J1834 3	#cons1[1835]
1833 -2500.25
1834 2499.75
4334 -1
J1835 3	#cons1[1836]
1834 -2500.25
1835 2499.75
4335 -1
J1836 3	#cons1[1837]
1835 -2500.25
1836 2499.75
4336 -1
J1837 3	#cons1[1838]
1836 -2500.25
1837 2499.75
4337 -1
J1838 3	#cons1[1839]
1837 -2500.25
1838 2499.75
4338 -1
J1839 3	#cons1[1840]
1838 -2500.25
1839 2499.75
4339 -1
J1840 3	#cons1[1841]
1839 -2500.25
1840 2499.75
4340 -1
J1841 3	#cons1[1842]
1840 -2500.25
1841 2499.75
4341 -1
J1842 3	#cons1[1843]
1841 -2500.25
1842 2499.75
4342 -1
J1843 3	#cons1[1844]
1842 -2500.25
1843 2499.75
4343 -1
J1844 3	#cons1[1845]
1843 -2500.25
1844 2499.75
4344 -1
J1845 3	#cons1[1846]
1844 -2500.25
1845 2499.75
4345 -1
J1846 3	#cons1[1847]
1845 -2500.25
1846 2499.75
4346 -1
J1847 3	#cons1[1848]
1846 -2500.25
1847 2499.75
4347 -1
J1848 3	#cons1[1849]
1847 -2500.25
1848 2499.75
4348 -1
J1849 3	#cons1[1850]
1848 -2500.25
1849 2499.75
4349 -1
J1850 3	#cons1[1851]
1849 -2500.25
1850 2499.75
4350 -1
J1851 3	#cons1[1852]
1850 -2500.25
1851 2499.75
4351 -1
J1852 3	#cons1[1853]
1851 -2500.25
1852 2499.75
4352 -1
J1853 3	#cons1[1854]
1852 -2500.25
1853 2499.75
4353 -1
J1854 3	#cons1[1855]
1853 -2500.25
1854 2499.75
4354 -1
J1855 3	#cons1[1856]
1854 -2500.25
1855 2499.75
4355 -1
J1856 3	#cons1[1857]
1855 -2500.25
1856 2499.75
4356 -1
J1857 3	#cons1[1858]
1856 -2500.25
1857 2499.75
4357 -1
J1858 3	#cons1[1859]
1857 -2500.25
1858 2499.75
4358 -1
J1859 3	#cons1[1860]
1858 -2500.25
1859 2499.75
4359 -1
J1860 3	#cons1[1861]
1859 -2500.25
1860 2499.75
4360 -1
J1861 3	#cons1[1862]
1860 -2500.25
1861 2499.75
4361 -1
J1862 3	#cons1[1863]
1861 -2500.25
1862 2499.75
4362 -1
J1863 3	#cons1[1864]
1862 -2500.25
1863 2499.75
4363 -1
J1864 3	#cons1[1865]
1863 -2500.25
1864 2499.75
4364 -1
J1865 3	#cons1[1866]
1864 -2500.25
1865 2499.75
4365 -1
J1866 3	#cons1[1867]
1865 -2500.25
1866 2499.75
4366 -1
J1867 3	#cons1[1868]
1866 -2500.25
1867 2499.75
4367 -1
J1868 3	#cons1[1869]
1867 -2500.25
1868 2499.75
4368 -1
J1869 3	#cons1[1870]
1868 -2500.25
1869 2499.75
4369 -1
J1870 3	#cons1[1871]
1869 -2500.25
1870 2499.75
4370 -1
J1871 3	#cons1[1872]
1870 -2500.25
1871 2499.75
4371 -1
J1872 3	#cons1[1873]
1871 -2500.25
1872 2499.75
4372 -1
J1873 3	#cons1[1874]
1872 -2500.25
1873 2499.75
4373 -1
J1874 3	#cons1[1875]
1873 -2500.25
1874 2499.75
4374 -1
J1875 3	#cons1[1876]
1874 -2500.25
1875 2499.75
4375 -1
J1876 3	#cons1[1877]
1875 -2500.25
1876 2499.75
4376 -1
J1877 3	#cons1[1878]
1876 -2500.25
1877 2499.75
4377 -1
J1878 3	#cons1[1879]
1877 -2500.25
1878 2499.75
4378 -1
J1879 3	#cons1[1880]
1878 -2500.25
1879 2499.75
4379 -1
J1880 3	#cons1[1881]
1879 -2500.25
1880 2499.75
4380 -1
J1881 3	#cons1[1882]
1880 -2500.25
1881 2499.75
4381 -1
J1882 3	#cons1[1883]
1881 -2500.25
1882 2499.75
4382 -1
J1883 3	#cons1[1884]
1882 -2500.25
1883 2499.75
4383 -1
J1884 3	#cons1[1885]
1883 -2500.25
1884 2499.75
4384 -1
J1885 3	#cons1[1886]
1884 -2500.25
1885 2499.75
4385 -1
J1886 3	#cons1[1887]
1885 -2500.25
1886 2499.75
4386 -1
J1887 3	#cons1[1888]
1886 -2500.25
1887 2499.75
4387 -1
J1888 3	#cons1[1889]
1887 -2500.25
1888 2499.75
4388 -1
J1889 3	#cons1[1890]
1888 -2500.25
1889 2499.75
4389 -1
J1890 3	#cons1[1891]
1889 -2500.25
1890 2499.75
4390 -1
J1891 3	#cons1[1892]
1890 -2500.25
1891 2499.75
4391 -1
J1892 3	#cons1[1893]
1891 -2500.25
1892 2499.75
4392 -1
J1893 3	#cons1[1894]
1892 -2500.25
1893 2499.75
4393 -1
J1894 3	#cons1[1895]
1893 -2500.25
1894 2499.75
4394 -1
J1895 3	#cons1[1896]
1894 -2500.25
1895 2499.75
4395 -1
J1896 3	#cons1[1897]
1895 -2500.25
1896 2499.75
4396 -1
J1897 3	#cons1[1898]
1896 -2500.25
1897 2499.75
4397 -1
J1898 3	#cons1[1899]
1897 -2500.25
1898 2499.75
4398 -1
J1899 3	#cons1[1900]
1898 -2500.25
1899 2499.75
4399 -1
J1900 3	#cons1[1901]
1899 -2500.25
1900 2499.75
4400 -1
J1901 3	#cons1[1902]
1900 -2500.25
1901 2499.75
4401 -1
J1902 3	#cons1[1903]
1901 -2500.25
1902 2499.75
4402 -1
J1903 3	#cons1[1904]
1902 -2500.25
1903 2499.75
4403 -1
J1904 3	#cons1[1905]
1903 -2500.25
1904 2499.75
4404 -1
J1905 3	#cons1[1906]
1904 -2500.25
1905 2499.75
4405 -1
J1906 3	#cons1[1907]
1905 -2500.25
1906 2499.75
4406 -1
J1907 3	#cons1[1908]
1906 -2500.25
1907 2499.75
4407 -1
J1908 3	#cons1[1909]
1907 -2500.25
1908 2499.75
4408 -1
J1909 3	#cons1[1910]
1908 -2500.25
1909 2499.75
4409 -1
J1910 3	#cons1[1911]
1909 -2500.25
1910 2499.75
4410 -1
J1911 3	#cons1[1912]
1910 -2500.25
1911 2499.75
4411 -1
J1912 3	#cons1[1913]
1911 -2500.25
1912 2499.75
4412 -1
J1913 3	#cons1[1914]
1912 -2500.25
1913 2499.75
4413 -1
J1914 3	#cons1[1915]
1913 -2500.25
1914 2499.75
4414 -1
J1915 3	#cons1[1916]
1914 -2500.25
1915 2499.75
4415 -1
J1916 3	#cons1[1917]
1915 -2500.25
1916 2499.75
4416 -1
J1917 3	#cons1[1918]
1916 -2500.25
1917 2499.75
4417 -1
J1918 3	#cons1[1919]
1917 -2500.25
1918 2499.75
4418 -1
J1919 3	#cons1[1920]
1918 -2500.25
1919 2499.75
4419 -1
J1920 3	#cons1[1921]
1919 -2500.25
1920 2499.75
4420 -1
J1921 3	#cons1[1922]
1920 -2500.25
1921 2499.75
4421 -1
J1922 3	#cons1[1923]
1921 -2500.25
1922 2499.75
4422 -1
J1923 3	#cons1[1924]
1922 -2500.25
1923 2499.75
4423 -1
J1924 3	#cons1[1925]
1923 -2500.25
1924 2499.75
4424 -1
J1925 3	#cons1[1926]
1924 -2500.25
1925 2499.75
4425 -1
J1926 3	#cons1[1927]
1925 -2500.25
1926 2499.75
4426 -1
J1927 3	#cons1[1928]
1926 -2500.25
1927 2499.75
4427 -1
J1928 3	#cons1[1929]
1927 -2500.25
1928 2499.75
4428 -1
J1929 3	#cons1[1930]
1928 -2500.25
1929 2499.75
4429 -1
J1930 3	#cons1[1931]
1929 -2500.25
1930 2499.75
4430 -1
J1931 3	#cons1[1932]
1930 -2500.25
1931 2499.75
4431 -1
J1932 3	#cons1[1933]
1931 -2500.25
1932 2499.75
4432 -1
J1933 3	#cons1[1934]
1932 -2500.25
1933 2499.75
4433 -1
J1934 3	#cons1[1935]
1933 -2500.25
1934 2499.75
4434 -1
J1935 3	#cons1[1936]
1934 -2500.25
1935 2499.75
4435 -1
J1936 3	#cons1[1937]
1935 -2500.25
1936 2499.75
4436 -1
J1937 3	#cons1[1938]
1936 -2500.25
1937 2499.75
4437 -1
J1938 3	#cons1[1939]
1937 -2500.25
1938 2499.75
4438 -1
J1939 3	#cons1[1940]
1938 -2500.25
1939 2499.75
4439 -1
J1940 3	#cons1[1941]
1939 -2500.25
1940 2499.75
4440 -1
J1941 3	#cons1[1942]
1940 -2500.25
1941 2499.75
4441 -1
J1942 3	#cons1[1943]
1941 -2500.25
1942 2499.75
4442 -1
J1943 3	#cons1[1944]
1942 -2500.25
1943 2499.75
4443 -1
J1944 3	#cons1[1945]
1943 -2500.25
1944 2499.75
4444 -1
J1945 3	#cons1[1946]
1944 -2500.25
1945 2499.75
4445 -1
J1946 3	#cons1[1947]
1945 -2500.25
1946 2499.75
4446 -1
J1947 3	#cons1[1948]
1946 -2500.25
1947 2499.75
4447 -1
J1948 3	#cons1[1949]
1947 -2500.25
1948 2499.75
4448 -1
J1949 3	#cons1[1950]
1948 -2500.25
1949 2499.75
4449 -1
J1950 3	#cons1[1951]
1949 -2500.25
1950 2499.75
4450 -1
J1951 3	#cons1[1952]
1950 -2500.25
1951 2499.75
4451 -1
J1952 3	#cons1[1953]
1951 -2500.25
1952 2499.75
4452 -1
J1953 3	#cons1[1954]
1952 -2500.25
1953 2499.75
4453 -1
J1954 3	#cons1[1955]
1953 -2500.25
1954 2499.75
4454 -1
J1955 3	#cons1[1956]
1954 -2500.25
1955 2499.75
4455 -1
J1956 3	#cons1[1957]
1955 -2500.25
1956 2499.75
4456 -1
J1957 3	#cons1[1958]
1956 -2500.25
1957 2499.75
4457 -1
J1958 3	#cons1[1959]
1957 -2500.25
1958 2499.75
4458 -1
J1959 3	#cons1[1960]
1958 -2500.25
1959 2499.75
4459 -1
J1960 3	#cons1[1961]
1959 -2500.25
1960 2499.75
4460 -1
J1961 3	#cons1[1962]
1960 -2500.25
1961 2499.75
4461 -1
J1962 3	#cons1[1963]
1961 -2500.25
1962 2499.75
4462 -1
J1963 3	#cons1[1964]
1962 -2500.25
1963 2499.75
4463 -1
J1964 3	#cons1[1965]
1963 -2500.25
1964 2499.75
4464 -1
J1965 3	#cons1[1966]
1964 -2500.25
1965 2499.75
4465 -1
J1966 3	#cons1[1967]
1965 -2500.25
1966 2499.75
4466 -1
J1967 3	#cons1[1968]
1966 -2500.25
1967 2499.75
4467 -1
J1968 3	#cons1[1969]
1967 -2500.25
1968 2499.75
4468 -1
J1969 3	#cons1[1970]
1968 -2500.25
1969 2499.75
4469 -1
J1970 3	#cons1[1971]
1969 -2500.25
1970 2499.75
4470 -1
J1971 3	#cons1[1972]
1970 -2500.25
1971 2499.75
4471 -1
J1972 3	#cons1[1973]
1971 -2500.25
1972 2499.75
4472 -1
J1973 3	#cons1[1974]
1972 -2500.25
1973 2499.75
4473 -1
J1974 3	#cons1[1975]
1973 -2500.25
1974 2499.75
4474 -1
J1975 3	#cons1[1976]
1974 -2500.25
1975 2499.75
4475 -1
J1976 3	#cons1[1977]
1975 -2500.25
1976 2499.75
4476 -1
J1977 3	#cons1[1978]
1976 -2500.25
1977 2499.75
4477 -1
J1978 3	#cons1[1979]
1977 -2500.25
1978 2499.75
4478 -1
J1979 3	#cons1[1980]
1978 -2500.25
1979 2499.75
4479 -1
J1980 3	#cons1[1981]
1979 -2500.25
1980 2499.75
4480 -1
J1981 3	#cons1[1982]
1980 -2500.25
1981 2499.75
4481 -1
J1982 3	#cons1[1983]
1981 -2500.25
1982 2499.75
4482 -1
J1983 3	#cons1[1984]
1982 -2500.25
1983 2499.75
4483 -1
J1984 3	#cons1[1985]
1983 -2500.25
1984 2499.75
4484 -1
J1985 3	#cons1[1986]
1984 -2500.25
1985 2499.75
4485 -1
J1986 3	#cons1[1987]
1985 -2500.25
1986 2499.75
4486 -1
J1987 3	#cons1[1988]
1986 -2500.25
1987 2499.75
4487 -1
J1988 3	#cons1[1989]
1987 -2500.25
1988 2499.75
4488 -1
J1989 3	#cons1[1990]
1988 -2500.25
1989 2499.75
4489 -1
J1990 3	#cons1[1991]
1989 -2500.25
1990 2499.75
4490 -1
J1991 3	#cons1[1992]
1990 -2500.25
1991 2499.75
4491 -1
J1992 3	#cons1[1993]
1991 -2500.25
1992 2499.75
4492 -1
J1993 3	#cons1[1994]
1992 -2500.25
1993 2499.75
4493 -1
J1994 3	#cons1[1995]
1993 -2500.25
1994 2499.75
4494 -1
J1995 3	#cons1[1996]
1994 -2500.25
1995 2499.75
4495 -1
J1996 3	#cons1[1997]
1995 -2500.25
1996 2499.75
4496 -1
J1997 3	#cons1[1998]
1996 -2500.25
1997 2499.75
4497 -1
J1998 3	#cons1[1999]
1997 -2500.25
1998 2499.75
4498 -1
J1999 3	#cons1[2000]
1998 -2500.25
1999 2499.75
4499 -1
J2000 3	#cons1[2001]
1999 -2500.25
2000 2499.75
4500 -1
J2001 3	#cons1[2002]
2000 -2500.25
2001 2499.75
4501 -1
J2002 3	#cons1[2003]
2001 -2500.25
2002 2499.75
4502 -1
J2003 3	#cons1[2004]
2002 -2500.25
2003 2499.75
4503 -1
J2004 3	#cons1[2005]
2003 -2500.25
2004 2499.75
4504 -1
J2005 3	#cons1[2006]
2004 -2500.25
2005 2499.75
4505 -1
J2006 3	#cons1[2007]
2005 -2500.25
2006 2499.75
4506 -1
J2007 3	#cons1[2008]
2006 -2500.25
2007 2499.75
4507 -1
J2008 3	#cons1[2009]
2007 -2500.25
2008 2499.75
4508 -1
J2009 3	#cons1[2010]
2008 -2500.25
2009 2499.75
4509 -1
J2010 3	#cons1[2011]
2009 -2500.25
2010 2499.75
4510 -1
J2011 3	#cons1[2012]
2010 -2500.25
2011 2499.75
4511 -1
J2012 3	#cons1[2013]
2011 -2500.25
2012 2499.75
4512 -1
J2013 3	#cons1[2014]
2012 -2500.25
2013 2499.75
4513 -1
J2014 3	#cons1[2015]
2013 -2500.25
2014 2499.75
4514 -1
J2015 3	#cons1[2016]
2014 -2500.25
2015 2499.75
4515 -1
J2016 3	#cons1[2017]
2015 -2500.25
2016 2499.75
4516 -1
J2017 3	#cons1[2018]
2016 -2500.25
2017 2499.75
4517 -1
J2018 3	#cons1[2019]
2017 -2500.25
2018 2499.75
4518 -1
J2019 3	#cons1[2020]
2018 -2500.25
2019 2499.75
4519 -1
J2020 3	#cons1[2021]
2019 -2500.25
2020 2499.75
4520 -1
J2021 3	#cons1[2022]
2020 -2500.25
2021 2499.75
4521 -1
J2022 3	#cons1[2023]
2021 -2500.25
2022 2499.75
4522 -1
J2023 3	#cons1[2024]
2022 -2500.25
2023 2499.75
4523 -1
J2024 3	#cons1[2025]
2023 -2500.25
2024 2499.75
4524 -1
J2025 3	#cons1[2026]
2024 -2500.25
2025 2499.75
4525 -1
J2026 3	#cons1[2027]
2025 -2500.25
2026 2499.75
4526 -1
J2027 3	#cons1[2028]
2026 -2500.25
2027 2499.75
4527 -1
J2028 3	#cons1[2029]
2027 -2500.25
2028 2499.75
4528 -1
J2029 3	#cons1[2030]
2028 -2500.25
2029 2499.75
4529 -1
J2030 3	#cons1[2031]
2029 -2500.25
2030 2499.75
4530 -1
J2031 3	#cons1[2032]
2030 -2500.25
2031 2499.75
4531 -1
J2032 3	#cons1[2033]
2031 -2500.25
2032 2499.75
4532 -1
J2033 3	#cons1[2034]
2032 -2500.25
2033 2499.75
4533 -1
J2034 3	#cons1[2035]
2033 -2500.25
2034 2499.75
4534 -1
J2035 3	#cons1[2036]
2034 -2500.25
2035 2499.75
4535 -1
J2036 3	#cons1[2037]
2035 -2500.25
2036 2499.75
4536 -1
J2037 3	#cons1[2038]
2036 -2500.25
2037 2499.75
4537 -1
J2038 3	#cons1[2039]
2037 -2500.25
2038 2499.75
4538 -1
J2039 3	#cons1[2040]
2038 -2500.25
2039 2499.75
4539 -1
J2040 3	#cons1[2041]
2039 -2500.25
2040 2499.75
4540 -1
J2041 3	#cons1[2042]
2040 -2500.25
2041 2499.75
4541 -1
J2042 3	#cons1[2043]
2041 -2500.25
2042 2499.75
4542 -1
J2043 3	#cons1[2044]
2042 -2500.25
2043 2499.75
4543 -1
J2044 3	#cons1[2045]
2043 -2500.25
2044 2499.75
4544 -1
J2045 3	#cons1[2046]
2044 -2500.25
2045 2499.75
4545 -1
J2046 3	#cons1[2047]
2045 -2500.25
2046 2499.75
4546 -1
J2047 3	#cons1[2048]
2046 -2500.25
2047 2499.75
4547 -1
J2048 3	#cons1[2049]
2047 -2500.25
2048 2499.75
4548 -1
J2049 3	#cons1[2050]
2048 -2500.25
2049 2499.75
4549 -1
J2050 3	#cons1[2051]
2049 -2500.25
2050 2499.75
4550 -1
J2051 3	#cons1[2052]
2050 -2500.25
2051 2499.75
4551 -1
J2052 3	#cons1[2053]
2051 -2500.25
2052 2499.75
4552 -1
J2053 3	#cons1[2054]
2052 -2500.25
2053 2499.75
4553 -1
J2054 3	#cons1[2055]
2053 -2500.25
2054 2499.75
4554 -1
J2055 3	#cons1[2056]
2054 -2500.25
2055 2499.75
4555 -1
J2056 3	#cons1[2057]
2055 -2500.25
2056 2499.75
4556 -1
J2057 3	#cons1[2058]
2056 -2500.25
2057 2499.75
4557 -1
J2058 3	#cons1[2059]
2057 -2500.25
2058 2499.75
4558 -1
J2059 3	#cons1[2060]
2058 -2500.25
2059 2499.75
4559 -1
J2060 3	#cons1[2061]
2059 -2500.25
2060 2499.75
4560 -1
J2061 3	#cons1[2062]
2060 -2500.25
2061 2499.75
4561 -1
J2062 3	#cons1[2063]
2061 -2500.25
2062 2499.75
4562 -1
J2063 3	#cons1[2064]
2062 -2500.25
2063 2499.75
4563 -1
J2064 3	#cons1[2065]
2063 -2500.25
2064 2499.75
4564 -1
J2065 3	#cons1[2066]
2064 -2500.25
2065 2499.75
4565 -1
J2066 3	#cons1[2067]
2065 -2500.25
2066 2499.75
4566 -1
J2067 3	#cons1[2068]
2066 -2500.25
2067 2499.75
4567 -1
J2068 3	#cons1[2069]
2067 -2500.25
2068 2499.75
4568 -1
J2069 3	#cons1[2070]
2068 -2500.25
2069 2499.75
4569 -1
J2070 3	#cons1[2071]
2069 -2500.25
2070 2499.75
4570 -1
J2071 3	#cons1[2072]
2070 -2500.25
2071 2499.75
4571 -1
J2072 3	#cons1[2073]
2071 -2500.25
2072 2499.75
4572 -1
J2073 3	#cons1[2074]
2072 -2500.25
2073 2499.75
4573 -1
J2074 3	#cons1[2075]
2073 -2500.25
2074 2499.75
4574 -1
J2075 3	#cons1[2076]
2074 -2500.25
2075 2499.75
4575 -1
J2076 3	#cons1[2077]
2075 -2500.25
2076 2499.75
4576 -1
J2077 3	#cons1[2078]
2076 -2500.25
2077 2499.75
4577 -1
J2078 3	#cons1[2079]
2077 -2500.25
2078 2499.75
4578 -1
J2079 3	#cons1[2080]
2078 -2500.25
2079 2499.75
4579 -1
J2080 3	#cons1[2081]
2079 -2500.25
2080 2499.75
4580 -1
J2081 3	#cons1[2082]
2080 -2500.25
2081 2499.75
4581 -1
J2082 3	#cons1[2083]
2081 -2500.25
2082 2499.75
4582 -1
J2083 3	#cons1[2084]
2082 -2500.25
2083 2499.75
4583 -1
J2084 3	#cons1[2085]
2083 -2500.25
2084 2499.75
4584 -1
J2085 3	#cons1[2086]
2084 -2500.25
2085 2499.75
4585 -1
J2086 3	#cons1[2087]
2085 -2500.25
2086 2499.75
4586 -1
J2087 3	#cons1[2088]
2086 -2500.25
2087 2499.75
4587 -1
J2088 3	#cons1[2089]
2087 -2500.25
2088 2499.75
4588 -1
J2089 3	#cons1[2090]
2088 -2500.25
2089 2499.75
4589 -1
J2090 3	#cons1[2091]
2089 -2500.25
2090 2499.75
4590 -1
J2091 3	#cons1[2092]
2090 -2500.25
2091 2499.75
4591 -1
J2092 3	#cons1[2093]
2091 -2500.25
2092 2499.75
4592 -1
J2093 3	#cons1[2094]
2092 -2500.25
2093 2499.75
4593 -1
J2094 3	#cons1[2095]
2093 -2500.25
2094 2499.75
4594 -1
J2095 3	#cons1[2096]
2094 -2500.25
2095 2499.75
4595 -1
J2096 3	#cons1[2097]
2095 -2500.25
2096 2499.75
4596 -1
J2097 3	#cons1[2098]
2096 -2500.25
2097 2499.75
4597 -1
J2098 3	#cons1[2099]
2097 -2500.25
2098 2499.75
4598 -1
J2099 3	#cons1[2100]
2098 -2500.25
2099 2499.75
4599 -1
J2100 3	#cons1[2101]
2099 -2500.25
2100 2499.75
4600 -1
J2101 3	#cons1[2102]
2100 -2500.25
2101 2499.75
4601 -1
J2102 3	#cons1[2103]
2101 -2500.25
2102 2499.75
4602 -1
J2103 3	#cons1[2104]
2102 -2500.25
2103 2499.75
4603 -1
J2104 3	#cons1[2105]
2103 -2500.25
2104 2499.75
4604 -1
J2105 3	#cons1[2106]
2104 -2500.25
2105 2499.75
4605 -1
J2106 3	#cons1[2107]
2105 -2500.25
2106 2499.75
4606 -1
J2107 3	#cons1[2108]
2106 -2500.25
2107 2499.75
4607 -1
J2108 3	#cons1[2109]
2107 -2500.25
2108 2499.75
4608 -1
J2109 3	#cons1[2110]
2108 -2500.25
2109 2499.75
4609 -1
J2110 3	#cons1[2111]
2109 -2500.25
2110 2499.75
4610 -1
J2111 3	#cons1[2112]
2110 -2500.25
2111 2499.75
4611 -1
J2112 3	#cons1[2113]
2111 -2500.25
2112 2499.75
4612 -1
J2113 3	#cons1[2114]
2112 -2500.25
2113 2499.75
4613 -1
J2114 3	#cons1[2115]
2113 -2500.25
2114 2499.75
4614 -1
J2115 3	#cons1[2116]
2114 -2500.25
2115 2499.75
4615 -1
J2116 3	#cons1[2117]
2115 -2500.25
2116 2499.75
4616 -1
J2117 3	#cons1[2118]
2116 -2500.25
2117 2499.75
4617 -1
J2118 3	#cons1[2119]
2117 -2500.25
2118 2499.75
4618 -1
J2119 3	#cons1[2120]
2118 -2500.25
2119 2499.75
4619 -1
J2120 3	#cons1[2121]
2119 -2500.25
2120 2499.75
4620 -1
J2121 3	#cons1[2122]
2120 -2500.25
2121 2499.75
4621 -1
J2122 3	#cons1[2123]
2121 -2500.25
2122 2499.75
4622 -1
J2123 3	#cons1[2124]
2122 -2500.25
2123 2499.75
4623 -1
J2124 3	#cons1[2125]
2123 -2500.25
2124 2499.75
4624 -1
J2125 3	#cons1[2126]
2124 -2500.25
2125 2499.75
4625 -1
J2126 3	#cons1[2127]
2125 -2500.25
2126 2499.75
4626 -1
J2127 3	#cons1[2128]
2126 -2500.25
2127 2499.75
4627 -1
J2128 3	#cons1[2129]
2127 -2500.25
2128 2499.75
4628 -1
J2129 3	#cons1[2130]
2128 -2500.25
2129 2499.75
4629 -1
J2130 3	#cons1[2131]
2129 -2500.25
2130 2499.75
4630 -1
J2131 3	#cons1[2132]
2130 -2500.25
2131 2499.75
4631 -1
J2132 3	#cons1[2133]
2131 -2500.25
2132 2499.75
4632 -1
J2133 3	#cons1[2134]
2132 -2500.25
2133 2499.75
4633 -1
J2134 3	#cons1[2135]
2133 -2500.25
2134 2499.75
4634 -1
J2135 3	#cons1[2136]
2134 -2500.25
2135 2499.75
4635 -1
J2136 3	#cons1[2137]
2135 -2500.25
2136 2499.75
4636 -1
J2137 3	#cons1[2138]
2136 -2500.25
2137 2499.75
4637 -1
J2138 3	#cons1[2139]
2137 -2500.25
2138 2499.75
4638 -1
J2139 3	#cons1[2140]
2138 -2500.25
2139 2499.75
4639 -1
J2140 3	#cons1[2141]
2139 -2500.25
2140 2499.75
4640 -1
J2141 3	#cons1[2142]
2140 -2500.25
2141 2499.75
4641 -1
J2142 3	#cons1[2143]
2141 -2500.25
2142 2499.75
4642 -1
J2143 3	#cons1[2144]
2142 -2500.25
2143 2499.75
4643 -1
J2144 3	#cons1[2145]
2143 -2500.25
2144 2499.75
4644 -1
J2145 3	#cons1[2146]
2144 -2500.25
2145 2499.75
4645 -1
J2146 3	#cons1[2147]
2145 -2500.25
2146 2499.75
4646 -1
J2147 3	#cons1[2148]
2146 -2500.25
2147 2499.75
4647 -1
J2148 3	#cons1[2149]
2147 -2500.25
2148 2499.75
4648 -1
J2149 3	#cons1[2150]
2148 -2500.25
2149 2499.75
4649 -1
J2150 3	#cons1[2151]
2149 -2500.25
2150 2499.75
4650 -1
J2151 3	#cons1[2152]
2150 -2500.25
2151 2499.75
4651 -1
J2152 3	#cons1[2153]
2151 -2500.25
2152 2499.75
4652 -1
J2153 3	#cons1[2154]
2152 -2500.25
2153 2499.75
4653 -1
J2154 3	#cons1[2155]
2153 -2500.25
2154 2499.75
4654 -1
J2155 3	#cons1[2156]
2154 -2500.25
2155 2499.75
4655 -1
J2156 3	#cons1[2157]
2155 -2500.25
2156 2499.75
4656 -1
J2157 3	#cons1[2158]
2156 -2500.25
2157 2499.75
4657 -1
J2158 3	#cons1[2159]
2157 -2500.25
2158 2499.75
4658 -1
J2159 3	#cons1[2160]
2158 -2500.25
2159 2499.75
4659 -1
J2160 3	#cons1[2161]
2159 -2500.25
2160 2499.75
4660 -1
J2161 3	#cons1[2162]
2160 -2500.25
2161 2499.75
4661 -1
J2162 3	#cons1[2163]
2161 -2500.25
2162 2499.75
4662 -1
J2163 3	#cons1[2164]
2162 -2500.25
2163 2499.75
4663 -1
J2164 3	#cons1[2165]
2163 -2500.25
2164 2499.75
4664 -1
J2165 3	#cons1[2166]
2164 -2500.25
2165 2499.75
4665 -1
J2166 3	#cons1[2167]
2165 -2500.25
2166 2499.75
4666 -1
J2167 3	#cons1[2168]
2166 -2500.25
2167 2499.75
4667 -1
J2168 3	#cons1[2169]
2167 -2500.25
2168 2499.75
4668 -1
J2169 3	#cons1[2170]
2168 -2500.25
2169 2499.75
4669 -1
J2170 3	#cons1[2171]
2169 -2500.25
2170 2499.75
4670 -1
J2171 3	#cons1[2172]
2170 -2500.25
2171 2499.75
4671 -1
J2172 3	#cons1[2173]
2171 -2500.25
2172 2499.75
4672 -1
J2173 3	#cons1[2174]
2172 -2500.25
2173 2499.75
4673 -1
J2174 3	#cons1[2175]
2173 -2500.25
2174 2499.75
4674 -1
J2175 3	#cons1[2176]
2174 -2500.25
2175 2499.75
4675 -1
J2176 3	#cons1[2177]
2175 -2500.25
2176 2499.75
4676 -1
J2177 3	#cons1[2178]
2176 -2500.25
2177 2499.75
4677 -1
J2178 3	#cons1[2179]
2177 -2500.25
2178 2499.75
4678 -1
J2179 3	#cons1[2180]
2178 -2500.25
2179 2499.75
4679 -1
J2180 3	#cons1[2181]
2179 -2500.25
2180 2499.75
4680 -1
J2181 3	#cons1[2182]
2180 -2500.25
2181 2499.75
4681 -1
J2182 3	#cons1[2183]
2181 -2500.25
2182 2499.75
4682 -1
J2183 3	#cons1[2184]
2182 -2500.25
2183 2499.75
4683 -1
J2184 3	#cons1[2185]
2183 -2500.25
2184 2499.75
4684 -1
J2185 3	#cons1[2186]
2184 -2500.25
2185 2499.75
4685 -1
J2186 3	#cons1[2187]
2185 -2500.25
2186 2499.75
4686 -1
J2187 3	#cons1[2188]
2186 -2500.25
2187 2499.75
4687 -1
J2188 3	#cons1[2189]
2187 -2500.25
2188 2499.75
4688 -1
J2189 3	#cons1[2190]
2188 -2500.25
2189 2499.75
4689 -1
J2190 3	#cons1[2191]
2189 -2500.25
2190 2499.75
4690 -1
J2191 3	#cons1[2192]
2190 -2500.25
2191 2499.75
4691 -1
J2192 3	#cons1[2193]
2191 -2500.25
2192 2499.75
4692 -1
J2193 3	#cons1[2194]
2192 -2500.25
2193 2499.75
4693 -1
J2194 3	#cons1[2195]
2193 -2500.25
2194 2499.75
4694 -1
J2195 3	#cons1[2196]
2194 -2500.25
2195 2499.75
4695 -1
J2196 3	#cons1[2197]
2195 -2500.25
2196 2499.75
4696 -1
J2197 3	#cons1[2198]
2196 -2500.25
2197 2499.75
4697 -1
J2198 3	#cons1[2199]
2197 -2500.25
2198 2499.75
4698 -1
J2199 3	#cons1[2200]
2198 -2500.25
2199 2499.75
4699 -1
J2200 3	#cons1[2201]
2199 -2500.25
2200 2499.75
4700 -1
J2201 3	#cons1[2202]
2200 -2500.25
2201 2499.75
4701 -1
J2202 3	#cons1[2203]
2201 -2500.25
2202 2499.75
4702 -1
J2203 3	#cons1[2204]
2202 -2500.25
2203 2499.75
4703 -1
J2204 3	#cons1[2205]
2203 -2500.25
2204 2499.75
4704 -1
J2205 3	#cons1[2206]
2204 -2500.25
2205 2499.75
4705 -1
J2206 3	#cons1[2207]
2205 -2500.25
2206 2499.75
4706 -1
J2207 3	#cons1[2208]
2206 -2500.25
2207 2499.75
4707 -1
J2208 3	#cons1[2209]
2207 -2500.25
2208 2499.75
4708 -1
J2209 3	#cons1[2210]
2208 -2500.25
2209 2499.75
4709 -1
J2210 3	#cons1[2211]
2209 -2500.25
2210 2499.75
4710 -1
J2211 3	#cons1[2212]
2210 -2500.25
2211 2499.75
4711 -1
J2212 3	#cons1[2213]
2211 -2500.25
2212 2499.75
4712 -1
J2213 3	#cons1[2214]
2212 -2500.25
2213 2499.75
4713 -1
J2214 3	#cons1[2215]
2213 -2500.25
2214 2499.75
4714 -1
J2215 3	#cons1[2216]
2214 -2500.25
2215 2499.75
4715 -1
J2216 3	#cons1[2217]
2215 -2500.25
2216 2499.75
4716 -1
J2217 3	#cons1[2218]
2216 -2500.25
2217 2499.75
4717 -1
J2218 3	#cons1[2219]
2217 -2500.25
2218 2499.75
4718 -1
J2219 3	#cons1[2220]
2218 -2500.25
2219 2499.75
4719 -1
J2220 3	#cons1[2221]
2219 -2500.25
2220 2499.75
4720 -1
J2221 3	#cons1[2222]
2220 -2500.25
2221 2499.75
4721 -1
J2222 3	#cons1[2223]
2221 -2500.25
2222 2499.75
4722 -1
J2223 3	#cons1[2224]
2222 -2500.25
2223 2499.75
4723 -1
J2224 3	#cons1[2225]
2223 -2500.25
2224 2499.75
4724 -1
J2225 3	#cons1[2226]
2224 -2500.25
2225 2499.75
4725 -1
J2226 3	#cons1[2227]
2225 -2500.25
2226 2499.75
4726 -1
J2227 3	#cons1[2228]
2226 -2500.25
2227 2499.75
4727 -1
J2228 3	#cons1[2229]
2227 -2500.25
2228 2499.75
4728 -1
J2229 3	#cons1[2230]
2228 -2500.25
2229 2499.75
4729 -1
J2230 3	#cons1[2231]
2229 -2500.25
2230 2499.75
4730 -1
J2231 3	#cons1[2232]
2230 -2500.25
2231 2499.75
4731 -1
J2232 3	#cons1[2233]
2231 -2500.25
2232 2499.75
4732 -1
J2233 3	#cons1[2234]
2232 -2500.25
2233 2499.75
4733 -1
J2234 3	#cons1[2235]
2233 -2500.25
2234 2499.75
4734 -1
J2235 3	#cons1[2236]
2234 -2500.25
2235 2499.75
4735 -1
J2236 3	#cons1[2237]
2235 -2500.25
2236 2499.75
4736 -1
J2237 3	#cons1[2238]
2236 -2500.25
2237 2499.75
4737 -1
J2238 3	#cons1[2239]
2237 -2500.25
2238 2499.75
4738 -1
J2239 3	#cons1[2240]
2238 -2500.25
2239 2499.75
4739 -1
J2240 3	#cons1[2241]
2239 -2500.25
2240 2499.75
4740 -1
J2241 3	#cons1[2242]
2240 -2500.25
2241 2499.75
4741 -1
J2242 3	#cons1[2243]
2241 -2500.25
2242 2499.75
4742 -1
J2243 3	#cons1[2244]
2242 -2500.25
2243 2499.75
4743 -1
J2244 3	#cons1[2245]
2243 -2500.25
2244 2499.75
4744 -1
J2245 3	#cons1[2246]
2244 -2500.25
2245 2499.75
4745 -1
J2246 3	#cons1[2247]
2245 -2500.25
2246 2499.75
4746 -1
J2247 3	#cons1[2248]
2246 -2500.25
2247 2499.75
4747 -1
J2248 3	#cons1[2249]
2247 -2500.25
2248 2499.75
4748 -1
J2249 3	#cons1[2250]
2248 -2500.25
2249 2499.75
4749 -1
J2250 3	#cons1[2251]
2249 -2500.25
2250 2499.75
4750 -1
J2251 3	#cons1[2252]
2250 -2500.25
2251 2499.75
4751 -1
J2252 3	#cons1[2253]
2251 -2500.25
2252 2499.75
4752 -1
J2253 3	#cons1[2254]
2252 -2500.25
2253 2499.75
4753 -1
J2254 3	#cons1[2255]
2253 -2500.25
2254 2499.75
4754 -1
J2255 3	#cons1[2256]
2254 -2500.25
2255 2499.75
4755 -1
J2256 3	#cons1[2257]
2255 -2500.25
2256 2499.75
4756 -1
J2257 3	#cons1[2258]
2256 -2500.25
2257 2499.75
4757 -1
J2258 3	#cons1[2259]
2257 -2500.25
2258 2499.75
4758 -1
J2259 3	#cons1[2260]
2258 -2500.25
2259 2499.75
4759 -1
J2260 3	#cons1[2261]
2259 -2500.25
2260 2499.75
4760 -1
J2261 3	#cons1[2262]
2260 -2500.25
2261 2499.75
4761 -1
J2262 3	#cons1[2263]
2261 -2500.25
2262 2499.75
4762 -1
J2263 3	#cons1[2264]
2262 -2500.25
2263 2499.75
4763 -1
J2264 3	#cons1[2265]
2263 -2500.25
2264 2499.75
4764 -1
J2265 3	#cons1[2266]
2264 -2500.25
2265 2499.75
4765 -1
J2266 3	#cons1[2267]
2265 -2500.25
2266 2499.75
4766 -1
J2267 3	#cons1[2268]
2266 -2500.25
2267 2499.75
4767 -1
J2268 3	#cons1[2269]
2267 -2500.25
2268 2499.75
4768 -1
J2269 3	#cons1[2270]
2268 -2500.25
2269 2499.75
4769 -1
J2270 3	#cons1[2271]
2269 -2500.25
2270 2499.75
4770 -1
J2271 3	#cons1[2272]
2270 -2500.25
2271 2499.75
4771 -1
J2272 3	#cons1[2273]
2271 -2500.25
2272 2499.75
4772 -1
J2273 3	#cons1[2274]
2272 -2500.25
2273 2499.75
4773 -1
J2274 3	#cons1[2275]
2273 -2500.25
2274 2499.75
4774 -1
J2275 3	#cons1[2276]
2274 -2500.25
2275 2499.75
4775 -1
J2276 3	#cons1[2277]
2275 -2500.25
2276 2499.75
4776 -1
J2277 3	#cons1[2278]
2276 -2500.25
2277 2499.75
4777 -1
J2278 3	#cons1[2279]
2277 -2500.25
2278 2499.75
4778 -1
J2279 3	#cons1[2280]
2278 -2500.25
2279 2499.75
4779 -1
J2280 3	#cons1[2281]
2279 -2500.25
2280 2499.75
4780 -1
J2281 3	#cons1[2282]
2280 -2500.25
2281 2499.75
4781 -1
J2282 3	#cons1[2283]
2281 -2500.25
2282 2499.75
4782 -1
J2283 3	#cons1[2284]
2282 -2500.25
2283 2499.75
4783 -1
J2284 3	#cons1[2285]
2283 -2500.25
2284 2499.75
4784 -1
J2285 3	#cons1[2286]
2284 -2500.25
2285 2499.75
4785 -1
J2286 3	#cons1[2287]
2285 -2500.25
2286 2499.75
4786 -1
J2287 3	#cons1[2288]
2286 -2500.25
2287 2499.75
4787 -1
J2288 3	#cons1[2289]
2287 -2500.25
2288 2499.75
4788 -1
J2289 3	#cons1[2290]
2288 -2500.25
2289 2499.75
4789 -1
J2290 3	#cons1[2291]
2289 -2500.25
2290 2499.75
4790 -1
J2291 3	#cons1[2292]
2290 -2500.25
2291 2499.75
4791 -1
J2292 3	#cons1[2293]
2291 -2500.25
2292 2499.75
4792 -1
J2293 3	#cons1[2294]
2292 -2500.25
2293 2499.75
4793 -1
J2294 3	#cons1[2295]
2293 -2500.25
2294 2499.75
4794 -1
J2295 3	#cons1[2296]
2294 -2500.25
2295 2499.75
4795 -1
J2296 3	#cons1[2297]
2295 -2500.25
2296 2499.75
4796 -1
J2297 3	#cons1[2298]
2296 -2500.25
2297 2499.75
4797 -1
J2298 3	#cons1[2299]
2297 -2500.25
2298 2499.75
4798 -1
J2299 3	#cons1[2300]
2298 -2500.25
2299 2499.75
4799 -1
J2300 3	#cons1[2301]
2299 -2500.25
2300 2499.75
4800 -1
J2301 3	#cons1[2302]
2300 -2500.25
2301 2499.75
4801 -1
J2302 3	#cons1[2303]
2301 -2500.25
2302 2499.75
4802 -1
J2303 3	#cons1[2304]
2302 -2500.25
2303 2499.75
4803 -1
J2304 3	#cons1[2305]
2303 -2500.25
2304 2499.75
4804 -1
J2305 3	#cons1[2306]
2304 -2500.25
2305 2499.75
4805 -1
J2306 3	#cons1[2307]
2305 -2500.25
2306 2499.75
4806 -1
J2307 3	#cons1[2308]
2306 -2500.25
2307 2499.75
4807 -1
J2308 3	#cons1[2309]
2307 -2500.25
2308 2499.75
4808 -1
J2309 3	#cons1[2310]
2308 -2500.25
2309 2499.75
4809 -1
J2310 3	#cons1[2311]
2309 -2500.25
2310 2499.75
4810 -1
J2311 3	#cons1[2312]
2310 -2500.25
2311 2499.75
4811 -1
J2312 3	#cons1[2313]
2311 -2500.25
2312 2499.75
4812 -1
J2313 3	#cons1[2314]
2312 -2500.25
2313 2499.75
4813 -1
J2314 3	#cons1[2315]
2313 -2500.25
2314 2499.75
4814 -1
J2315 3	#cons1[2316]
2314 -2500.25
2315 2499.75
4815 -1
J2316 3	#cons1[2317]
2315 -2500.25
2316 2499.75
4816 -1
J2317 3	#cons1[2318]
2316 -2500.25
2317 2499.75
4817 -1
J2318 3	#cons1[2319]
2317 -2500.25
2318 2499.75
4818 -1
J2319 3	#cons1[2320]
2318 -2500.25
2319 2499.75
4819 -1
J2320 3	#cons1[2321]
2319 -2500.25
2320 2499.75
4820 -1
J2321 3	#cons1[2322]
2320 -2500.25
2321 2499.75
4821 -1
J2322 3	#cons1[2323]
2321 -2500.25
2322 2499.75
4822 -1
J2323 3	#cons1[2324]
2322 -2500.25
2323 2499.75
4823 -1
J2324 3	#cons1[2325]
2323 -2500.25
2324 2499.75
4824 -1
J2325 3	#cons1[2326]
2324 -2500.25
2325 2499.75
4825 -1
J2326 3	#cons1[2327]
2325 -2500.25
2326 2499.75
4826 -1
J2327 3	#cons1[2328]
2326 -2500.25
2327 2499.75
4827 -1
J2328 3	#cons1[2329]
2327 -2500.25
2328 2499.75
4828 -1
J2329 3	#cons1[2330]
2328 -2500.25
2329 2499.75
4829 -1
J2330 3	#cons1[2331]
2329 -2500.25
2330 2499.75
4830 -1
J2331 3	#cons1[2332]
2330 -2500.25
2331 2499.75
4831 -1
J2332 3	#cons1[2333]
2331 -2500.25
2332 2499.75
4832 -1
J2333 3	#cons1[2334]
2332 -2500.25
2333 2499.75
4833 -1
J2334 3	#cons1[2335]
2333 -2500.25
2334 2499.75
4834 -1
J2335 3	#cons1[2336]
2334 -2500.25
2335 2499.75
4835 -1
J2336 3	#cons1[2337]
2335 -2500.25
2336 2499.75
4836 -1
J2337 3	#cons1[2338]
2336 -2500.25
2337 2499.75
4837 -1
J2338 3	#cons1[2339]
2337 -2500.25
2338 2499.75
4838 -1
J2339 3	#cons1[2340]
2338 -2500.25
2339 2499.75
4839 -1
J2340 3	#cons1[2341]
2339 -2500.25
2340 2499.75
4840 -1
J2341 3	#cons1[2342]
2340 -2500.25
2341 2499.75
4841 -1
J2342 3	#cons1[2343]
2341 -2500.25
2342 2499.75
4842 -1
J2343 3	#cons1[2344]
2342 -2500.25
2343 2499.75
4843 -1
J2344 3	#cons1[2345]
2343 -2500.25
2344 2499.75
4844 -1
J2345 3	#cons1[2346]
2344 -2500.25
2345 2499.75
4845 -1
J2346 3	#cons1[2347]
2345 -2500.25
2346 2499.75
4846 -1
J2347 3	#cons1[2348]
2346 -2500.25
2347 2499.75
4847 -1
J2348 3	#cons1[2349]
2347 -2500.25
2348 2499.75
4848 -1
J2349 3	#cons1[2350]
2348 -2500.25
2349 2499.75
4849 -1
J2350 3	#cons1[2351]
2349 -2500.25
2350 2499.75
4850 -1
J2351 3	#cons1[2352]
2350 -2500.25
2351 2499.75
4851 -1
J2352 3	#cons1[2353]
2351 -2500.25
2352 2499.75
4852 -1
J2353 3	#cons1[2354]
2352 -2500.25
2353 2499.75
4853 -1
J2354 3	#cons1[2355]
2353 -2500.25
2354 2499.75
4854 -1
J2355 3	#cons1[2356]
2354 -2500.25
2355 2499.75
4855 -1
J2356 3	#cons1[2357]
2355 -2500.25
2356 2499.75
4856 -1
J2357 3	#cons1[2358]
2356 -2500.25
2357 2499.75
4857 -1
J2358 3	#cons1[2359]
2357 -2500.25
2358 2499.75
4858 -1
J2359 3	#cons1[2360]
2358 -2500.25
2359 2499.75
4859 -1
J2360 3	#cons1[2361]
2359 -2500.25
2360 2499.75
4860 -1
J2361 3	#cons1[2362]
2360 -2500.25
2361 2499.75
4861 -1
J2362 3	#cons1[2363]
2361 -2500.25
2362 2499.75
4862 -1
J2363 3	#cons1[2364]
2362 -2500.25
2363 2499.75
4863 -1
J2364 3	#cons1[2365]
2363 -2500.25
2364 2499.75
4864 -1
J2365 3	#cons1[2366]
2364 -2500.25
2365 2499.75
4865 -1
J2366 3	#cons1[2367]
2365 -2500.25
2366 2499.75
4866 -1
J2367 3	#cons1[2368]
2366 -2500.25
2367 2499.75
4867 -1
J2368 3	#cons1[2369]
2367 -2500.25
2368 2499.75
4868 -1
J2369 3	#cons1[2370]
2368 -2500.25
2369 2499.75
4869 -1
J2370 3	#cons1[2371]
2369 -2500.25
2370 2499.75
4870 -1
J2371 3	#cons1[2372]
2370 -2500.25
2371 2499.75
4871 -1
J2372 3	#cons1[2373]
2371 -2500.25
2372 2499.75
4872 -1
J2373 3	#cons1[2374]
2372 -2500.25
2373 2499.75
4873 -1
J2374 3	#cons1[2375]
2373 -2500.25
2374 2499.75
4874 -1
J2375 3	#cons1[2376]
2374 -2500.25
2375 2499.75
4875 -1
J2376 3	#cons1[2377]
2375 -2500.25
2376 2499.75
4876 -1
J2377 3	#cons1[2378]
2376 -2500.25
2377 2499.75
4877 -1
J2378 3	#cons1[2379]
2377 -2500.25
2378 2499.75
4878 -1
J2379 3	#cons1[2380]
2378 -2500.25
2379 2499.75
4879 -1
J2380 3	#cons1[2381]
2379 -2500.25
2380 2499.75
4880 -1
J2381 3	#cons1[2382]
2380 -2500.25
2381 2499.75
4881 -1
J2382 3	#cons1[2383]
2381 -2500.25
2382 2499.75
4882 -1
J2383 3	#cons1[2384]
2382 -2500.25
2383 2499.75
4883 -1
J2384 3	#cons1[2385]
2383 -2500.25
2384 2499.75
4884 -1
J2385 3	#cons1[2386]
2384 -2500.25
2385 2499.75
4885 -1
J2386 3	#cons1[2387]
2385 -2500.25
2386 2499.75
4886 -1
J2387 3	#cons1[2388]
2386 -2500.25
2387 2499.75
4887 -1
J2388 3	#cons1[2389]
2387 -2500.25
2388 2499.75
4888 -1
J2389 3	#cons1[2390]
2388 -2500.25
2389 2499.75
4889 -1
J2390 3	#cons1[2391]
2389 -2500.25
2390 2499.75
4890 -1
J2391 3	#cons1[2392]
2390 -2500.25
2391 2499.75
4891 -1
J2392 3	#cons1[2393]
2391 -2500.25
2392 2499.75
4892 -1
J2393 3	#cons1[2394]
2392 -2500.25
2393 2499.75
4893 -1
J2394 3	#cons1[2395]
2393 -2500.25
2394 2499.75
4894 -1
J2395 3	#cons1[2396]
2394 -2500.25
2395 2499.75
4895 -1
J2396 3	#cons1[2397]
2395 -2500.25
2396 2499.75
4896 -1
J2397 3	#cons1[2398]
2396 -2500.25
2397 2499.75
4897 -1
J2398 3	#cons1[2399]
2397 -2500.25
2398 2499.75
4898 -1
J2399 3	#cons1[2400]
2398 -2500.25
2399 2499.75
4899 -1
J2400 3	#cons1[2401]
2399 -2500.25
2400 2499.75
4900 -1
J2401 3	#cons1[2402]
2400 -2500.25
2401 2499.75
4901 -1
J2402 3	#cons1[2403]
2401 -2500.25
2402 2499.75
4902 -1
J2403 3	#cons1[2404]
2402 -2500.25
2403 2499.75
4903 -1
J2404 3	#cons1[2405]
2403 -2500.25
2404 2499.75
4904 -1
J2405 3	#cons1[2406]
2404 -2500.25
2405 2499.75
4905 -1
J2406 3	#cons1[2407]
2405 -2500.25
2406 2499.75
4906 -1
J2407 3	#cons1[2408]
2406 -2500.25
2407 2499.75
4907 -1
J2408 3	#cons1[2409]
2407 -2500.25
2408 2499.75
4908 -1
J2409 3	#cons1[2410]
2408 -2500.25
2409 2499.75
4909 -1
J2410 3	#cons1[2411]
2409 -2500.25
2410 2499.75
4910 -1
J2411 3	#cons1[2412]
2410 -2500.25
2411 2499.75
4911 -1
J2412 3	#cons1[2413]
2411 -2500.25
2412 2499.75
4912 -1
J2413 3	#cons1[2414]
2412 -2500.25
2413 2499.75
4913 -1
J2414 3	#cons1[2415]
2413 -2500.25
2414 2499.75
4914 -1
J2415 3	#cons1[2416]
2414 -2500.25
2415 2499.75
4915 -1
J2416 3	#cons1[2417]
2415 -2500.25
2416 2499.75
4916 -1
J2417 3	#cons1[2418]
2416 -2500.25
2417 2499.75
4917 -1
J2418 3	#cons1[2419]
2417 -2500.25
2418 2499.75
4918 -1
J2419 3	#cons1[2420]
2418 -2500.25
2419 2499.75
4919 -1
J2420 3	#cons1[2421]
2419 -2500.25
2420 2499.75
4920 -1
J2421 3	#cons1[2422]
2420 -2500.25
2421 2499.75
4921 -1
J2422 3	#cons1[2423]
2421 -2500.25
2422 2499.75
4922 -1
J2423 3	#cons1[2424]
2422 -2500.25
2423 2499.75
4923 -1
J2424 3	#cons1[2425]
2423 -2500.25
2424 2499.75
4924 -1
J2425 3	#cons1[2426]
2424 -2500.25
2425 2499.75
4925 -1
J2426 3	#cons1[2427]
2425 -2500.25
2426 2499.75
4926 -1
J2427 3	#cons1[2428]
2426 -2500.25
2427 2499.75
4927 -1
J2428 3	#cons1[2429]
2427 -2500.25
2428 2499.75
4928 -1
J2429 3	#cons1[2430]
2428 -2500.25
2429 2499.75
4929 -1
J2430 3	#cons1[2431]
2429 -2500.25
2430 2499.75
4930 -1
J2431 3	#cons1[2432]
2430 -2500.25
2431 2499.75
4931 -1
J2432 3	#cons1[2433]
2431 -2500.25
2432 2499.75
4932 -1
J2433 3	#cons1[2434]
2432 -2500.25
2433 2499.75
4933 -1
J2434 3	#cons1[2435]
2433 -2500.25
2434 2499.75
4934 -1
J2435 3	#cons1[2436]
2434 -2500.25
2435 2499.75
4935 -1
J2436 3	#cons1[2437]
2435 -2500.25
2436 2499.75
4936 -1
J2437 3	#cons1[2438]
2436 -2500.25
2437 2499.75
4937 -1
J2438 3	#cons1[2439]
2437 -2500.25
2438 2499.75
4938 -1
J2439 3	#cons1[2440]
2438 -2500.25
2439 2499.75
4939 -1
J2440 3	#cons1[2441]
2439 -2500.25
2440 2499.75
4940 -1
J2441 3	#cons1[2442]
2440 -2500.25
2441 2499.75
4941 -1
J2442 3	#cons1[2443]
2441 -2500.25
2442 2499.75
4942 -1
J2443 3	#cons1[2444]
2442 -2500.25
2443 2499.75
4943 -1
J2444 3	#cons1[2445]
2443 -2500.25
2444 2499.75
4944 -1
J2445 3	#cons1[2446]
2444 -2500.25
2445 2499.75
4945 -1
J2446 3	#cons1[2447]
2445 -2500.25
2446 2499.75
4946 -1
J2447 3	#cons1[2448]
2446 -2500.25
2447 2499.75
4947 -1
J2448 3	#cons1[2449]
2447 -2500.25
2448 2499.75
4948 -1
J2449 3	#cons1[2450]
2448 -2500.25
2449 2499.75
4949 -1
J2450 3	#cons1[2451]
2449 -2500.25
2450 2499.75
4950 -1
J2451 3	#cons1[2452]
2450 -2500.25
2451 2499.75
4951 -1
J2452 3	#cons1[2453]
2451 -2500.25
2452 2499.75
4952 -1
J2453 3	#cons1[2454]
2452 -2500.25
2453 2499.75
4953 -1
J2454 3	#cons1[2455]
2453 -2500.25
2454 2499.75
4954 -1
J2455 3	#cons1[2456]
2454 -2500.25
2455 2499.75
4955 -1
J2456 3	#cons1[2457]
2455 -2500.25
2456 2499.75
4956 -1
J2457 3	#cons1[2458]
2456 -2500.25
2457 2499.75
4957 -1
J2458 3	#cons1[2459]
2457 -2500.25
2458 2499.75
4958 -1
J2459 3	#cons1[2460]
2458 -2500.25
2459 2499.75
4959 -1
J2460 3	#cons1[2461]
2459 -2500.25
2460 2499.75
4960 -1
J2461 3	#cons1[2462]
2460 -2500.25
2461 2499.75
4961 -1
J2462 3	#cons1[2463]
2461 -2500.25
2462 2499.75
4962 -1
J2463 3	#cons1[2464]
2462 -2500.25
2463 2499.75
4963 -1
J2464 3	#cons1[2465]
2463 -2500.25
2464 2499.75
4964 -1
J2465 3	#cons1[2466]
2464 -2500.25
2465 2499.75
4965 -1
J2466 3	#cons1[2467]
2465 -2500.25
2466 2499.75
4966 -1
J2467 3	#cons1[2468]
2466 -2500.25
2467 2499.75
4967 -1
J2468 3	#cons1[2469]
2467 -2500.25
2468 2499.75
4968 -1
J2469 3	#cons1[2470]
2468 -2500.25
2469 2499.75
4969 -1
J2470 3	#cons1[2471]
2469 -2500.25
2470 2499.75
4970 -1
J2471 3	#cons1[2472]
2470 -2500.25
2471 2499.75
4971 -1
J2472 3	#cons1[2473]
2471 -2500.25
2472 2499.75
4972 -1
J2473 3	#cons1[2474]
2472 -2500.25
2473 2499.75
4973 -1
J2474 3	#cons1[2475]
2473 -2500.25
2474 2499.75
4974 -1
J2475 3	#cons1[2476]
2474 -2500.25
2475 2499.75
4975 -1
J2476 3	#cons1[2477]
2475 -2500.25
2476 2499.75
4976 -1
J2477 3	#cons1[2478]
2476 -2500.25
2477 2499.75
4977 -1
J2478 3	#cons1[2479]
2477 -2500.25
2478 2499.75
4978 -1
J2479 3	#cons1[2480]
2478 -2500.25
2479 2499.75
4979 -1
J2480 3	#cons1[2481]
2479 -2500.25
2480 2499.75
4980 -1
J2481 3	#cons1[2482]
2480 -2500.25
2481 2499.75
4981 -1
J2482 3	#cons1[2483]
2481 -2500.25
2482 2499.75
4982 -1
J2483 3	#cons1[2484]
2482 -2500.25
2483 2499.75
4983 -1
J2484 3	#cons1[2485]
2483 -2500.25
2484 2499.75
4984 -1
J2485 3	#cons1[2486]
2484 -2500.25
2485 2499.75
4985 -1
J2486 3	#cons1[2487]
2485 -2500.25
2486 2499.75
4986 -1
J2487 3	#cons1[2488]
2486 -2500.25
2487 2499.75
4987 -1
J2488 3	#cons1[2489]
2487 -2500.25
2488 2499.75
4988 -1
J2489 3	#cons1[2490]
2488 -2500.25
2489 2499.75
4989 -1
J2490 3	#cons1[2491]
2489 -2500.25
2490 2499.75
4990 -1
J2491 3	#cons1[2492]
2490 -2500.25
2491 2499.75
4991 -1
J2492 3	#cons1[2493]
2491 -2500.25
2492 2499.75
4992 -1
J2493 3	#cons1[2494]
2492 -2500.25
2493 2499.75
4993 -1
J2494 3	#cons1[2495]
2493 -2500.25
2494 2499.75
4994 -1
J2495 3	#cons1[2496]
2494 -2500.25
2495 2499.75
4995 -1
J2496 3	#cons1[2497]
2495 -2500.25
2496 2499.75
4996 -1
J2497 3	#cons1[2498]
2496 -2500.25
2497 2499.75
4997 -1
J2498 3	#cons1[2499]
2497 -2500.25
2498 2499.75
4998 -1
J2499 3	#cons1[2500]
2498 -2500.25
2499 2499.75
4999 -1
G0 5000	#f
0 6.666666666666667e-05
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
1000 0
1001 0
1002 0
1003 0
1004 0
1005 0
1006 0
1007 0
1008 0
1009 0
1010 0
1011 0
1012 0
1013 0
1014 0
1015 0
1016 0
1017 0
1018 0
1019 0
1020 0
1021 0
1022 0
1023 0
1024 0
1025 0
1026 0
1027 0
1028 0
1029 0
1030 0
1031 0
1032 0
1033 0
1034 0
1035 0
1036 0
1037 0
1038 0
1039 0
1040 0
1041 0
1042 0
1043 0
1044 0
1045 0
1046 0
1047 0
1048 0
1049 0
1050 0
1051 0
1052 0
1053 0
1054 0
1055 0
1056 0
1057 0
1058 0
1059 0
1060 0
1061 0
1062 0
1063 0
1064 0
1065 0
1066 0
1067 0
1068 0
1069 0
1070 0
1071 0
1072 0
1073 0
1074 0
1075 0
1076 0
1077 0
1078 0
1079 0
1080 0
1081 0
1082 0
1083 0
1084 0
1085 0
1086 0
1087 0
1088 0
1089 0
1090 0
1091 0
1092 0
1093 0
1094 0
1095 0
1096 0
1097 0
1098 0
1099 0
1100 0
1101 0
1102 0
1103 0
1104 0
1105 0
1106 0
1107 0
1108 0
1109 0
1110 0
1111 0
1112 0
1113 0
1114 0
1115 0
1116 0
1117 0
1118 0
1119 0
1120 0
1121 0
1122 0
1123 0
1124 0
1125 0
1126 0
1127 0
1128 0
1129 0
1130 0
1131 0
1132 0
1133 0
1134 0
1135 0
1136 0
1137 0
1138 0
1139 0
1140 0
1141 0
1142 0
1143 0
1144 0
1145 0
1146 0
1147 0
1148 0
1149 0
1150 0
1151 0
1152 0
1153 0
1154 0
1155 0
1156 0
1157 0
1158 0
1159 0
1160 0
1161 0
1162 0
1163 0
1164 0
1165 0
1166 0
1167 0
1168 0
1169 0
1170 0
1171 0
1172 0
1173 0
1174 0
1175 0
1176 0
1177 0
1178 0
1179 0
1180 0
1181 0
1182 0
1183 0
1184 0
1185 0
1186 0
1187 0
1188 0
1189 0
1190 0
1191 0
1192 0
1193 0
1194 0
1195 0
1196 0
1197 0
1198 0
1199 0
1200 0
1201 0
1202 0
1203 0
1204 0
1205 0
1206 0
1207 0
1208 0
1209 0
1210 0
1211 0
1212 0
1213 0
1214 0
1215 0
1216 0
1217 0
1218 0
1219 0
1220 0
1221 0
1222 0
1223 0
1224 0
1225 0
1226 0
1227 0
1228 0
1229 0
1230 0
1231 0
1232 0
1233 0
1234 0
1235 0
1236 0
1237 0
1238 0
1239 0
1240 0
1241 0
1242 0
1243 0
1244 0
1245 0
1246 0
1247 0
1248 0
1249 0
1250 0
1251 0
1252 0
1253 0
1254 0
1255 0
1256 0
1257 0
1258 0
1259 0
1260 0
1261 0
1262 0
1263 0
1264 0
1265 0
1266 0
1267 0
1268 0
1269 0
1270 0
1271 0
1272 0
1273 0
1274 0
1275 0
1276 0
1277 0
1278 0
1279 0
1280 0
1281 0
1282 0
1283 0
1284 0
1285 0
1286 0
1287 0
1288 0
1289 0
1290 0
1291 0
1292 0
1293 0
1294 0
1295 0
1296 0
1297 0
1298 0
1299 0
1300 0
1301 0
1302 0
1303 0
1304 0
1305 0
1306 0
1307 0
1308 0
1309 0
1310 0
1311 0
1312 0
1313 0
1314 0
1315 0
1316 0
1317 0
1318 0
1319 0
1320 0
1321 0
1322 0
1323 0
1324 0
1325 0
1326 0
1327 0
1328 0
1329 0
1330 0
1331 0
1332 0
1333 0
1334 0
1335 0
1336 0
1337 0
1338 0
1339 0
1340 0
1341 0
1342 0
1343 0
1344 0
1345 0
1346 0
1347 0
1348 0
1349 0
1350 0
1351 0
1352 0
1353 0
1354 0
1355 0
1356 0
1357 0
1358 0
1359 0
1360 0
1361 0
1362 0
1363 0
1364 0
1365 0
1366 0
1367 0
1368 0
1369 0
1370 0
1371 0
1372 0
1373 0
1374 0
1375 0
1376 0
1377 0
1378 0
1379 0
1380 0
1381 0
1382 0
1383 0
1384 0
1385 0
1386 0
1387 0
1388 0
1389 0
1390 0
1391 0
1392 0
1393 0
1394 0
1395 0
1396 0
1397 0
1398 0
1399 0
1400 0
1401 0
1402 0
1403 0
1404 0
1405 0
1406 0
1407 0
1408 0
1409 0
1410 0
1411 0
1412 0
1413 0
1414 0
1415 0
1416 0
1417 0
1418 0
1419 0
1420 0
1421 0
1422 0
1423 0
1424 0
1425 0
1426 0
1427 0
1428 0
1429 0
1430 0
1431 0
1432 0
1433 0
1434 0
1435 0
1436 0
1437 0
1438 0
1439 0
1440 0
1441 0
1442 0
1443 0
1444 0
1445 0
1446 0
1447 0
1448 0
1449 0
1450 0
1451 0
1452 0
1453 0
1454 0
1455 0
1456 0
1457 0
1458 0
1459 0
1460 0
1461 0
1462 0
1463 0
1464 0
1465 0
1466 0
1467 0
1468 0
1469 0
1470 0
1471 0
1472 0
1473 0
1474 0
1475 0
1476 0
1477 0
1478 0
1479 0
1480 0
1481 0
1482 0
1483 0
1484 0
1485 0
1486 0
1487 0
1488 0
1489 0
1490 0
1491 0
1492 0
1493 0
1494 0
1495 0
1496 0
1497 0
1498 0
1499 0
1500 0
1501 0
1502 0
1503 0
1504 0
1505 0
1506 0
1507 0
1508 0
1509 0
1510 0
1511 0
1512 0
1513 0
1514 0
1515 0
1516 0
1517 0
1518 0
1519 0
1520 0
1521 0
1522 0
1523 0
1524 0
1525 0
1526 0
1527 0
1528 0
1529 0
1530 0
1531 0
1532 0
1533 0
1534 0
1535 0
1536 0
1537 0
1538 0
1539 0
1540 0
1541 0
1542 0
1543 0
1544 0
1545 0
1546 0
1547 0
1548 0
1549 0
1550 0
1551 0
1552 0
1553 0
1554 0
1555 0
1556 0
1557 0
1558 0
1559 0
1560 0
1561 0
1562 0
1563 0
1564 0
1565 0
1566 0
1567 0
1568 0
1569 0
1570 0
1571 0
1572 0
1573 0
1574 0
1575 0
1576 0
1577 0
1578 0
1579 0
1580 0
1581 0
1582 0
1583 0
1584 0
1585 0
1586 0
1587 0
1588 0
1589 0
1590 0
1591 0
1592 0
1593 0
1594 0
1595 0
1596 0
1597 0
1598 0
1599 0
1600 0
1601 0
1602 0
1603 0
1604 0
1605 0
1606 0
1607 0
1608 0
1609 0
1610 0
1611 0
1612 0
1613 0
1614 0
1615 0
1616 0
1617 0
1618 0
1619 0
1620 0
1621 0
1622 0
1623 0
1624 0
1625 0
1626 0
1627 0
1628 0
1629 0
1630 0
1631 0
1632 0
1633 0
1634 0
1635 0
1636 0
1637 0
1638 0
1639 0
1640 0
1641 0
1642 0
1643 0
1644 0
1645 0
1646 0
1647 0
1648 0
1649 0
1650 0
1651 0
1652 0
1653 0
1654 0
1655 0
1656 0
1657 0
1658 0
1659 0
1660 0
1661 0
1662 0
1663 0
1664 0
1665 0
1666 0
1667 0
1668 0
1669 0
1670 0
1671 0
1672 0
1673 0
1674 0
1675 0
1676 0
1677 0
1678 0
1679 0
1680 0
1681 0
1682 0
1683 0
1684 0
1685 0
1686 0
1687 0
1688 0
1689 0
1690 0
1691 0
1692 0
1693 0
1694 0
1695 0
1696 0
1697 0
1698 0
1699 0
1700 0
1701 0
1702 0
1703 0
1704 0
1705 0
1706 0
1707 0
1708 0
1709 0
1710 0
1711 0
1712 0
1713 0
1714 0
1715 0
1716 0
1717 0
1718 0
1719 0
1720 0
1721 0
1722 0
1723 0
1724 0
1725 0
1726 0
1727 0
1728 0
1729 0
1730 0
1731 0
1732 0
1733 0
1734 0
1735 0
1736 0
1737 0
1738 0
1739 0
1740 0
1741 0
1742 0
1743 0
1744 0
1745 0
1746 0
1747 0
1748 0
1749 0
1750 0
1751 0
1752 0
1753 0
1754 0
1755 0
1756 0
1757 0
1758 0
1759 0
1760 0
1761 0
1762 0
1763 0
1764 0
1765 0
1766 0
1767 0
1768 0
1769 0
1770 0
1771 0
1772 0
1773 0
1774 0
1775 0
1776 0
1777 0
1778 0
1779 0
1780 0
1781 0
1782 0
1783 0
1784 0
1785 0
1786 0
1787 0
1788 0
1789 0
1790 0
1791 0
1792 0
1793 0
1794 0
1795 0
1796 0
1797 0
1798 0
1799 0
1800 0
1801 0
1802 0
1803 0
1804 0
1805 0
1806 0
1807 0
1808 0
1809 0
1810 0
1811 0
1812 0
1813 0
1814 0
1815 0
1816 0
1817 0
1818 0
1819 0
1820 0
1821 0
1822 0
1823 0
1824 0
1825 0
1826 0
1827 0
1828 0
1829 0
1830 0
1831 0
1832 0
1833 0
1834 0
1835 0
1836 0
1837 0
1838 0
1839 0
1840 0
1841 0
1842 0
1843 0
1844 0
1845 0
1846 0
1847 0
1848 0
1849 0
1850 0
1851 0
1852 0
1853 0
1854 0
1855 0
1856 0
1857 0
1858 0
1859 0
1860 0
1861 0
1862 0
1863 0
1864 0
1865 0
1866 0
1867 0
1868 0
1869 0
1870 0
1871 0
1872 0
1873 0
1874 0
1875 0
1876 0
1877 0
1878 0
1879 0
1880 0
1881 0
1882 0
1883 0
1884 0
1885 0
1886 0
1887 0
1888 0
1889 0
1890 0
1891 0
1892 0
1893 0
1894 0
1895 0
1896 0
1897 0
1898 0
1899 0
1900 0
1901 0
1902 0
1903 0
1904 0
1905 0
1906 0
1907 0
1908 0
1909 0
1910 0
1911 0
1912 0
1913 0
1914 0
1915 0
1916 0
1917 0
1918 0
1919 0
1920 0
1921 0
1922 0
1923 0
1924 0
1925 0
1926 0
1927 0
1928 0
1929 0
1930 0
1931 0
1932 0
1933 0
1934 0
1935 0
1936 0
1937 0
1938 0
1939 0
1940 0
1941 0
1942 0
1943 0
1944 0
1945 0
1946 0
1947 0
1948 0
1949 0
1950 0
1951 0
1952 0
1953 0
1954 0
1955 0
1956 0
1957 0
1958 0
1959 0
1960 0
1961 0
1962 0
1963 0
1964 0
1965 0
1966 0
1967 0
1968 0
1969 0
1970 0
1971 0
1972 0
1973 0
1974 0
1975 0
1976 0
1977 0
1978 0
1979 0
1980 0
1981 0
1982 0
1983 0
1984 0
1985 0
1986 0
1987 0
1988 0
1989 0
1990 0
1991 0
1992 0
1993 0
1994 0
1995 0
1996 0
1997 0
1998 0
1999 0
2000 0
2001 0
2002 0
2003 0
2004 0
2005 0
2006 0
2007 0
2008 0
2009 0
2010 0
2011 0
2012 0
2013 0
2014 0
2015 0
2016 0
2017 0
2018 0
2019 0
2020 0
2021 0
2022 0
2023 0
2024 0
2025 0
2026 0
2027 0
2028 0
2029 0
2030 0
2031 0
2032 0
2033 0
2034 0
2035 0
2036 0
2037 0
2038 0
2039 0
2040 0
2041 0
2042 0
2043 0
2044 0
2045 0
2046 0
2047 0
2048 0
2049 0
2050 0
2051 0
2052 0
2053 0
2054 0
2055 0
2056 0
2057 0
2058 0
2059 0
2060 0
2061 0
2062 0
2063 0
2064 0
2065 0
2066 0
2067 0
2068 0
2069 0
2070 0
2071 0
2072 0
2073 0
2074 0
2075 0
2076 0
2077 0
2078 0
2079 0
2080 0
2081 0
2082 0
2083 0
2084 0
2085 0
2086 0
2087 0
2088 0
2089 0
2090 0
2091 0
2092 0
2093 0
2094 0
2095 0
2096 0
2097 0
2098 0
2099 0
2100 0
2101 0
2102 0
2103 0
2104 0
2105 0
2106 0
2107 0
2108 0
2109 0
2110 0
2111 0
2112 0
2113 0
2114 0
2115 0
2116 0
2117 0
2118 0
2119 0
2120 0
2121 0
2122 0
2123 0
2124 0
2125 0
2126 0
2127 0
2128 0
2129 0
2130 0
2131 0
2132 0
2133 0
2134 0
2135 0
2136 0
2137 0
2138 0
2139 0
2140 0
2141 0
2142 0
2143 0
2144 0
2145 0
2146 0
2147 0
2148 0
2149 0
2150 0
2151 0
2152 0
2153 0
2154 0
2155 0
2156 0
2157 0
2158 0
2159 0
2160 0
2161 0
2162 0
2163 0
2164 0
2165 0
2166 0
2167 0
2168 0
2169 0
2170 0
2171 0
2172 0
2173 0
2174 0
2175 0
2176 0
2177 0
2178 0
2179 0
2180 0
2181 0
2182 0
2183 0
2184 0
2185 0
2186 0
2187 0
2188 0
2189 0
2190 0
2191 0
2192 0
2193 0
2194 0
2195 0
2196 0
2197 0
2198 0
2199 0
2200 0
2201 0
2202 0
2203 0
2204 0
2205 0
2206 0
2207 0
2208 0
2209 0
2210 0
2211 0
2212 0
2213 0
2214 0
2215 0
2216 0
2217 0
2218 0
2219 0
2220 0
2221 0
2222 0
2223 0
2224 0
2225 0
2226 0
2227 0
2228 0
2229 0
2230 0
2231 0
2232 0
2233 0
2234 0
2235 0
2236 0
2237 0
2238 0
2239 0
2240 0
2241 0
2242 0
2243 0
2244 0
2245 0
2246 0
2247 0
2248 0
2249 0
2250 0
2251 0
2252 0
2253 0
2254 0
2255 0
2256 0
2257 0
2258 0
2259 0
2260 0
2261 0
2262 0
2263 0
2264 0
2265 0
2266 0
2267 0
2268 0
2269 0
2270 0
2271 0
2272 0
2273 0
2274 0
2275 0
2276 0
2277 0
2278 0
2279 0
2280 0
2281 0
2282 0
2283 0
2284 0
2285 0
2286 0
2287 0
2288 0
2289 0
2290 0
2291 0
2292 0
2293 0
2294 0
2295 0
2296 0
2297 0
2298 0
2299 0
2300 0
2301 0
2302 0
2303 0
2304 0
2305 0
2306 0
2307 0
2308 0
2309 0
2310 0
2311 0
2312 0
2313 0
2314 0
2315 0
2316 0
2317 0
2318 0
2319 0
2320 0
2321 0
2322 0
2323 0
2324 0
2325 0
2326 0
2327 0
2328 0
2329 0
2330 0
2331 0
2332 0
2333 0
2334 0
2335 0
2336 0
2337 0
2338 0
2339 0
2340 0
2341 0
2342 0
2343 0
2344 0
2345 0
2346 0
2347 0
2348 0
2349 0
2350 0
2351 0
2352 0
2353 0
2354 0
2355 0
2356 0
2357 0
2358 0
2359 0
2360 0
2361 0
2362 0
2363 0
2364 0
2365 0
2366 0
2367 0
2368 0
2369 0
2370 0
2371 0
2372 0
2373 0
2374 0
2375 0
2376 0
2377 0
2378 0
2379 0
2380 0
2381 0
2382 0
2383 0
2384 0
2385 0
2386 0
2387 0
2388 0
2389 0
2390 0
2391 0
2392 0
2393 0
2394 0
2395 0
2396 0
2397 0
2398 0
2399 0
2400 0
2401 0
2402 0
2403 0
2404 0
2405 0
2406 0
2407 0
2408 0
2409 0
2410 0
2411 0
2412 0
2413 0
2414 0
2415 0
2416 0
2417 0
2418 0
2419 0
2420 0
2421 0
2422 0
2423 0
2424 0
2425 0
2426 0
2427 0
2428 0
2429 0
2430 0
2431 0
2432 0
2433 0
2434 0
2435 0
2436 0
2437 0
2438 0
2439 0
2440 0
2441 0
2442 0
2443 0
2444 0
2445 0
2446 0
2447 0
2448 0
2449 0
2450 0
2451 0
2452 0
2453 0
2454 0
2455 0
2456 0
2457 0
2458 0
2459 0
2460 0
2461 0
2462 0
2463 0
2464 0
2465 0
2466 0
2467 0
2468 0
2469 0
2470 0
2471 0
2472 0
2473 0
2474 0
2475 0
2476 0
2477 0
2478 0
2479 0
2480 0
2481 0
2482 0
2483 0
2484 0
2485 0
2486 0
2487 0
2488 0
2489 0
2490 0
2491 0
2492 0
2493 0
2494 0
2495 0
2496 0
2497 0
2498 0
2499 0
2500 0
2501 0
2502 0
2503 0
2504 0
2505 0
2506 0
2507 0
2508 0
2509 0
2510 0
2511 0
2512 0
2513 0
2514 0
2515 0
2516 0
2517 0
2518 0
2519 0
2520 0
2521 0
2522 0
2523 0
2524 0
2525 0
2526 0
2527 0
2528 0
2529 0
2530 0
2531 0
2532 0
2533 0
2534 0
2535 0
2536 0
2537 0
2538 0
2539 0
2540 0
2541 0
2542 0
2543 0
2544 0
2545 0
2546 0
2547 0
2548 0
2549 0
2550 0
2551 0
2552 0
2553 0
2554 0
2555 0
2556 0
2557 0
2558 0
2559 0
2560 0
2561 0
2562 0
2563 0
2564 0
2565 0
2566 0
2567 0
2568 0
2569 0
2570 0
2571 0
2572 0
2573 0
2574 0
2575 0
2576 0
2577 0
2578 0
2579 0
2580 0
2581 0
2582 0
2583 0
2584 0
2585 0
2586 0
2587 0
2588 0
2589 0
2590 0
2591 0
2592 0
2593 0
2594 0
2595 0
2596 0
2597 0
2598 0
2599 0
2600 0
2601 0
2602 0
2603 0
2604 0
2605 0
2606 0
2607 0
2608 0
2609 0
2610 0
2611 0
2612 0
2613 0
2614 0
2615 0
2616 0
2617 0
2618 0
2619 0
2620 0
2621 0
2622 0
2623 0
2624 0
2625 0
2626 0
2627 0
2628 0
2629 0
2630 0
2631 0
2632 0
2633 0
2634 0
2635 0
2636 0
2637 0
2638 0
2639 0
2640 0
2641 0
2642 0
2643 0
2644 0
2645 0
2646 0
2647 0
2648 0
2649 0
2650 0
2651 0
2652 0
2653 0
2654 0
2655 0
2656 0
2657 0
2658 0
2659 0
2660 0
2661 0
2662 0
2663 0
2664 0
2665 0
2666 0
2667 0
2668 0
2669 0
2670 0
2671 0
2672 0
2673 0
2674 0
2675 0
2676 0
2677 0
2678 0
2679 0
2680 0
2681 0
2682 0
2683 0
2684 0
2685 0
2686 0
2687 0
2688 0
2689 0
2690 0
2691 0
2692 0
2693 0
2694 0
2695 0
2696 0
2697 0
2698 0
2699 0
2700 0
2701 0
2702 0
2703 0
2704 0
2705 0
2706 0
2707 0
2708 0
2709 0
2710 0
2711 0
2712 0
2713 0
2714 0
2715 0
2716 0
2717 0
2718 0
2719 0
2720 0
2721 0
2722 0
2723 0
2724 0
2725 0
2726 0
2727 0
2728 0
2729 0
2730 0
2731 0
2732 0
2733 0
2734 0
2735 0
2736 0
2737 0
2738 0
2739 0
2740 0
2741 0
2742 0
2743 0
2744 0
2745 0
2746 0
2747 0
2748 0
2749 0
2750 0
2751 0
2752 0
2753 0
2754 0
2755 0
2756 0
2757 0
2758 0
2759 0
2760 0
2761 0
2762 0
2763 0
2764 0
2765 0
2766 0
2767 0
2768 0
2769 0
2770 0
2771 0
2772 0
2773 0
2774 0
2775 0
2776 0
2777 0
2778 0
2779 0
2780 0
2781 0
2782 0
2783 0
2784 0
2785 0
2786 0
2787 0
2788 0
2789 0
2790 0
2791 0
2792 0
2793 0
2794 0
2795 0
2796 0
2797 0
2798 0
2799 0
2800 0
2801 0
2802 0
2803 0
2804 0
2805 0
2806 0
2807 0
2808 0
2809 0
2810 0
2811 0
2812 0
2813 0
2814 0
2815 0
2816 0
2817 0
2818 0
2819 0
2820 0
2821 0
2822 0
2823 0
2824 0
2825 0
2826 0
2827 0
2828 0
2829 0
2830 0
2831 0
2832 0
2833 0
2834 0
2835 0
2836 0
2837 0
2838 0
2839 0
2840 0
2841 0
2842 0
2843 0
2844 0
2845 0
2846 0
2847 0
2848 0
2849 0
2850 0
2851 0
2852 0
2853 0
2854 0
2855 0
2856 0
2857 0
2858 0
2859 0
2860 0
2861 0
2862 0
2863 0
2864 0
2865 0
2866 0
2867 0
2868 0
2869 0
2870 0
2871 0
2872 0
2873 0
2874 0
2875 0
2876 0
2877 0
2878 0
2879 0
2880 0
2881 0
2882 0
2883 0
2884 0
2885 0
2886 0
2887 0
2888 0
2889 0
2890 0
2891 0
2892 0
2893 0
2894 0
2895 0
2896 0
2897 0
2898 0
2899 0
2900 0
2901 0
2902 0
2903 0
2904 0
2905 0
2906 0
2907 0
2908 0
2909 0
2910 0
2911 0
2912 0
2913 0
2914 0
2915 0
2916 0
2917 0
2918 0
2919 0
2920 0
2921 0
2922 0
2923 0
2924 0
2925 0
2926 0
2927 0
2928 0
2929 0
2930 0
2931 0
2932 0
2933 0
2934 0
2935 0
2936 0
2937 0
2938 0
2939 0
2940 0
2941 0
2942 0
2943 0
2944 0
2945 0
2946 0
2947 0
2948 0
2949 0
2950 0
2951 0
2952 0
2953 0
2954 0
2955 0
2956 0
2957 0
2958 0
2959 0
2960 0
2961 0
2962 0
2963 0
2964 0
2965 0
2966 0
2967 0
2968 0
2969 0
2970 0
2971 0
2972 0
2973 0
2974 0
2975 0
2976 0
2977 0
2978 0
2979 0
2980 0
2981 0
2982 0
2983 0
2984 0
2985 0
2986 0
2987 0
2988 0
2989 0
2990 0
2991 0
2992 0
2993 0
2994 0
2995 0
2996 0
2997 0
2998 0
2999 0
3000 0
3001 0
3002 0
3003 0
3004 0
3005 0
3006 0
3007 0
3008 0
3009 0
3010 0
3011 0
3012 0
3013 0
3014 0
3015 0
3016 0
3017 0
3018 0
3019 0
3020 0
3021 0
3022 0
3023 0
3024 0
3025 0
3026 0
3027 0
3028 0
3029 0
3030 0
3031 0
3032 0
3033 0
3034 0
3035 0
3036 0
3037 0
3038 0
3039 0
3040 0
3041 0
3042 0
3043 0
3044 0
3045 0
3046 0
3047 0
3048 0
3049 0
3050 0
3051 0
3052 0
3053 0
3054 0
3055 0
3056 0
3057 0
3058 0
3059 0
3060 0
3061 0
3062 0
3063 0
3064 0
3065 0
3066 0
3067 0
3068 0
3069 0
3070 0
3071 0
3072 0
3073 0
3074 0
3075 0
3076 0
3077 0
3078 0
3079 0
3080 0
3081 0
3082 0
3083 0
3084 0
3085 0
3086 0
3087 0
3088 0
3089 0
3090 0
3091 0
3092 0
3093 0
3094 0
3095 0
3096 0
3097 0
3098 0
3099 0
3100 0
3101 0
3102 0
3103 0
3104 0
3105 0
3106 0
3107 0
3108 0
3109 0
3110 0
3111 0
3112 0
3113 0
3114 0
3115 0
3116 0
3117 0
3118 0
3119 0
3120 0
3121 0
3122 0
3123 0
3124 0
3125 0
3126 0
3127 0
3128 0
3129 0
3130 0
3131 0
3132 0
3133 0
3134 0
3135 0
3136 0
3137 0
3138 0
3139 0
3140 0
3141 0
3142 0
3143 0
3144 0
3145 0
3146 0
3147 0
3148 0
3149 0
3150 0
3151 0
3152 0
3153 0
3154 0
3155 0
3156 0
3157 0
3158 0
3159 0
3160 0
3161 0
3162 0
3163 0
3164 0
3165 0
3166 0
3167 0
3168 0
3169 0
3170 0
3171 0
3172 0
3173 0
3174 0
3175 0
3176 0
3177 0
3178 0
3179 0
3180 0
3181 0
3182 0
3183 0
3184 0
3185 0
3186 0
3187 0
3188 0
3189 0
3190 0
3191 0
3192 0
3193 0
3194 0
3195 0
3196 0
3197 0
3198 0
3199 0
3200 0
3201 0
3202 0
3203 0
3204 0
3205 0
3206 0
3207 0
3208 0
3209 0
3210 0
3211 0
3212 0
3213 0
3214 0
3215 0
3216 0
3217 0
3218 0
3219 0
3220 0
3221 0
3222 0
3223 0
3224 0
3225 0
3226 0
3227 0
3228 0
3229 0
3230 0
3231 0
3232 0
3233 0
3234 0
3235 0
3236 0
3237 0
3238 0
3239 0
3240 0
3241 0
3242 0
3243 0
3244 0
3245 0
3246 0
3247 0
3248 0
3249 0
3250 0
3251 0
3252 0
3253 0
3254 0
3255 0
3256 0
3257 0
3258 0
3259 0
3260 0
3261 0
3262 0
3263 0
3264 0
3265 0
3266 0
3267 0
3268 0
3269 0
3270 0
3271 0
3272 0
3273 0
3274 0
3275 0
3276 0
3277 0
3278 0
3279 0
3280 0
3281 0
3282 0
3283 0
3284 0
3285 0
3286 0
3287 0
3288 0
3289 0
3290 0
3291 0
3292 0
3293 0
3294 0
3295 0
3296 0
3297 0
3298 0
3299 0
3300 0
3301 0
3302 0
3303 0
3304 0
3305 0
3306 0
3307 0
3308 0
3309 0
3310 0
3311 0
3312 0
3313 0
3314 0
3315 0
3316 0
3317 0
3318 0
3319 0
3320 0
3321 0
3322 0
3323 0
3324 0
3325 0
3326 0
3327 0
3328 0
3329 0
3330 0
3331 0
3332 0
3333 0
3334 0
3335 0
3336 0
3337 0
3338 0
3339 0
3340 0
3341 0
3342 0
3343 0
3344 0
3345 0
3346 0
3347 0
3348 0
3349 0
3350 0
3351 0
3352 0
3353 0
3354 0
3355 0
3356 0
3357 0
3358 0
3359 0
3360 0
3361 0
3362 0
3363 0
3364 0
3365 0
3366 0
3367 0
3368 0
3369 0
3370 0
3371 0
3372 0
3373 0
3374 0
3375 0
3376 0
3377 0
3378 0
3379 0
3380 0
3381 0
3382 0
3383 0
3384 0
3385 0
3386 0
3387 0
3388 0
3389 0
3390 0
3391 0
3392 0
3393 0
3394 0
3395 0
3396 0
3397 0
3398 0
3399 0
3400 0
3401 0
3402 0
3403 0
3404 0
3405 0
3406 0
3407 0
3408 0
3409 0
3410 0
3411 0
3412 0
3413 0
3414 0
3415 0
3416 0
3417 0
3418 0
3419 0
3420 0
3421 0
3422 0
3423 0
3424 0
3425 0
3426 0
3427 0
3428 0
3429 0
3430 0
3431 0
3432 0
3433 0
3434 0
3435 0
3436 0
3437 0
3438 0
3439 0
3440 0
3441 0
3442 0
3443 0
3444 0
3445 0
3446 0
3447 0
3448 0
3449 0
3450 0
3451 0
3452 0
3453 0
3454 0
3455 0
3456 0
3457 0
3458 0
3459 0
3460 0
3461 0
3462 0
3463 0
3464 0
3465 0
3466 0
3467 0
3468 0
3469 0
3470 0
3471 0
3472 0
3473 0
3474 0
3475 0
3476 0
3477 0
3478 0
3479 0
3480 0
3481 0
3482 0
3483 0
3484 0
3485 0
3486 0
3487 0
3488 0
3489 0
3490 0
3491 0
3492 0
3493 0
3494 0
3495 0
3496 0
3497 0
3498 0
3499 0
3500 0
3501 0
3502 0
3503 0
3504 0
3505 0
3506 0
3507 0
3508 0
3509 0
3510 0
3511 0
3512 0
3513 0
3514 0
3515 0
3516 0
3517 0
3518 0
3519 0
3520 0
3521 0
3522 0
3523 0
3524 0
3525 0
3526 0
3527 0
3528 0
3529 0
3530 0
3531 0
3532 0
3533 0
3534 0
3535 0
3536 0
3537 0
3538 0
3539 0
3540 0
3541 0
3542 0
3543 0
3544 0
3545 0
3546 0
3547 0
3548 0
3549 0
3550 0
3551 0
3552 0
3553 0
3554 0
3555 0
3556 0
3557 0
3558 0
3559 0
3560 0
3561 0
3562 0
3563 0
3564 0
3565 0
3566 0
3567 0
3568 0
3569 0
3570 0
3571 0
3572 0
3573 0
3574 0
3575 0
3576 0
3577 0
3578 0
3579 0
3580 0
3581 0
3582 0
3583 0
3584 0
3585 0
3586 0
3587 0
3588 0
3589 0
3590 0
3591 0
3592 0
3593 0
3594 0
3595 0
3596 0
3597 0
3598 0
3599 0
3600 0
3601 0
3602 0
3603 0
3604 0
3605 0
3606 0
3607 0
3608 0
3609 0
3610 0
3611 0
3612 0
3613 0
3614 0
3615 0
3616 0
3617 0
3618 0
3619 0
3620 0
3621 0
3622 0
3623 0
3624 0
3625 0
3626 0
3627 0
3628 0
3629 0
3630 0
3631 0
3632 0
3633 0
3634 0
3635 0
3636 0
3637 0
3638 0
3639 0
3640 0
3641 0
3642 0
3643 0
3644 0
3645 0
3646 0
3647 0
3648 0
3649 0
3650 0
3651 0
3652 0
3653 0
3654 0
3655 0
3656 0
3657 0
3658 0
3659 0
3660 0
3661 0
3662 0
3663 0
3664 0
3665 0
3666 0
3667 0
3668 0
3669 0
3670 0
3671 0
3672 0
3673 0
3674 0
3675 0
3676 0
3677 0
3678 0
3679 0
3680 0
3681 0
3682 0
3683 0
3684 0
3685 0
3686 0
3687 0
3688 0
3689 0
3690 0
3691 0
3692 0
3693 0
3694 0
3695 0
3696 0
3697 0
3698 0
3699 0
3700 0
3701 0
3702 0
3703 0
3704 0
3705 0
3706 0
3707 0
3708 0
3709 0
3710 0
3711 0
3712 0
3713 0
3714 0
3715 0
3716 0
3717 0
3718 0
3719 0
3720 0
3721 0
3722 0
3723 0
3724 0
3725 0
3726 0
3727 0
3728 0
3729 0
3730 0
3731 0
3732 0
3733 0
3734 0
3735 0
3736 0
3737 0
3738 0
3739 0
3740 0
3741 0
3742 0
3743 0
3744 0
3745 0
3746 0
3747 0
3748 0
3749 0
3750 0
3751 0
3752 0
3753 0
3754 0
3755 0
3756 0
3757 0
3758 0
3759 0
3760 0
3761 0
3762 0
3763 0
3764 0
3765 0
3766 0
3767 0
3768 0
3769 0
3770 0
3771 0
3772 0
3773 0
3774 0
3775 0
3776 0
3777 0
3778 0
3779 0
3780 0
3781 0
3782 0
3783 0
3784 0
3785 0
3786 0
3787 0
3788 0
3789 0
3790 0
3791 0
3792 0
3793 0
3794 0
3795 0
3796 0
3797 0
3798 0
3799 0
3800 0
3801 0
3802 0
3803 0
3804 0
3805 0
3806 0
3807 0
3808 0
3809 0
3810 0
3811 0
3812 0
3813 0
3814 0
3815 0
3816 0
3817 0
3818 0
3819 0
3820 0
3821 0
3822 0
3823 0
3824 0
3825 0
3826 0
3827 0
3828 0
3829 0
3830 0
3831 0
3832 0
3833 0
3834 0
3835 0
3836 0
3837 0
3838 0
3839 0
3840 0
3841 0
3842 0
3843 0
3844 0
3845 0
3846 0
3847 0
3848 0
3849 0
3850 0
3851 0
3852 0
3853 0
3854 0
3855 0
3856 0
3857 0
3858 0
3859 0
3860 0
3861 0
3862 0
3863 0
3864 0
3865 0
3866 0
3867 0
3868 0
3869 0
3870 0
3871 0
3872 0
3873 0
3874 0
3875 0
3876 0
3877 0
3878 0
3879 0
3880 0
3881 0
3882 0
3883 0
3884 0
3885 0
3886 0
3887 0
3888 0
3889 0
3890 0
3891 0
3892 0
3893 0
3894 0
3895 0
3896 0
3897 0
3898 0
3899 0
3900 0
3901 0
3902 0
3903 0
3904 0
3905 0
3906 0
3907 0
3908 0
3909 0
3910 0
3911 0
3912 0
3913 0
3914 0
3915 0
3916 0
3917 0
3918 0
3919 0
3920 0
3921 0
3922 0
3923 0
3924 0
3925 0
3926 0
3927 0
3928 0
3929 0
3930 0
3931 0
3932 0
3933 0
3934 0
3935 0
3936 0
3937 0
3938 0
3939 0
3940 0
3941 0
3942 0
3943 0
3944 0
3945 0
3946 0
3947 0
3948 0
3949 0
3950 0
3951 0
3952 0
3953 0
3954 0
3955 0
3956 0
3957 0
3958 0
3959 0
3960 0
3961 0
3962 0
3963 0
3964 0
3965 0
3966 0
3967 0
3968 0
3969 0
3970 0
3971 0
3972 0
3973 0
3974 0
3975 0
3976 0
3977 0
3978 0
3979 0
3980 0
3981 0
3982 0
3983 0
3984 0
3985 0
3986 0
3987 0
3988 0
3989 0
3990 0
3991 0
3992 0
3993 0
3994 0
3995 0
3996 0
3997 0
3998 0
3999 0
4000 0
4001 0
4002 0
4003 0
4004 0
4005 0
4006 0
4007 0
4008 0
4009 0
4010 0
4011 0
4012 0
4013 0
4014 0
4015 0
4016 0
4017 0
4018 0
4019 0
4020 0
4021 0
4022 0
4023 0
4024 0
4025 0
4026 0
4027 0
4028 0
4029 0
4030 0
4031 0
4032 0
4033 0
4034 0
4035 0
4036 0
4037 0
4038 0
4039 0
4040 0
4041 0
4042 0
4043 0
4044 0
4045 0
4046 0
4047 0
4048 0
4049 0
4050 0
4051 0
4052 0
4053 0
4054 0
4055 0
4056 0
4057 0
4058 0
4059 0
4060 0
4061 0
4062 0
4063 0
4064 0
4065 0
4066 0
4067 0
4068 0
4069 0
4070 0
4071 0
4072 0
4073 0
4074 0
4075 0
4076 0
4077 0
4078 0
4079 0
4080 0
4081 0
4082 0
4083 0
4084 0
4085 0
4086 0
4087 0
4088 0
4089 0
4090 0
4091 0
4092 0
4093 0
4094 0
4095 0
4096 0
4097 0
4098 0
4099 0
4100 0
4101 0
4102 0
4103 0
4104 0
4105 0
4106 0
4107 0
4108 0
4109 0
4110 0
4111 0
4112 0
4113 0
4114 0
4115 0
4116 0
4117 0
4118 0
4119 0
4120 0
4121 0
4122 0
4123 0
4124 0
4125 0
4126 0
4127 0
4128 0
4129 0
4130 0
4131 0
4132 0
4133 0
4134 0
4135 0
4136 0
4137 0
4138 0
4139 0
4140 0
4141 0
4142 0
4143 0
4144 0
4145 0
4146 0
4147 0
4148 0
4149 0
4150 0
4151 0
4152 0
4153 0
4154 0
4155 0
4156 0
4157 0
4158 0
4159 0
4160 0
4161 0
4162 0
4163 0
4164 0
4165 0
4166 0
4167 0
4168 0
4169 0
4170 0
4171 0
4172 0
4173 0
4174 0
4175 0
4176 0
4177 0
4178 0
4179 0
4180 0
4181 0
4182 0
4183 0
4184 0
4185 0
4186 0
4187 0
4188 0
4189 0
4190 0
4191 0
4192 0
4193 0
4194 0
4195 0
4196 0
4197 0
4198 0
4199 0
4200 0
4201 0
4202 0
4203 0
4204 0
4205 0
4206 0
4207 0
4208 0
4209 0
4210 0
4211 0
4212 0
4213 0
4214 0
4215 0
4216 0
4217 0
4218 0
4219 0
4220 0
4221 0
4222 0
4223 0
4224 0
4225 0
4226 0
4227 0
4228 0
4229 0
4230 0
4231 0
4232 0
4233 0
4234 0
4235 0
4236 0
4237 0
4238 0
4239 0
4240 0
4241 0
4242 0
4243 0
4244 0
4245 0
4246 0
4247 0
4248 0
4249 0
4250 0
4251 0
4252 0
4253 0
4254 0
4255 0
4256 0
4257 0
4258 0
4259 0
4260 0
4261 0
4262 0
4263 0
4264 0
4265 0
4266 0
4267 0
4268 0
4269 0
4270 0
4271 0
4272 0
4273 0
4274 0
4275 0
4276 0
4277 0
4278 0
4279 0
4280 0
4281 0
4282 0
4283 0
4284 0
4285 0
4286 0
4287 0
4288 0
4289 0
4290 0
4291 0
4292 0
4293 0
4294 0
4295 0
4296 0
4297 0
4298 0
4299 0
4300 0
4301 0
4302 0
4303 0
4304 0
4305 0
4306 0
4307 0
4308 0
4309 0
4310 0
4311 0
4312 0
4313 0
4314 0
4315 0
4316 0
4317 0
4318 0
4319 0
4320 0
4321 0
4322 0
4323 0
4324 0
4325 0
4326 0
4327 0
4328 0
4329 0
4330 0
4331 0
4332 0
4333 0
4334 0
4335 0
4336 0
4337 0
4338 0
4339 0
4340 0
4341 0
4342 0
4343 0
4344 0
4345 0
4346 0
4347 0
4348 0
4349 0
4350 0
4351 0
4352 0
4353 0
4354 0
4355 0
4356 0
4357 0
4358 0
4359 0
4360 0
4361 0
4362 0
4363 0
4364 0
4365 0
4366 0
4367 0
4368 0
4369 0
4370 0
4371 0
4372 0
4373 0
4374 0
4375 0
4376 0
4377 0
4378 0
4379 0
4380 0
4381 0
4382 0
4383 0
4384 0
4385 0
4386 0
4387 0
4388 0
4389 0
4390 0
4391 0
4392 0
4393 0
4394 0
4395 0
4396 0
4397 0
4398 0
4399 0
4400 0
4401 0
4402 0
4403 0
4404 0
4405 0
4406 0
4407 0
4408 0
4409 0
4410 0
4411 0
4412 0
4413 0
4414 0
4415 0
4416 0
4417 0
4418 0
4419 0
4420 0
4421 0
4422 0
4423 0
4424 0
4425 0
4426 0
4427 0
4428 0
4429 0
4430 0
4431 0
4432 0
4433 0
4434 0
4435 0
4436 0
4437 0
4438 0
4439 0
4440 0
4441 0
4442 0
4443 0
4444 0
4445 0
4446 0
4447 0
4448 0
4449 0
4450 0
4451 0
4452 0
4453 0
4454 0
4455 0
4456 0
4457 0
4458 0
4459 0
4460 0
4461 0
4462 0
4463 0
4464 0
4465 0
4466 0
4467 0
4468 0
4469 0
4470 0
4471 0
4472 0
4473 0
4474 0
4475 0
4476 0
4477 0
4478 0
4479 0
4480 0
4481 0
4482 0
4483 0
4484 0
4485 0
4486 0
4487 0
4488 0
4489 0
4490 0
4491 0
4492 0
4493 0
4494 0
4495 0
4496 0
4497 0
4498 0
4499 0
4500 0
4501 0
4502 0
4503 0
4504 0
4505 0
4506 0
4507 0
4508 0
4509 0
4510 0
4511 0
4512 0
4513 0
4514 0
4515 0
4516 0
4517 0
4518 0
4519 0
4520 0
4521 0
4522 0
4523 0
4524 0
4525 0
4526 0
4527 0
4528 0
4529 0
4530 0
4531 0
4532 0
4533 0
4534 0
4535 0
4536 0
4537 0
4538 0
4539 0
4540 0
4541 0
4542 0
4543 0
4544 0
4545 0
4546 0
4547 0
4548 0
4549 0
4550 0
4551 0
4552 0
4553 0
4554 0
4555 0
4556 0
4557 0
4558 0
4559 0
4560 0
4561 0
4562 0
4563 0
4564 0
4565 0
4566 0
4567 0
4568 0
4569 0
4570 0
4571 0
4572 0
4573 0
4574 0
4575 0
4576 0
4577 0
4578 0
4579 0
4580 0
4581 0
4582 0
4583 0
4584 0
4585 0
4586 0
4587 0
4588 0
4589 0
4590 0
4591 0
4592 0
4593 0
4594 0
4595 0
4596 0
4597 0
4598 0
4599 0
4600 0
4601 0
4602 0
4603 0
4604 0
4605 0
4606 0
4607 0
4608 0
4609 0
4610 0
4611 0
4612 0
4613 0
4614 0
4615 0
4616 0
4617 0
4618 0
4619 0
4620 0
4621 0
4622 0
4623 0
4624 0
4625 0
4626 0
4627 0
4628 0
4629 0
4630 0
4631 0
4632 0
4633 0
4634 0
4635 0
4636 0
4637 0
4638 0
4639 0
4640 0
4641 0
4642 0
4643 0
4644 0
4645 0
4646 0
4647 0
4648 0
4649 0
4650 0
4651 0
4652 0
4653 0
4654 0
4655 0
4656 0
4657 0
4658 0
4659 0
4660 0
4661 0
4662 0
4663 0
4664 0
4665 0
4666 0
4667 0
4668 0
4669 0
4670 0
4671 0
4672 0
4673 0
4674 0
4675 0
4676 0
4677 0
4678 0
4679 0
4680 0
4681 0
4682 0
4683 0
4684 0
4685 0
4686 0
4687 0
4688 0
4689 0
4690 0
4691 0
4692 0
4693 0
4694 0
4695 0
4696 0
4697 0
4698 0
4699 0
4700 0
4701 0
4702 0
4703 0
4704 0
4705 0
4706 0
4707 0
4708 0
4709 0
4710 0
4711 0
4712 0
4713 0
4714 0
4715 0
4716 0
4717 0
4718 0
4719 0
4720 0
4721 0
4722 0
4723 0
4724 0
4725 0
4726 0
4727 0
4728 0
4729 0
4730 0
4731 0
4732 0
4733 0
4734 0
4735 0
4736 0
4737 0
4738 0
4739 0
4740 0
4741 0
4742 0
4743 0
4744 0
4745 0
4746 0
4747 0
4748 0
4749 0
4750 0
4751 0
4752 0
4753 0
4754 0
4755 0
4756 0
4757 0
4758 0
4759 0
4760 0
4761 0
4762 0
4763 0
4764 0
4765 0
4766 0
4767 0
4768 0
4769 0
4770 0
4771 0
4772 0
4773 0
4774 0
4775 0
4776 0
4777 0
4778 0
4779 0
4780 0
4781 0
4782 0
4783 0
4784 0
4785 0
4786 0
4787 0
4788 0
4789 0
4790 0
4791 0
4792 0
4793 0
4794 0
4795 0
4796 0
4797 0
4798 0
4799 0
4800 0
4801 0
4802 0
4803 0
4804 0
4805 0
4806 0
4807 0
4808 0
4809 0
4810 0
4811 0
4812 0
4813 0
4814 0
4815 0
4816 0
4817 0
4818 0
4819 0
4820 0
4821 0
4822 0
4823 0
4824 0
4825 0
4826 0
4827 0
4828 0
4829 0
4830 0
4831 0
4832 0
4833 0
4834 0
4835 0
4836 0
4837 0
4838 0
4839 0
4840 0
4841 0
4842 0
4843 0
4844 0
4845 0
4846 0
4847 0
4848 0
4849 0
4850 0
4851 0
4852 0
4853 0
4854 0
4855 0
4856 0
4857 0
4858 0
4859 0
4860 0
4861 0
4862 0
4863 0
4864 0
4865 0
4866 0
4867 0
4868 0
4869 0
4870 0
4871 0
4872 0
4873 0
4874 0
4875 0
4876 0
4877 0
4878 0
4879 0
4880 0
4881 0
4882 0
4883 0
4884 0
4885 0
4886 0
4887 0
4888 0
4889 0
4890 0
4891 0
4892 0
4893 0
4894 0
4895 0
4896 0
4897 0
4898 0
4899 0
4900 0
4901 0
4902 0
4903 0
4904 0
4905 0
4906 0
4907 0
4908 0
4909 0
4910 0
4911 0
4912 0
4913 0
4914 0
4915 0
4916 0
4917 0
4918 0
4919 0
4920 0
4921 0
4922 0
4923 0
4924 0
4925 0
4926 0
4927 0
4928 0
4929 0
4930 0
4931 0
4932 0
4933 0
4934 0
4935 0
4936 0
4937 0
4938 0
4939 0
4940 0
4941 0
4942 0
4943 0
4944 0
4945 0
4946 0
4947 0
4948 0
4949 0
4950 0
4951 0
4952 0
4953 0
4954 0
4955 0
4956 0
4957 0
4958 0
4959 0
4960 0
4961 0
4962 0
4963 0
4964 0
4965 0
4966 0
4967 0
4968 0
4969 0
4970 0
4971 0
4972 0
4973 0
4974 0
4975 0
4976 0
4977 0
4978 0
4979 0
4980 0
4981 0
4982 0
4983 0
4984 0
4985 0
4986 0
4987 0
4988 0
4989 0
4990 0
4991 0
4992 0
4993 0
4994 0
4995 0
4996 0
4997 0
4998 0
4999 0
