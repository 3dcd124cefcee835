g3 1 1 0	# problem unknown
 38 38 1 0 37 	# vars, constraints, objectives, ranges, eqns
 30 0 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 33 0 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 138 1 	# nonzeros in Jacobian, obj. gradient
 83 77	# max name lengths: constraints, variables
 0 0 0 25 0	# common exprs: b,c,o,c1,o1
C0	#recovery
o2	#*
v1	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Vap]
v4	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,benzene]
V38 0 2	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase_comp[Liq,benzene]
o2	#*
v6	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Liq]
v8	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Liq,benzene]
V39 0 2	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase_comp[Vap,benzene]
o2	#*
v7	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Vap]
v10	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Vap,benzene]
V40 0 2	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase_comp[Liq,benzene]
o2	#*
v0	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Liq]
v2	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,benzene]
V41 0 2	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase_comp[Vap,benzene]
o2	#*
v1	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Vap]
v4	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,benzene]
C1	#fs.flash.control_volume.material_balances[0.0,benzene]
o54	# sumlist
3	# (n)
v38	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase_comp[Liq,benzene]
v39	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase_comp[Vap,benzene]
o16	#-
o0	#+
v40	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase_comp[Liq,benzene]
v41	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase_comp[Vap,benzene]
V42 0 3	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase_comp[Liq,toluene]
o2	#*
v6	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Liq]
v9	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Liq,toluene]
V43 0 3	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase_comp[Vap,toluene]
o2	#*
v7	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Vap]
v11	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Vap,toluene]
V44 0 3	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase_comp[Liq,toluene]
o2	#*
v0	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Liq]
v3	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,toluene]
V45 0 3	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase_comp[Vap,toluene]
o2	#*
v1	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Vap]
v5	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,toluene]
C2	#fs.flash.control_volume.material_balances[0.0,toluene]
o54	# sumlist
3	# (n)
v42	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase_comp[Liq,toluene]
v43	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase_comp[Vap,toluene]
o16	#-
o0	#+
v44	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase_comp[Liq,toluene]
v45	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase_comp[Vap,toluene]
V46 2 4	#fs.flash.control_volume.properties_in[0.0].vol_mol_phase[Liq]
8 9.781127901946708e-05
9 0.00011559152384714231
n0
V47 0 4	#fs.flash.control_volume.properties_in[0.0].dens_mol_phase[Liq]
o3	# /
n1
v46	#fs.flash.control_volume.properties_in[0.0].vol_mol_phase[Liq]
V48 0 4	#nl(fs.flash.control_volume.properties_in[0.0].enth_mol_phase[Liq])
o3	# /
n1325.0
v47	#fs.flash.control_volume.properties_in[0.0].dens_mol_phase[Liq]
V49 2 4	#fs.flash.control_volume.properties_in[0.0].enth_mol_phase[Liq]
8 49009.843542912
9 12011.358123413333
v48	#nl(fs.flash.control_volume.properties_in[0.0].enth_mol_phase[Liq])
V50 0 4	#fs.flash.control_volume.properties_in[0.0]._enthalpy_flow_term[Liq]
o2	#*
v6	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Liq]
v49	#fs.flash.control_volume.properties_in[0.0].enth_mol_phase[Liq]
V51 2 4	#fs.flash.control_volume.properties_in[0.0].enth_mol_phase[Vap]
10 89242.63511737387
11 58105.096473566504
n0
V52 0 4	#fs.flash.control_volume.properties_in[0.0]._enthalpy_flow_term[Vap]
o2	#*
v7	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Vap]
v51	#fs.flash.control_volume.properties_in[0.0].enth_mol_phase[Vap]
V53 0 4	#fs.flash.control_volume.properties_out[0.0].vol_mol_phase[Liq]
o0	#+
o2	#*
v2	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,benzene]
o3	# /
n1
o2	#*
n1000.0
o3	# /
n1.0162
o5	#^
n0.2655
o0	#+
o5	#^
o0	#+
o2	#*
n-0.0017788529955884446
v12	#fs.flash.control_volume.properties_out[0.0].temperature
n1
n0.28212
n1
o2	#*
v3	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,toluene]
o3	# /
n1
o2	#*
n1000.0
o3	# /
n0.8488
o5	#^
n0.26655
o0	#+
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v12	#fs.flash.control_volume.properties_out[0.0].temperature
n1
n0.2878
n1
V54 0 4	#fs.flash.control_volume.properties_out[0.0].dens_mol_phase[Liq]
o3	# /
n1
v53	#fs.flash.control_volume.properties_out[0.0].vol_mol_phase[Liq]
V55 0 4	#fs.flash.control_volume.properties_out[0.0].enth_mol_phase[Liq]
o54	# sumlist
3	# (n)
o2	#*
v2	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,benzene]
o54	# sumlist
3	# (n)
o2	#*
n0.129
v12	#fs.flash.control_volume.properties_out[0.0].temperature
o2	#*
n0.001
o0	#+
o2	#*
n0.000216
o5	#^
v12	#fs.flash.control_volume.properties_out[0.0].temperature
n3
o2	#*
n-0.085
o5	#^
v12	#fs.flash.control_volume.properties_out[0.0].temperature
n2
n48963.118
o2	#*
v3	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,toluene]
o54	# sumlist
3	# (n)
o2	#*
n0.14
v12	#fs.flash.control_volume.properties_out[0.0].temperature
o2	#*
n0.001
o0	#+
o2	#*
n0.00023166666666666664
o5	#^
v12	#fs.flash.control_volume.properties_out[0.0].temperature
n3
o2	#*
n-0.076
o5	#^
v12	#fs.flash.control_volume.properties_out[0.0].temperature
n2
n11958.585
o3	# /
o0	#+
v13	#fs.flash.control_volume.properties_out[0.0].pressure
n-100000.0
v54	#fs.flash.control_volume.properties_out[0.0].dens_mol_phase[Liq]
V56 0 4	#fs.flash.control_volume.properties_out[0.0]._enthalpy_flow_term[Liq]
o2	#*
v0	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Liq]
v55	#fs.flash.control_volume.properties_out[0.0].enth_mol_phase[Liq]
V57 0 4	#nl(fs.flash.control_volume.properties_out[0.0].enth_mol_phase_comp[Vap,benzene])
o54	# sumlist
3	# (n)
o2	#*
n1.7825e-08
o5	#^
v12	#fs.flash.control_volume.properties_out[0.0].temperature
n4
o2	#*
n-0.00010056666666666667
o5	#^
v12	#fs.flash.control_volume.properties_out[0.0].temperature
n3
o2	#*
n0.23695
o5	#^
v12	#fs.flash.control_volume.properties_out[0.0].temperature
n2
V58 1 4	#fs.flash.control_volume.properties_out[0.0].enth_mol_phase_comp[Vap,benzene]
12 -33.92
o0	#+
v57	#nl(fs.flash.control_volume.properties_out[0.0].enth_mol_phase_comp[Vap,benzene])
n74321.4175
V59 0 4	#nl(fs.flash.control_volume.properties_out[0.0].enth_mol_phase_comp[Vap,toluene])
o54	# sumlist
3	# (n)
o2	#*
n1.22775e-08
o5	#^
v12	#fs.flash.control_volume.properties_out[0.0].temperature
n4
o2	#*
n-9.216666666666667e-05
o5	#^
v12	#fs.flash.control_volume.properties_out[0.0].temperature
n3
o2	#*
n0.25625
o5	#^
v12	#fs.flash.control_volume.properties_out[0.0].temperature
n2
V60 1 4	#fs.flash.control_volume.properties_out[0.0].enth_mol_phase_comp[Vap,toluene]
12 -24.35
o0	#+
v59	#nl(fs.flash.control_volume.properties_out[0.0].enth_mol_phase_comp[Vap,toluene])
n36731.55225000001
V61 0 4	#fs.flash.control_volume.properties_out[0.0].enth_mol_phase[Vap]
o0	#+
o2	#*
v4	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,benzene]
v58	#fs.flash.control_volume.properties_out[0.0].enth_mol_phase_comp[Vap,benzene]
o2	#*
v5	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,toluene]
v60	#fs.flash.control_volume.properties_out[0.0].enth_mol_phase_comp[Vap,toluene]
V62 0 4	#fs.flash.control_volume.properties_out[0.0]._enthalpy_flow_term[Vap]
o2	#*
v1	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Vap]
v61	#fs.flash.control_volume.properties_out[0.0].enth_mol_phase[Vap]
C3	#fs.flash.control_volume.enthalpy_balances[0.0]
o54	# sumlist
3	# (n)
v50	#fs.flash.control_volume.properties_in[0.0]._enthalpy_flow_term[Liq]
v52	#fs.flash.control_volume.properties_in[0.0]._enthalpy_flow_term[Vap]
o16	#-
o0	#+
v56	#fs.flash.control_volume.properties_out[0.0]._enthalpy_flow_term[Liq]
v62	#fs.flash.control_volume.properties_out[0.0]._enthalpy_flow_term[Vap]
C4	#fs.flash.control_volume.properties_in[0.0].component_flow_balances[benzene]
o16	#-
o0	#+
o2	#*
v6	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Liq]
v8	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Liq,benzene]
o2	#*
v7	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Vap]
v10	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Vap,benzene]
C5	#fs.flash.control_volume.properties_in[0.0].component_flow_balances[toluene]
o16	#-
o0	#+
o2	#*
v6	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Liq]
v9	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Liq,toluene]
o2	#*
v7	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Vap]
v11	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Vap,toluene]
C6	#fs.flash.control_volume.properties_in[0.0]._t1_constraint_Vap_Liq
o2	#*
n-0.5
o5	#^
o0	#+
o5	#^
o0	#+
o2	#*
n-1
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n368
n2
n0.0001
n0.5
C7	#fs.flash.control_volume.properties_in[0.0].eq_temperature_bubble[Vap,Liq]
o0	#+
o2	#*
n2445000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.0017787264318747775
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012420366417644966
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
o2	#*
n1.33213
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n1
n1.5
o2	#*
n-2.62863
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n1
n3
o2	#*
n-3.33399
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n1
n6
n-6.98273
o2	#*
n2050000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.001689760054072322
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012311710037174722
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
o2	#*
n1.38091
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n1
n1.5
o2	#*
n-2.83433
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n1
n3
o2	#*
n-2.79168
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n1
n6
n-7.28607
C8	#fs.flash.control_volume.properties_in[0.0].eq_mole_frac_tbub[Vap,Liq,benzene]
o2	#*
n-2445000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.0017787264318747775
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012420366417644966
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
o2	#*
n1.33213
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n1
n1.5
o2	#*
n-2.62863
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n1
n3
o2	#*
n-3.33399
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n1
n6
n-6.98273
C9	#fs.flash.control_volume.properties_in[0.0].eq_mole_frac_tbub[Vap,Liq,toluene]
o2	#*
n-2050000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.001689760054072322
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012311710037174722
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
o2	#*
n1.38091
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n1
n1.5
o2	#*
n-2.83433
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n1
n3
o2	#*
n-2.79168
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v15	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
n1
n6
n-7.28607
C10	#fs.flash.control_volume.properties_in[0.0]._teq_constraint_Vap_Liq
o2	#*
n-0.5
o16	#-
o5	#^
o0	#+
o5	#^
o0	#+
v14	#fs.flash.control_volume.properties_in[0.0]._t1_Vap_Liq
o2	#*
n-1
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n2
n2.5e-07
n0.5
C11	#fs.flash.control_volume.properties_in[0.0].eq_temperature_dew[Vap,Liq]
o2	#*
n101325
o0	#+
o3	# /
n0.5
o2	#*
n4890000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.0017787264318747775
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012420366417644966
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
o2	#*
n1.33213
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n1
n1.5
o2	#*
n-2.62863
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n1
n3
o2	#*
n-3.33399
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n1
n6
n-6.98273
o3	# /
n0.5
o2	#*
n4100000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.001689760054072322
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012311710037174722
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
o2	#*
n1.38091
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n1
n1.5
o2	#*
n-2.83433
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n1
n3
o2	#*
n-2.79168
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n1
n6
n-7.28607
C12	#fs.flash.control_volume.properties_in[0.0].eq_mole_frac_tdew[Vap,Liq,benzene]
o2	#*
v18	#fs.flash.control_volume.properties_in[0.0]._mole_frac_tdew[Vap,Liq,benzene]
o2	#*
n4890000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.0017787264318747775
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012420366417644966
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
o2	#*
n1.33213
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n1
n1.5
o2	#*
n-2.62863
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n1
n3
o2	#*
n-3.33399
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n1
n6
n-6.98273
C13	#fs.flash.control_volume.properties_in[0.0].eq_mole_frac_tdew[Vap,Liq,toluene]
o2	#*
v19	#fs.flash.control_volume.properties_in[0.0]._mole_frac_tdew[Vap,Liq,toluene]
o2	#*
n4100000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.001689760054072322
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012311710037174722
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
o2	#*
n1.38091
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n1
n1.5
o2	#*
n-2.83433
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n1
n3
o2	#*
n-2.79168
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v17	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
n1
n6
n-7.28607
C14	#fs.flash.control_volume.properties_in[0.0].equilibrium_constraint[Vap,Liq,benzene]
o16	#-
o2	#*
v8	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Liq,benzene]
o2	#*
n4890000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.0017787264318747775
v16	#fs.flash.control_volume.properties_in[0.0]._teq[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012420366417644966
v16	#fs.flash.control_volume.properties_in[0.0]._teq[Vap,Liq]
o2	#*
n1.33213
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v16	#fs.flash.control_volume.properties_in[0.0]._teq[Vap,Liq]
n1
n1.5
o2	#*
n-2.62863
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v16	#fs.flash.control_volume.properties_in[0.0]._teq[Vap,Liq]
n1
n3
o2	#*
n-3.33399
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v16	#fs.flash.control_volume.properties_in[0.0]._teq[Vap,Liq]
n1
n6
n-6.98273
C15	#fs.flash.control_volume.properties_in[0.0].equilibrium_constraint[Vap,Liq,toluene]
o16	#-
o2	#*
v9	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Liq,toluene]
o2	#*
n4100000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.001689760054072322
v16	#fs.flash.control_volume.properties_in[0.0]._teq[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012311710037174722
v16	#fs.flash.control_volume.properties_in[0.0]._teq[Vap,Liq]
o2	#*
n1.38091
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v16	#fs.flash.control_volume.properties_in[0.0]._teq[Vap,Liq]
n1
n1.5
o2	#*
n-2.83433
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v16	#fs.flash.control_volume.properties_in[0.0]._teq[Vap,Liq]
n1
n3
o2	#*
n-2.79168
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v16	#fs.flash.control_volume.properties_in[0.0]._teq[Vap,Liq]
n1
n6
n-7.28607
C16	#fs.flash.control_volume.properties_out[0.0].component_flow_balances[benzene]
o0	#+
o2	#*
v22	#fs.flash.control_volume.properties_out[0.0].flow_mol
v20	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[benzene]
o16	#-
o0	#+
o2	#*
v0	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Liq]
v2	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,benzene]
o2	#*
v1	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Vap]
v4	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,benzene]
C17	#fs.flash.control_volume.properties_out[0.0].component_flow_balances[toluene]
o0	#+
o2	#*
v22	#fs.flash.control_volume.properties_out[0.0].flow_mol
v21	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[toluene]
o16	#-
o0	#+
o2	#*
v0	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Liq]
v3	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,toluene]
o2	#*
v1	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Vap]
v5	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,toluene]
C18	#fs.flash.control_volume.properties_out[0.0].phase_fraction_constraint[Liq]
o2	#*
v23	#fs.flash.control_volume.properties_out[0.0].phase_frac[Liq]
v22	#fs.flash.control_volume.properties_out[0.0].flow_mol
C19	#fs.flash.control_volume.properties_out[0.0].phase_fraction_constraint[Vap]
o2	#*
v24	#fs.flash.control_volume.properties_out[0.0].phase_frac[Vap]
v22	#fs.flash.control_volume.properties_out[0.0].flow_mol
C20	#fs.flash.control_volume.properties_out[0.0]._t1_constraint_Vap_Liq
o2	#*
n-0.5
o5	#^
o0	#+
o5	#^
o0	#+
v12	#fs.flash.control_volume.properties_out[0.0].temperature
o2	#*
n-1
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n2
n0.0001
n0.5
C21	#fs.flash.control_volume.properties_out[0.0].eq_temperature_bubble[Vap,Liq]
o0	#+
o2	#*
v20	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[benzene]
o2	#*
n4890000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.0017787264318747775
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012420366417644966
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
o2	#*
n1.33213
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n1
n1.5
o2	#*
n-2.62863
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n1
n3
o2	#*
n-3.33399
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n1
n6
n-6.98273
o2	#*
v21	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[toluene]
o2	#*
n4100000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.001689760054072322
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012311710037174722
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
o2	#*
n1.38091
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n1
n1.5
o2	#*
n-2.83433
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n1
n3
o2	#*
n-2.79168
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n1
n6
n-7.28607
C22	#fs.flash.control_volume.properties_out[0.0].eq_mole_frac_tbub[Vap,Liq,benzene]
o0	#+
o2	#*
v27	#fs.flash.control_volume.properties_out[0.0]._mole_frac_tbub[Vap,Liq,benzene]
v13	#fs.flash.control_volume.properties_out[0.0].pressure
o16	#-
o2	#*
v20	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[benzene]
o2	#*
n4890000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.0017787264318747775
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012420366417644966
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
o2	#*
n1.33213
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n1
n1.5
o2	#*
n-2.62863
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n1
n3
o2	#*
n-3.33399
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n1
n6
n-6.98273
C23	#fs.flash.control_volume.properties_out[0.0].eq_mole_frac_tbub[Vap,Liq,toluene]
o0	#+
o2	#*
v28	#fs.flash.control_volume.properties_out[0.0]._mole_frac_tbub[Vap,Liq,toluene]
v13	#fs.flash.control_volume.properties_out[0.0].pressure
o16	#-
o2	#*
v21	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[toluene]
o2	#*
n4100000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.001689760054072322
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012311710037174722
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
o2	#*
n1.38091
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n1
n1.5
o2	#*
n-2.83433
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n1
n3
o2	#*
n-2.79168
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v26	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
n1
n6
n-7.28607
C24	#fs.flash.control_volume.properties_out[0.0]._teq_constraint_Vap_Liq
o2	#*
n-0.5
o16	#-
o5	#^
o0	#+
o5	#^
o0	#+
v25	#fs.flash.control_volume.properties_out[0.0]._t1_Vap_Liq
o2	#*
n-1
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n2
n2.5e-07
n0.5
C25	#fs.flash.control_volume.properties_out[0.0].eq_temperature_dew[Vap,Liq]
o2	#*
v13	#fs.flash.control_volume.properties_out[0.0].pressure
o0	#+
o3	# /
v20	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[benzene]
o2	#*
n4890000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.0017787264318747775
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012420366417644966
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
o2	#*
n1.33213
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n1
n1.5
o2	#*
n-2.62863
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n1
n3
o2	#*
n-3.33399
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n1
n6
n-6.98273
o3	# /
v21	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[toluene]
o2	#*
n4100000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.001689760054072322
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012311710037174722
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
o2	#*
n1.38091
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n1
n1.5
o2	#*
n-2.83433
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n1
n3
o2	#*
n-2.79168
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n1
n6
n-7.28607
C26	#fs.flash.control_volume.properties_out[0.0].eq_mole_frac_tdew[Vap,Liq,benzene]
o0	#+
o2	#*
v31	#fs.flash.control_volume.properties_out[0.0]._mole_frac_tdew[Vap,Liq,benzene]
o2	#*
n4890000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.0017787264318747775
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012420366417644966
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
o2	#*
n1.33213
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n1
n1.5
o2	#*
n-2.62863
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n1
n3
o2	#*
n-3.33399
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n1
n6
n-6.98273
o16	#-
o2	#*
v20	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[benzene]
v13	#fs.flash.control_volume.properties_out[0.0].pressure
C27	#fs.flash.control_volume.properties_out[0.0].eq_mole_frac_tdew[Vap,Liq,toluene]
o0	#+
o2	#*
v32	#fs.flash.control_volume.properties_out[0.0]._mole_frac_tdew[Vap,Liq,toluene]
o2	#*
n4100000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.001689760054072322
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012311710037174722
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
o2	#*
n1.38091
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n1
n1.5
o2	#*
n-2.83433
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n1
n3
o2	#*
n-2.79168
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v30	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
n1
n6
n-7.28607
o16	#-
o2	#*
v21	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[toluene]
v13	#fs.flash.control_volume.properties_out[0.0].pressure
C28	#fs.flash.control_volume.properties_out[0.0].equilibrium_constraint[Vap,Liq,benzene]
o0	#+
o2	#*
v4	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,benzene]
v13	#fs.flash.control_volume.properties_out[0.0].pressure
o16	#-
o2	#*
v2	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,benzene]
o2	#*
n4890000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.0017787264318747775
v29	#fs.flash.control_volume.properties_out[0.0]._teq[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012420366417644966
v29	#fs.flash.control_volume.properties_out[0.0]._teq[Vap,Liq]
o2	#*
n1.33213
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v29	#fs.flash.control_volume.properties_out[0.0]._teq[Vap,Liq]
n1
n1.5
o2	#*
n-2.62863
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v29	#fs.flash.control_volume.properties_out[0.0]._teq[Vap,Liq]
n1
n3
o2	#*
n-3.33399
o5	#^
o0	#+
o2	#*
n-0.0017787264318747775
v29	#fs.flash.control_volume.properties_out[0.0]._teq[Vap,Liq]
n1
n6
n-6.98273
C29	#fs.flash.control_volume.properties_out[0.0].equilibrium_constraint[Vap,Liq,toluene]
o0	#+
o2	#*
v5	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,toluene]
v13	#fs.flash.control_volume.properties_out[0.0].pressure
o16	#-
o2	#*
v3	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,toluene]
o2	#*
n4100000.0
o44	#exp
o2	#*
o5	#^
o2	#*
n0.001689760054072322
v29	#fs.flash.control_volume.properties_out[0.0]._teq[Vap,Liq]
n-1
o54	# sumlist
5	# (n)
o2	#*
n0.012311710037174722
v29	#fs.flash.control_volume.properties_out[0.0]._teq[Vap,Liq]
o2	#*
n1.38091
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v29	#fs.flash.control_volume.properties_out[0.0]._teq[Vap,Liq]
n1
n1.5
o2	#*
n-2.83433
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v29	#fs.flash.control_volume.properties_out[0.0]._teq[Vap,Liq]
n1
n3
o2	#*
n-2.79168
o5	#^
o0	#+
o2	#*
n-0.001689760054072322
v29	#fs.flash.control_volume.properties_out[0.0]._teq[Vap,Liq]
n1
n6
n-7.28607
C30	#fs.flash.control_volume.pressure_balance[0.0]
n0
C31	#fs.flash.control_volume.properties_in[0.0].total_flow_balance
n0
C32	#fs.flash.control_volume.properties_in[0.0].sum_mole_frac
n0
C33	#fs.flash.control_volume.properties_in[0.0].phase_fraction_constraint[Liq]
n0
C34	#fs.flash.control_volume.properties_in[0.0].phase_fraction_constraint[Vap]
n0
C35	#fs.flash.control_volume.properties_out[0.0].sum_mole_frac_out
n0
C36	#fs.flash.control_volume.properties_out[0.0].total_flow_balance
n0
C37	#fs.flash.control_volume.properties_out[0.0].sum_mole_frac
n0
O0 0	#obj
n0
x34	# initial guess
0 50.0	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Liq]
1 50.0	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Vap]
2 0.5	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,benzene]
3 0.5	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,toluene]
4 0.5	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,benzene]
5 0.5	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,toluene]
6 50.0	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Liq]
7 50.0	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Vap]
8 0.5	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Liq,benzene]
9 0.5	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Liq,toluene]
10 0.5	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Vap,benzene]
11 0.5	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Vap,toluene]
12 300	#fs.flash.control_volume.properties_out[0.0].temperature
13 100000.0	#fs.flash.control_volume.properties_out[0.0].pressure
14 300	#fs.flash.control_volume.properties_in[0.0]._t1_Vap_Liq
16 300	#fs.flash.control_volume.properties_in[0.0]._teq[Vap,Liq]
18 0.5	#fs.flash.control_volume.properties_in[0.0]._mole_frac_tdew[Vap,Liq,benzene]
19 0.5	#fs.flash.control_volume.properties_in[0.0]._mole_frac_tdew[Vap,Liq,toluene]
20 0.5	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[benzene]
21 0.5	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[toluene]
22 100	#fs.flash.control_volume.properties_out[0.0].flow_mol
23 0.5	#fs.flash.control_volume.properties_out[0.0].phase_frac[Liq]
24 0.5	#fs.flash.control_volume.properties_out[0.0].phase_frac[Vap]
25 300	#fs.flash.control_volume.properties_out[0.0]._t1_Vap_Liq
27 0.5	#fs.flash.control_volume.properties_out[0.0]._mole_frac_tbub[Vap,Liq,benzene]
28 0.5	#fs.flash.control_volume.properties_out[0.0]._mole_frac_tbub[Vap,Liq,toluene]
29 300	#fs.flash.control_volume.properties_out[0.0]._teq[Vap,Liq]
31 0.5	#fs.flash.control_volume.properties_out[0.0]._mole_frac_tdew[Vap,Liq,benzene]
32 0.5	#fs.flash.control_volume.properties_out[0.0]._mole_frac_tdew[Vap,Liq,toluene]
33 0.0	#fs.flash.control_volume.heat[0.0]
34 0.5	#fs.flash.control_volume.properties_in[0.0].phase_frac[Liq]
35 0.5	#fs.flash.control_volume.properties_in[0.0].phase_frac[Vap]
36 0.5	#fs.flash.control_volume.properties_in[0.0]._mole_frac_tbub[Vap,Liq,benzene]
37 0.5	#fs.flash.control_volume.properties_in[0.0]._mole_frac_tbub[Vap,Liq,toluene]
r	#38 ranges (rhs's)
2 0.35	#recovery
4 0	#fs.flash.control_volume.material_balances[0.0,benzene]
4 0	#fs.flash.control_volume.material_balances[0.0,toluene]
4 0	#fs.flash.control_volume.enthalpy_balances[0.0]
4 -0.5	#fs.flash.control_volume.properties_in[0.0].component_flow_balances[benzene]
4 -0.5	#fs.flash.control_volume.properties_in[0.0].component_flow_balances[toluene]
4 184.0	#fs.flash.control_volume.properties_in[0.0]._t1_constraint_Vap_Liq
4 101325.0	#fs.flash.control_volume.properties_in[0.0].eq_temperature_bubble[Vap,Liq]
4 0.0	#fs.flash.control_volume.properties_in[0.0].eq_mole_frac_tbub[Vap,Liq,benzene]
4 0.0	#fs.flash.control_volume.properties_in[0.0].eq_mole_frac_tbub[Vap,Liq,toluene]
4 0.0	#fs.flash.control_volume.properties_in[0.0]._teq_constraint_Vap_Liq
4 1	#fs.flash.control_volume.properties_in[0.0].eq_temperature_dew[Vap,Liq]
4 50662.5	#fs.flash.control_volume.properties_in[0.0].eq_mole_frac_tdew[Vap,Liq,benzene]
4 50662.5	#fs.flash.control_volume.properties_in[0.0].eq_mole_frac_tdew[Vap,Liq,toluene]
4 0	#fs.flash.control_volume.properties_in[0.0].equilibrium_constraint[Vap,Liq,benzene]
4 0	#fs.flash.control_volume.properties_in[0.0].equilibrium_constraint[Vap,Liq,toluene]
4 0	#fs.flash.control_volume.properties_out[0.0].component_flow_balances[benzene]
4 0	#fs.flash.control_volume.properties_out[0.0].component_flow_balances[toluene]
4 0	#fs.flash.control_volume.properties_out[0.0].phase_fraction_constraint[Liq]
4 0	#fs.flash.control_volume.properties_out[0.0].phase_fraction_constraint[Vap]
4 0.0	#fs.flash.control_volume.properties_out[0.0]._t1_constraint_Vap_Liq
4 0	#fs.flash.control_volume.properties_out[0.0].eq_temperature_bubble[Vap,Liq]
4 0	#fs.flash.control_volume.properties_out[0.0].eq_mole_frac_tbub[Vap,Liq,benzene]
4 0	#fs.flash.control_volume.properties_out[0.0].eq_mole_frac_tbub[Vap,Liq,toluene]
4 0.0	#fs.flash.control_volume.properties_out[0.0]._teq_constraint_Vap_Liq
4 1	#fs.flash.control_volume.properties_out[0.0].eq_temperature_dew[Vap,Liq]
4 0	#fs.flash.control_volume.properties_out[0.0].eq_mole_frac_tdew[Vap,Liq,benzene]
4 0	#fs.flash.control_volume.properties_out[0.0].eq_mole_frac_tdew[Vap,Liq,toluene]
4 0	#fs.flash.control_volume.properties_out[0.0].equilibrium_constraint[Vap,Liq,benzene]
4 0	#fs.flash.control_volume.properties_out[0.0].equilibrium_constraint[Vap,Liq,toluene]
4 -101325	#fs.flash.control_volume.pressure_balance[0.0]
4 1	#fs.flash.control_volume.properties_in[0.0].total_flow_balance
4 0	#fs.flash.control_volume.properties_in[0.0].sum_mole_frac
4 0	#fs.flash.control_volume.properties_in[0.0].phase_fraction_constraint[Liq]
4 0	#fs.flash.control_volume.properties_in[0.0].phase_fraction_constraint[Vap]
4 1.0	#fs.flash.control_volume.properties_out[0.0].sum_mole_frac_out
4 0	#fs.flash.control_volume.properties_out[0.0].total_flow_balance
4 0	#fs.flash.control_volume.properties_out[0.0].sum_mole_frac
b	#38 bounds (on variables)
0 0 1000	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Liq]
0 0 1000	#fs.flash.control_volume.properties_out[0.0].flow_mol_phase[Vap]
0 1e-20 1.001	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,benzene]
0 1e-20 1.001	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Liq,toluene]
0 1e-20 1.001	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,benzene]
0 1e-20 1.001	#fs.flash.control_volume.properties_out[0.0].mole_frac_phase_comp[Vap,toluene]
0 0 1000	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Liq]
0 0 1000	#fs.flash.control_volume.properties_in[0.0].flow_mol_phase[Vap]
0 1e-20 1.001	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Liq,benzene]
0 1e-20 1.001	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Liq,toluene]
0 1e-20 1.001	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Vap,benzene]
0 1e-20 1.001	#fs.flash.control_volume.properties_in[0.0].mole_frac_phase_comp[Vap,toluene]
0 273.15 450	#fs.flash.control_volume.properties_out[0.0].temperature
0 50000.0 1000000.0	#fs.flash.control_volume.properties_out[0.0].pressure
0 273.15 450	#fs.flash.control_volume.properties_in[0.0]._t1_Vap_Liq
0 273.15 450	#fs.flash.control_volume.properties_in[0.0].temperature_bubble[Vap,Liq]
0 273.15 450	#fs.flash.control_volume.properties_in[0.0]._teq[Vap,Liq]
0 273.15 450	#fs.flash.control_volume.properties_in[0.0].temperature_dew[Vap,Liq]
2 0	#fs.flash.control_volume.properties_in[0.0]._mole_frac_tdew[Vap,Liq,benzene]
2 0	#fs.flash.control_volume.properties_in[0.0]._mole_frac_tdew[Vap,Liq,toluene]
0 1e-20 1.001	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[benzene]
0 1e-20 1.001	#fs.flash.control_volume.properties_out[0.0].mole_frac_comp[toluene]
0 0 1000	#fs.flash.control_volume.properties_out[0.0].flow_mol
2 0	#fs.flash.control_volume.properties_out[0.0].phase_frac[Liq]
2 0	#fs.flash.control_volume.properties_out[0.0].phase_frac[Vap]
0 273.15 450	#fs.flash.control_volume.properties_out[0.0]._t1_Vap_Liq
0 273.15 450	#fs.flash.control_volume.properties_out[0.0].temperature_bubble[Vap,Liq]
2 0	#fs.flash.control_volume.properties_out[0.0]._mole_frac_tbub[Vap,Liq,benzene]
2 0	#fs.flash.control_volume.properties_out[0.0]._mole_frac_tbub[Vap,Liq,toluene]
0 273.15 450	#fs.flash.control_volume.properties_out[0.0]._teq[Vap,Liq]
0 273.15 450	#fs.flash.control_volume.properties_out[0.0].temperature_dew[Vap,Liq]
2 0	#fs.flash.control_volume.properties_out[0.0]._mole_frac_tdew[Vap,Liq,benzene]
2 0	#fs.flash.control_volume.properties_out[0.0]._mole_frac_tdew[Vap,Liq,toluene]
3	#fs.flash.control_volume.heat[0.0]
2 0	#fs.flash.control_volume.properties_in[0.0].phase_frac[Liq]
2 0	#fs.flash.control_volume.properties_in[0.0].phase_frac[Vap]
2 0	#fs.flash.control_volume.properties_in[0.0]._mole_frac_tbub[Vap,Liq,benzene]
2 0	#fs.flash.control_volume.properties_in[0.0]._mole_frac_tbub[Vap,Liq,toluene]
k37	#intermediate Jacobian column lengths
7
15
20
25
31
36
43
50
55
60
65
70
72
82
84
88
91
95
96
97
103
109
114
115
116
118
122
123
124
127
131
132
133
134
135
136
137
J0 2	#recovery
1 0
4 0
J1 8	#fs.flash.control_volume.material_balances[0.0,benzene]
0 0
1 0
2 0
4 0
6 0
7 0
8 0
10 0
J2 8	#fs.flash.control_volume.material_balances[0.0,toluene]
0 0
1 0
3 0
5 0
6 0
7 0
9 0
11 0
J3 15	#fs.flash.control_volume.enthalpy_balances[0.0]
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
33 1
J4 4	#fs.flash.control_volume.properties_in[0.0].component_flow_balances[benzene]
6 0
7 0
8 0
10 0
J5 4	#fs.flash.control_volume.properties_in[0.0].component_flow_balances[toluene]
6 0
7 0
9 0
11 0
J6 2	#fs.flash.control_volume.properties_in[0.0]._t1_constraint_Vap_Liq
14 1
15 -0.5
J7 1	#fs.flash.control_volume.properties_in[0.0].eq_temperature_bubble[Vap,Liq]
15 0
J8 2	#fs.flash.control_volume.properties_in[0.0].eq_mole_frac_tbub[Vap,Liq,benzene]
15 0
36 101325
J9 2	#fs.flash.control_volume.properties_in[0.0].eq_mole_frac_tbub[Vap,Liq,toluene]
15 0
37 101325
J10 3	#fs.flash.control_volume.properties_in[0.0]._teq_constraint_Vap_Liq
14 -0.5
16 1
17 -0.5
J11 1	#fs.flash.control_volume.properties_in[0.0].eq_temperature_dew[Vap,Liq]
17 0
J12 2	#fs.flash.control_volume.properties_in[0.0].eq_mole_frac_tdew[Vap,Liq,benzene]
17 0
18 0
J13 2	#fs.flash.control_volume.properties_in[0.0].eq_mole_frac_tdew[Vap,Liq,toluene]
17 0
19 0
J14 3	#fs.flash.control_volume.properties_in[0.0].equilibrium_constraint[Vap,Liq,benzene]
8 0
10 101325
16 0
J15 3	#fs.flash.control_volume.properties_in[0.0].equilibrium_constraint[Vap,Liq,toluene]
9 0
11 101325
16 0
J16 6	#fs.flash.control_volume.properties_out[0.0].component_flow_balances[benzene]
0 0
1 0
2 0
4 0
20 0
22 0
J17 6	#fs.flash.control_volume.properties_out[0.0].component_flow_balances[toluene]
0 0
1 0
3 0
5 0
21 0
22 0
J18 3	#fs.flash.control_volume.properties_out[0.0].phase_fraction_constraint[Liq]
0 -1
22 0
23 0
J19 3	#fs.flash.control_volume.properties_out[0.0].phase_fraction_constraint[Vap]
1 -1
22 0
24 0
J20 3	#fs.flash.control_volume.properties_out[0.0]._t1_constraint_Vap_Liq
12 -0.5
25 1
26 -0.5
J21 4	#fs.flash.control_volume.properties_out[0.0].eq_temperature_bubble[Vap,Liq]
13 -1
20 0
21 0
26 0
J22 4	#fs.flash.control_volume.properties_out[0.0].eq_mole_frac_tbub[Vap,Liq,benzene]
13 0
20 0
26 0
27 0
J23 4	#fs.flash.control_volume.properties_out[0.0].eq_mole_frac_tbub[Vap,Liq,toluene]
13 0
21 0
26 0
28 0
J24 3	#fs.flash.control_volume.properties_out[0.0]._teq_constraint_Vap_Liq
25 -0.5
29 1
30 -0.5
J25 4	#fs.flash.control_volume.properties_out[0.0].eq_temperature_dew[Vap,Liq]
13 0
20 0
21 0
30 0
J26 4	#fs.flash.control_volume.properties_out[0.0].eq_mole_frac_tdew[Vap,Liq,benzene]
13 0
20 0
30 0
31 0
J27 4	#fs.flash.control_volume.properties_out[0.0].eq_mole_frac_tdew[Vap,Liq,toluene]
13 0
21 0
30 0
32 0
J28 4	#fs.flash.control_volume.properties_out[0.0].equilibrium_constraint[Vap,Liq,benzene]
2 0
4 0
13 0
29 0
J29 4	#fs.flash.control_volume.properties_out[0.0].equilibrium_constraint[Vap,Liq,toluene]
3 0
5 0
13 0
29 0
J30 1	#fs.flash.control_volume.pressure_balance[0.0]
13 -1
J31 2	#fs.flash.control_volume.properties_in[0.0].total_flow_balance
6 1
7 1
J32 4	#fs.flash.control_volume.properties_in[0.0].sum_mole_frac
8 1
9 1
10 -1
11 -1
J33 2	#fs.flash.control_volume.properties_in[0.0].phase_fraction_constraint[Liq]
6 -1
34 1
J34 2	#fs.flash.control_volume.properties_in[0.0].phase_fraction_constraint[Vap]
7 -1
35 1
J35 2	#fs.flash.control_volume.properties_out[0.0].sum_mole_frac_out
20 1
21 1
J36 3	#fs.flash.control_volume.properties_out[0.0].total_flow_balance
0 1
1 1
22 -1
J37 4	#fs.flash.control_volume.properties_out[0.0].sum_mole_frac
2 1
3 1
4 -1
5 -1
G0 1	#obj
33 0.001
