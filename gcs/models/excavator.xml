<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>16</height>
  <width>40</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.9500000000000000e-01</minHitRate>
    <maxFalseAlarm>5.0000000000000000e-01</maxFalseAlarm>
    <weightTrimRate>9.4999999999999996e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode></featureParams>
  <stageNum>14</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.478988886e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 2.847114205e-02</internalNodes>
          <leafValues>
            -4.353859425e-01 5.926800370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -2.292294055e-02</internalNodes>
          <leafValues>
            5.353538394e-01 -4.090138376e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 1.073547639e-02</internalNodes>
          <leafValues>
            -2.273483276e-01 6.390385628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 1.135057583e-02</internalNodes>
          <leafValues>
            -2.354894429e-01 6.282898784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -4.020538181e-03</internalNodes>
          <leafValues>
            3.755135238e-01 -3.428451419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -8.835140616e-04</internalNodes>
          <leafValues>
            5.418078303e-01 -2.396052480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 1.128149452e-03</internalNodes>
          <leafValues>
            -1.433638483e-01 6.252691150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -6.773686502e-03</internalNodes>
          <leafValues>
            5.685432553e-01 -2.100798637e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -2.953035291e-03</internalNodes>
          <leafValues>
            6.105972528e-01 -1.421507150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -1.710411976e-03</internalNodes>
          <leafValues>
            7.169061303e-01 -1.217724532e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.288670063e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 9 -2.521098591e-02</internalNodes>
          <leafValues>
            4.637096822e-01 -4.563491940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 3.396797460e-03</internalNodes>
          <leafValues>
            -4.076615274e-01 4.305199981e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 1.026742999e-02</internalNodes>
          <leafValues>
            -2.029062957e-01 6.448631883e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -3.366967663e-03</internalNodes>
          <leafValues>
            6.038290858e-01 -2.788923383e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 3.078834154e-03</internalNodes>
          <leafValues>
            -1.624986678e-01 6.031901836e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -3.925299272e-03</internalNodes>
          <leafValues>
            4.872030914e-01 -2.423526645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 3.389794379e-03</internalNodes>
          <leafValues>
            -2.735984623e-01 3.635694981e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 1.312205009e-02</internalNodes>
          <leafValues>
            -1.936591417e-01 5.816197991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 1.033579931e-03</internalNodes>
          <leafValues>
            -1.826445758e-01 6.015222669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -1.113699004e-02</internalNodes>
          <leafValues>
            4.602991641e-01 -2.070408463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 6.240663584e-03</internalNodes>
          <leafValues>
            -4.115596712e-01 2.395277470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -4.877721425e-03</internalNodes>
          <leafValues>
            6.412116885e-01 -1.368857771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -4.861999303e-03</internalNodes>
          <leafValues>
            4.867359400e-01 -1.824818850e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.299103022e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 22 3.192614298e-03</internalNodes>
          <leafValues>
            -5.121630430e-01 3.142396212e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 7.090496831e-03</internalNodes>
          <leafValues>
            -4.402230978e-01 3.175794482e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 2.216552384e-02</internalNodes>
          <leafValues>
            -2.396813184e-01 5.301824212e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -8.884608746e-03</internalNodes>
          <leafValues>
            4.677070081e-01 -1.658476293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -1.275421493e-02</internalNodes>
          <leafValues>
            3.791872561e-01 -2.594785690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -1.930444269e-03</internalNodes>
          <leafValues>
            4.476371408e-01 -1.962527633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 3.687424585e-03</internalNodes>
          <leafValues>
            -2.059937418e-01 4.940375984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 2.129199449e-03</internalNodes>
          <leafValues>
            -1.779662967e-01 4.761652052e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 2.787414240e-03</internalNodes>
          <leafValues>
            -1.038497239e-01 5.548716187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -4.714840557e-03</internalNodes>
          <leafValues>
            3.392127752e-01 -2.338659167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 1.964204386e-02</internalNodes>
          <leafValues>
            -1.370849609e-01 4.918638468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 1.041405369e-03</internalNodes>
          <leafValues>
            -2.348540127e-01 2.794824839e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 3.351652995e-03</internalNodes>
          <leafValues>
            -1.836929768e-01 4.545556605e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 2.511963248e-03</internalNodes>
          <leafValues>
            -1.472608596e-01 4.912075698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 2.237691544e-03</internalNodes>
          <leafValues>
            -1.423330605e-01 4.966186881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 1.548956381e-03</internalNodes>
          <leafValues>
            -3.525506556e-01 2.071413845e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 6.879995763e-02</internalNodes>
          <leafValues>
            7.621318847e-02 -7.354158759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 2.134673996e-03</internalNodes>
          <leafValues>
            -1.508041173e-01 4.970176220e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>20</maxWeakCount>
      <stageThreshold>-1.302249789e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 40 -2.749789134e-02</internalNodes>
          <leafValues>
            2.921535969e-01 -4.364089668e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 1.878171973e-02</internalNodes>
          <leafValues>
            -2.883818746e-01 4.326810539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.732674986e-02</internalNodes>
          <leafValues>
            -2.290112227e-01 3.813684583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 2.870253846e-02</internalNodes>
          <leafValues>
            -2.830459476e-01 3.319291472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -7.087195292e-03</internalNodes>
          <leafValues>
            4.919455349e-01 -1.367808878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -3.459862433e-03</internalNodes>
          <leafValues>
            5.040976405e-01 -1.397511810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 2.719227225e-03</internalNodes>
          <leafValues>
            -2.196062505e-01 4.900041223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -8.399678394e-03</internalNodes>
          <leafValues>
            4.059962332e-01 -1.765364558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 1.102852984e-03</internalNodes>
          <leafValues>
            -1.735998988e-01 5.287725925e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -2.443313366e-03</internalNodes>
          <leafValues>
            6.006214023e-01 -6.310006231e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 2.163066901e-02</internalNodes>
          <leafValues>
            -3.795526028e-01 1.867863089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 3.105212934e-03</internalNodes>
          <leafValues>
            -1.736050099e-01 3.926912844e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.099310583e-03</internalNodes>
          <leafValues>
            4.331433177e-01 -1.424535513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -5.117150489e-03</internalNodes>
          <leafValues>
            4.133397937e-01 -1.528382748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -9.632628411e-03</internalNodes>
          <leafValues>
            4.491118193e-01 -1.245905980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -1.684326120e-02</internalNodes>
          <leafValues>
            3.706328571e-01 -1.728423983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -2.084446372e-03</internalNodes>
          <leafValues>
            3.999621570e-01 -1.512291580e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 2.642032690e-03</internalNodes>
          <leafValues>
            -1.494725943e-01 4.142798781e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -4.498701543e-03</internalNodes>
          <leafValues>
            5.635243058e-01 -1.027008668e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -2.687833272e-03</internalNodes>
          <leafValues>
            3.116824031e-01 -1.877035499e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>31</maxWeakCount>
      <stageThreshold>-1.354690194e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 1 -3.318753093e-02</internalNodes>
          <leafValues>
            3.251352608e-01 -3.360447288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 1.228205115e-02</internalNodes>
          <leafValues>
            -3.071988523e-01 3.220461905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 1.843005884e-03</internalNodes>
          <leafValues>
            -3.020193279e-01 2.471886724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -1.134614274e-02</internalNodes>
          <leafValues>
            4.221656621e-01 -1.597929597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -2.773590013e-02</internalNodes>
          <leafValues>
            2.342749089e-01 -3.084756434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -7.202443201e-03</internalNodes>
          <leafValues>
            5.788524151e-01 -1.214186326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -5.901062861e-03</internalNodes>
          <leafValues>
            5.084220171e-01 -1.145344004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -4.107597284e-03</internalNodes>
          <leafValues>
            4.007624388e-01 -1.904377788e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 7.155623753e-03</internalNodes>
          <leafValues>
            -1.246516556e-01 4.523761868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -4.477986135e-03</internalNodes>
          <leafValues>
            3.092321754e-01 -1.978524774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 5.399014335e-03</internalNodes>
          <leafValues>
            -1.305683404e-01 6.363306046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 2.319249790e-03</internalNodes>
          <leafValues>
            -1.607675105e-01 3.410223126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 2.943935338e-03</internalNodes>
          <leafValues>
            -1.374897212e-01 4.191907346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -4.236524925e-03</internalNodes>
          <leafValues>
            5.433235168e-01 -1.302142888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -2.102877945e-03</internalNodes>
          <leafValues>
            3.330752552e-01 -1.711351871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -5.122025497e-03</internalNodes>
          <leafValues>
            3.902536333e-01 -1.629818082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 2.502306737e-02</internalNodes>
          <leafValues>
            -3.064668775e-01 2.105930895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -1.195023954e-01</internalNodes>
          <leafValues>
            -9.006121755e-01 5.924453214e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 1.533856383e-03</internalNodes>
          <leafValues>
            -3.058445156e-01 1.898399591e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -2.203448443e-03</internalNodes>
          <leafValues>
            3.228211999e-01 -1.604458243e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -9.374028444e-02</internalNodes>
          <leafValues>
            -5.753902793e-01 1.077831835e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -6.786979502e-04</internalNodes>
          <leafValues>
            1.889195740e-01 -2.941590250e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 1.854432980e-03</internalNodes>
          <leafValues>
            -1.013151333e-01 4.929138422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -4.417615943e-03</internalNodes>
          <leafValues>
            3.898832798e-01 -1.312947869e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 5.830762163e-02</internalNodes>
          <leafValues>
            7.448621094e-02 -7.989017367e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 1.540608471e-03</internalNodes>
          <leafValues>
            -1.272173375e-01 4.618702233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -2.080633491e-02</internalNodes>
          <leafValues>
            3.654454052e-01 -1.483971626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 6.137425825e-02</internalNodes>
          <leafValues>
            -1.159758642e-01 4.576997161e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -3.037817078e-03</internalNodes>
          <leafValues>
            2.918142378e-01 -1.455770880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -3.673874307e-03</internalNodes>
          <leafValues>
            3.655981421e-01 -1.329277903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -2.597262850e-03</internalNodes>
          <leafValues>
            2.721475363e-01 -1.823688596e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>33</maxWeakCount>
      <stageThreshold>-1.299070716e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 1 -2.040616423e-02</internalNodes>
          <leafValues>
            2.612759173e-01 -4.178037643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 3.275714442e-02</internalNodes>
          <leafValues>
            -1.735777706e-01 5.117129087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 7.910393178e-03</internalNodes>
          <leafValues>
            -2.021997720e-01 2.649762332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 2.740667015e-02</internalNodes>
          <leafValues>
            -1.853202432e-01 3.774207532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -1.910373196e-02</internalNodes>
          <leafValues>
            2.893511057e-01 -2.193356156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 9.330640314e-04</internalNodes>
          <leafValues>
            -1.376449019e-01 4.617992342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 8.476478979e-04</internalNodes>
          <leafValues>
            -1.231731623e-01 5.043154359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 1.057125069e-02</internalNodes>
          <leafValues>
            -1.833505630e-01 2.681923211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -7.207751274e-03</internalNodes>
          <leafValues>
            3.366277218e-01 -1.456313431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -4.157618620e-03</internalNodes>
          <leafValues>
            4.855938852e-01 -1.058041006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 3.957739100e-03</internalNodes>
          <leafValues>
            -1.327500939e-01 4.220244288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 1.037674397e-01</internalNodes>
          <leafValues>
            5.779590085e-02 -8.944749832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 8.262142539e-02</internalNodes>
          <leafValues>
            4.514222220e-02 -7.505652905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -3.292552661e-03</internalNodes>
          <leafValues>
            4.199262261e-01 -1.429253817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -4.501590505e-03</internalNodes>
          <leafValues>
            4.299555719e-01 -8.885262161e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -3.805099521e-03</internalNodes>
          <leafValues>
            1.753121912e-01 -2.836223245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -2.898647077e-02</internalNodes>
          <leafValues>
            5.358111262e-01 -8.761149645e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -6.177555770e-03</internalNodes>
          <leafValues>
            3.495378494e-01 -1.235955432e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -1.915255911e-03</internalNodes>
          <leafValues>
            2.084739208e-01 -2.034662962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 1.873045345e-03</internalNodes>
          <leafValues>
            -2.523509860e-01 2.006510645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 1.508252770e-01</internalNodes>
          <leafValues>
            -1.438800246e-01 3.688655794e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -2.740552835e-02</internalNodes>
          <leafValues>
            2.604778111e-01 -1.880782247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 9.727540426e-03</internalNodes>
          <leafValues>
            -1.033358499e-01 4.989932477e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -3.022900084e-03</internalNodes>
          <leafValues>
            4.234661758e-01 -1.181737408e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 1.278680377e-02</internalNodes>
          <leafValues>
            -1.725063771e-01 2.584196329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 5.217289552e-03</internalNodes>
          <leafValues>
            -1.293298453e-01 3.368587196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -1.307119895e-02</internalNodes>
          <leafValues>
            3.250955641e-01 -1.357514709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 1.548929606e-02</internalNodes>
          <leafValues>
            -2.908260226e-01 1.603736132e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 4.441620840e-04</internalNodes>
          <leafValues>
            -1.332132667e-01 3.478465676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 1.009808108e-02</internalNodes>
          <leafValues>
            -9.719347954e-02 4.201343954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 1.101365499e-02</internalNodes>
          <leafValues>
            -1.837236881e-01 2.409457117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -4.905800335e-03</internalNodes>
          <leafValues>
            5.475046635e-01 -8.775805682e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 2.904231194e-03</internalNodes>
          <leafValues>
            -9.282139689e-02 5.242001414e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>35</maxWeakCount>
      <stageThreshold>-1.272433281e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 16 5.950539839e-03</internalNodes>
          <leafValues>
            -2.920962274e-01 3.031075001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -1.545155048e-02</internalNodes>
          <leafValues>
            3.215417862e-01 -2.683668137e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 1.311062090e-02</internalNodes>
          <leafValues>
            -1.479872763e-01 4.239780903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -1.017066743e-02</internalNodes>
          <leafValues>
            2.900718153e-01 -1.983009130e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -7.495557889e-03</internalNodes>
          <leafValues>
            3.823502064e-01 -1.262682527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 6.623654161e-03</internalNodes>
          <leafValues>
            -1.607404649e-01 4.570934176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 1.129815541e-02</internalNodes>
          <leafValues>
            -3.331569135e-01 1.779088080e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 6.438766140e-03</internalNodes>
          <leafValues>
            -1.094625816e-01 6.307027936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 4.302470945e-03</internalNodes>
          <leafValues>
            -1.084578559e-01 4.639745951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 1.046196790e-03</internalNodes>
          <leafValues>
            -2.222670913e-01 2.155465484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -2.575642243e-02</internalNodes>
          <leafValues>
            3.959006965e-01 -1.354047358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -2.294988371e-03</internalNodes>
          <leafValues>
            2.970918119e-01 -1.426619440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 6.036676466e-03</internalNodes>
          <leafValues>
            -2.277409434e-01 2.015106976e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -4.409025423e-03</internalNodes>
          <leafValues>
            5.143250823e-01 -6.964565068e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 4.908169433e-02</internalNodes>
          <leafValues>
            5.511801690e-02 -7.561168671e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -2.904651687e-02</internalNodes>
          <leafValues>
            2.978975773e-01 -1.508134007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -2.686494030e-03</internalNodes>
          <leafValues>
            2.700882554e-01 -1.491951346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -4.719783552e-03</internalNodes>
          <leafValues>
            3.059599400e-01 -1.455534995e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 3.196022008e-03</internalNodes>
          <leafValues>
            -8.544127643e-02 4.747450948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 4.335923865e-02</internalNodes>
          <leafValues>
            -2.409587801e-01 1.892948449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 8.699120954e-04</internalNodes>
          <leafValues>
            -1.497917026e-01 3.207909167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 3.102152143e-03</internalNodes>
          <leafValues>
            -1.275276095e-01 3.715167344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -9.857009863e-04</internalNodes>
          <leafValues>
            2.446039021e-01 -1.951919049e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 3.960412927e-03</internalNodes>
          <leafValues>
            -1.576700658e-01 2.973549068e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -6.439864635e-02</internalNodes>
          <leafValues>
            -7.729304433e-01 6.240659952e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -4.065439105e-03</internalNodes>
          <leafValues>
            5.541282296e-01 -8.256318420e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 1.162482798e-02</internalNodes>
          <leafValues>
            -9.759630263e-02 3.918772340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 1.216290402e-03</internalNodes>
          <leafValues>
            7.684802264e-02 -5.325513482e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -1.813993044e-02</internalNodes>
          <leafValues>
            4.751680195e-01 -8.797666430e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 5.148364976e-02</internalNodes>
          <leafValues>
            6.818567216e-02 -6.244270802e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 2.315957397e-01</internalNodes>
          <leafValues>
            -1.120962203e-01 3.709812760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 3.920303658e-03</internalNodes>
          <leafValues>
            -1.234442964e-01 3.018574417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 2.656526864e-02</internalNodes>
          <leafValues>
            5.520129576e-02 -8.075971007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 7.906295359e-03</internalNodes>
          <leafValues>
            4.516700283e-02 -6.657915711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -4.877919331e-03</internalNodes>
          <leafValues>
            2.809601128e-01 -1.429384053e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>35</maxWeakCount>
      <stageThreshold>-1.131681085e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 144 2.059467137e-02</internalNodes>
          <leafValues>
            -4.147081077e-01 2.040283531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -4.710175842e-02</internalNodes>
          <leafValues>
            2.486973852e-01 -2.561831772e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -8.014887571e-03</internalNodes>
          <leafValues>
            2.326742709e-01 -2.506346703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 1.764308196e-03</internalNodes>
          <leafValues>
            -2.007023990e-01 2.823073268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 5.383703113e-02</internalNodes>
          <leafValues>
            5.884587392e-02 -7.381073236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 5.119725247e-04</internalNodes>
          <leafValues>
            -1.571343839e-01 3.140182197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -4.160495475e-03</internalNodes>
          <leafValues>
            3.422336280e-01 -1.485719532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 3.986045253e-03</internalNodes>
          <leafValues>
            -1.404715478e-01 4.190335870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -4.821869079e-03</internalNodes>
          <leafValues>
            3.702518344e-01 -1.076183841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -2.411097055e-03</internalNodes>
          <leafValues>
            3.284299970e-01 -1.176446527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 4.998325370e-03</internalNodes>
          <leafValues>
            -1.821822524e-01 2.427978963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 3.038004506e-03</internalNodes>
          <leafValues>
            -9.147186577e-02 4.314992130e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 4.082196858e-03</internalNodes>
          <leafValues>
            -9.241492301e-02 4.799526036e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 3.302467987e-03</internalNodes>
          <leafValues>
            7.241097838e-02 -5.779417753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -1.621472836e-01</internalNodes>
          <leafValues>
            -6.565344930e-01 6.014178321e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 2.964952588e-02</internalNodes>
          <leafValues>
            -8.207916468e-02 6.005351543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -3.262559418e-03</internalNodes>
          <leafValues>
            3.385226130e-01 -1.271115988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 5.297655612e-02</internalNodes>
          <leafValues>
            -1.867553145e-01 2.186723948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 3.535058815e-03</internalNodes>
          <leafValues>
            -1.033115238e-01 4.047206342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -1.095815189e-02</internalNodes>
          <leafValues>
            4.664489329e-01 -9.591048956e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 1.976291835e-02</internalNodes>
          <leafValues>
            -8.934495598e-02 4.612575769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -1.515364624e-03</internalNodes>
          <leafValues>
            2.179432511e-01 -1.846525818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -2.076624148e-02</internalNodes>
          <leafValues>
            -5.672653913e-01 8.194538206e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -6.960618310e-03</internalNodes>
          <leafValues>
            3.618616462e-01 -1.248720214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -1.214007288e-02</internalNodes>
          <leafValues>
            -6.847661734e-01 5.974934250e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 2.441784833e-03</internalNodes>
          <leafValues>
            -1.406464726e-01 2.781183124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 3.718065098e-03</internalNodes>
          <leafValues>
            -1.444115490e-01 2.679242492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 4.705163650e-03</internalNodes>
          <leafValues>
            -1.055495143e-01 3.499159813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -2.173543209e-03</internalNodes>
          <leafValues>
            4.990379214e-01 -6.872546673e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -3.911340144e-03</internalNodes>
          <leafValues>
            -7.035169601e-01 5.582412705e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -4.687017575e-02</internalNodes>
          <leafValues>
            3.717982769e-01 -1.050300002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -5.838923156e-03</internalNodes>
          <leafValues>
            3.655730188e-01 -1.159104481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 9.984923527e-03</internalNodes>
          <leafValues>
            -3.241314888e-01 1.143164933e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -1.526761204e-01</internalNodes>
          <leafValues>
            -9.405337572e-01 3.711792082e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -1.040408947e-02</internalNodes>
          <leafValues>
            2.513252497e-01 -1.642177701e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.205877542e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 173 2.081914106e-03</internalNodes>
          <leafValues>
            -3.975103796e-01 1.713774651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -2.271926962e-02</internalNodes>
          <leafValues>
            3.891703188e-01 -1.822158247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -3.495359793e-03</internalNodes>
          <leafValues>
            3.136267364e-01 -1.595241874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -1.840080693e-02</internalNodes>
          <leafValues>
            2.052191049e-01 -2.108826786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -3.216907382e-03</internalNodes>
          <leafValues>
            3.245219588e-01 -1.472989023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -2.982519194e-02</internalNodes>
          <leafValues>
            1.650094986e-01 -2.755788565e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -3.373471554e-03</internalNodes>
          <leafValues>
            3.634533584e-01 -1.285983771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -2.437034622e-03</internalNodes>
          <leafValues>
            -3.969537616e-01 1.198026314e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 5.020267330e-03</internalNodes>
          <leafValues>
            -1.212933958e-01 4.109194279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -1.732255518e-02</internalNodes>
          <leafValues>
            3.405824900e-01 -1.139484644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 2.139224410e-01</internalNodes>
          <leafValues>
            -9.818037599e-02 4.675375521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 1.373987272e-02</internalNodes>
          <leafValues>
            -1.625481248e-01 2.627229393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -1.306993794e-02</internalNodes>
          <leafValues>
            2.564240992e-01 -1.478224248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -4.633555189e-03</internalNodes>
          <leafValues>
            2.270433307e-01 -1.866373569e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 4.300159402e-03</internalNodes>
          <leafValues>
            -9.466037154e-02 4.035188556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 8.542228024e-04</internalNodes>
          <leafValues>
            -1.249787509e-01 3.350465298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -3.314677626e-03</internalNodes>
          <leafValues>
            2.946373224e-01 -1.611653268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 1.874215901e-01</internalNodes>
          <leafValues>
            5.918943509e-02 -7.170189619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -2.465008991e-03</internalNodes>
          <leafValues>
            2.088105828e-01 -1.906963736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -5.196015351e-03</internalNodes>
          <leafValues>
            4.033222198e-01 -1.036009043e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -2.434385568e-02</internalNodes>
          <leafValues>
            5.111115575e-01 -6.434664875e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 2.238386311e-03</internalNodes>
          <leafValues>
            -1.906350255e-01 2.012123466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -1.998093678e-03</internalNodes>
          <leafValues>
            2.382237315e-01 -1.588107198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -5.920812488e-03</internalNodes>
          <leafValues>
            3.314991295e-01 -1.226380989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 2.714113798e-03</internalNodes>
          <leafValues>
            7.378802449e-02 -4.989894032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -3.840337321e-02</internalNodes>
          <leafValues>
            2.643225193e-01 -1.416561902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 3.061028663e-03</internalNodes>
          <leafValues>
            -1.099181697e-01 3.132134676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -1.459400402e-03</internalNodes>
          <leafValues>
            3.156397939e-01 -1.449954957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -1.196789928e-02</internalNodes>
          <leafValues>
            2.301842719e-01 -1.512005031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 1.660099020e-03</internalNodes>
          <leafValues>
            -2.664727569e-01 1.342565417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 -2.283537015e-02</internalNodes>
          <leafValues>
            4.762372077e-01 -7.832010835e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 3.051394038e-02</internalNodes>
          <leafValues>
            5.651434511e-02 -6.642278433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 1.130233705e-02</internalNodes>
          <leafValues>
            -1.819519550e-01 1.812739372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -3.663362935e-02</internalNodes>
          <leafValues>
            3.602837324e-01 -1.178321019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -4.450714216e-03</internalNodes>
          <leafValues>
            3.079098463e-01 -1.209571734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 -8.661180735e-03</internalNodes>
          <leafValues>
            3.543097973e-01 -1.021084040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 2.100486308e-03</internalNodes>
          <leafValues>
            -8.903399110e-02 3.983648419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 3.200477734e-02</internalNodes>
          <leafValues>
            -1.545005888e-01 2.026615590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -6.812539068e-04</internalNodes>
          <leafValues>
            -5.041732788e-01 6.608658284e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -1.501753628e-01</internalNodes>
          <leafValues>
            -7.128710747e-01 3.964667767e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 2.844950650e-03</internalNodes>
          <leafValues>
            5.010737479e-02 -5.422217250e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.112889409e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 213 -6.443678588e-02</internalNodes>
          <leafValues>
            2.919495702e-01 -3.106295168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 1.504372358e-01</internalNodes>
          <leafValues>
            -1.338261217e-01 4.994108379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 -4.424408544e-03</internalNodes>
          <leafValues>
            3.598742783e-01 -1.216652915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -2.645683475e-03</internalNodes>
          <leafValues>
            2.920752168e-01 -1.503452808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -1.378705166e-02</internalNodes>
          <leafValues>
            2.488297075e-01 -1.772459894e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -8.606071351e-04</internalNodes>
          <leafValues>
            2.212906778e-01 -1.888014674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -3.942051902e-03</internalNodes>
          <leafValues>
            2.665952444e-01 -1.567930281e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 6.769404747e-03</internalNodes>
          <leafValues>
            -8.825562894e-02 5.054227114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -4.397412296e-03</internalNodes>
          <leafValues>
            -4.387679398e-01 9.774110466e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -1.507106470e-03</internalNodes>
          <leafValues>
            2.619946599e-01 -1.499993950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -8.522395976e-03</internalNodes>
          <leafValues>
            3.764648438e-01 -1.056370214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 2.199094743e-03</internalNodes>
          <leafValues>
            -7.406834513e-02 4.475600719e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -5.181666464e-02</internalNodes>
          <leafValues>
            -5.164364576e-01 7.248326391e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 6.889353506e-03</internalNodes>
          <leafValues>
            6.721170247e-02 -4.882239997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 -1.948464289e-02</internalNodes>
          <leafValues>
            -7.749009728e-01 4.417423904e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -6.798893213e-02</internalNodes>
          <leafValues>
            -7.363509536e-01 4.431015253e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 2.756272908e-03</internalNodes>
          <leafValues>
            -2.243953794e-01 1.652167737e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 4.177669995e-03</internalNodes>
          <leafValues>
            -8.219356835e-02 4.913136065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 3.535395022e-03</internalNodes>
          <leafValues>
            -1.070895419e-01 3.184702992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -6.600298453e-03</internalNodes>
          <leafValues>
            2.781527340e-01 -1.263334900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -8.553743362e-02</internalNodes>
          <leafValues>
            -8.515716195e-01 4.877552763e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 8.692115545e-03</internalNodes>
          <leafValues>
            -1.254045367e-01 3.356570005e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 -2.555736573e-03</internalNodes>
          <leafValues>
            1.966641843e-01 -1.899201870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 1.264213817e-03</internalNodes>
          <leafValues>
            8.139739931e-02 -3.857227266e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -3.247656394e-03</internalNodes>
          <leafValues>
            3.041922152e-01 -1.095185876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 3.533493727e-03</internalNodes>
          <leafValues>
            -1.036374867e-01 3.315394223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -1.977198292e-03</internalNodes>
          <leafValues>
            2.726053298e-01 -1.622207910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 2.618933097e-03</internalNodes>
          <leafValues>
            6.686133891e-02 -5.273201466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 -2.322659642e-02</internalNodes>
          <leafValues>
            4.621041119e-01 -7.403965294e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 1.040647924e-02</internalNodes>
          <leafValues>
            -1.253322959e-01 2.481826991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -8.883734699e-04</internalNodes>
          <leafValues>
            -4.797313511e-01 6.988501549e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -3.040296491e-03</internalNodes>
          <leafValues>
            2.197661847e-01 -1.574135572e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 7.716982509e-04</internalNodes>
          <leafValues>
            -1.232456565e-01 2.829254866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -3.886354621e-03</internalNodes>
          <leafValues>
            3.009887338e-01 -1.362273395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -4.065595567e-03</internalNodes>
          <leafValues>
            2.100178003e-01 -1.700176746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 5.658621900e-03</internalNodes>
          <leafValues>
            -9.587004036e-02 3.421390951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 1.960911751e-01</internalNodes>
          <leafValues>
            -8.386090398e-02 4.214605391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 1.730542444e-02</internalNodes>
          <leafValues>
            -1.288835108e-01 3.197233081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 3.648587037e-03</internalNodes>
          <leafValues>
            -8.135897666e-02 4.034661055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 -6.804949045e-02</internalNodes>
          <leafValues>
            8.118693829e-01 -4.118320346e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 2.107004374e-01</internalNodes>
          <leafValues>
            -1.214143112e-01 2.864524722e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>42</maxWeakCount>
      <stageThreshold>-1.153926492e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 250 1.785625517e-02</internalNodes>
          <leafValues>
            -2.597831190e-01 2.932410836e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -1.141732186e-02</internalNodes>
          <leafValues>
            2.190678418e-01 -2.865194380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 4.084600136e-03</internalNodes>
          <leafValues>
            -2.846618593e-01 1.794831753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 1.170294359e-01</internalNodes>
          <leafValues>
            1.238150895e-01 -4.641520083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 4.090394825e-03</internalNodes>
          <leafValues>
            -1.379979253e-01 3.520896435e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -2.408982022e-03</internalNodes>
          <leafValues>
            3.301892877e-01 -2.175547034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -2.177159674e-02</internalNodes>
          <leafValues>
            3.600911200e-01 -8.441154659e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -1.211988181e-01</internalNodes>
          <leafValues>
            -7.380670309e-01 2.563444525e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 1.662288094e-03</internalNodes>
          <leafValues>
            -2.561074495e-01 1.436157227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -2.043648856e-03</internalNodes>
          <leafValues>
            2.208548635e-01 -1.833165288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 -2.891140990e-02</internalNodes>
          <leafValues>
            3.490108252e-01 -1.263092309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 1.468979754e-02</internalNodes>
          <leafValues>
            -7.555343956e-02 4.759094119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 2.827644348e-02</internalNodes>
          <leafValues>
            -1.377781630e-01 2.646819055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 2.357961144e-03</internalNodes>
          <leafValues>
            -1.334971339e-01 3.167930841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -1.443432877e-03</internalNodes>
          <leafValues>
            2.272258848e-01 -1.677080244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 5.128649995e-03</internalNodes>
          <leafValues>
            1.019140780e-01 -4.222798645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 4.068391398e-03</internalNodes>
          <leafValues>
            5.007474497e-02 -5.515885949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -8.094138466e-04</internalNodes>
          <leafValues>
            4.106202722e-01 -9.256439656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 3.003032207e-01</internalNodes>
          <leafValues>
            -6.009934098e-02 4.604111612e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 -3.473616205e-03</internalNodes>
          <leafValues>
            2.621320784e-01 -1.461624950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -2.626966219e-03</internalNodes>
          <leafValues>
            2.013848871e-01 -1.645424366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 2.250209218e-03</internalNodes>
          <leafValues>
            -1.006946266e-01 3.465317488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -1.020151749e-02</internalNodes>
          <leafValues>
            3.535400927e-01 -1.022944972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -2.296588942e-02</internalNodes>
          <leafValues>
            -7.160717845e-01 4.990190268e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -4.147231579e-03</internalNodes>
          <leafValues>
            1.759798825e-01 -1.956064403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -4.566309974e-03</internalNodes>
          <leafValues>
            3.041470945e-01 -1.076404229e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 7.057746872e-03</internalNodes>
          <leafValues>
            -1.115153059e-01 3.971239924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 3.376528155e-03</internalNodes>
          <leafValues>
            -1.232200488e-01 2.751258910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -3.342172597e-03</internalNodes>
          <leafValues>
            -6.218031049e-01 5.947025120e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 1.862970740e-02</internalNodes>
          <leafValues>
            -1.583348513e-01 2.253259271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -2.297770698e-03</internalNodes>
          <leafValues>
            -5.291750431e-01 6.453364342e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 5.751086399e-03</internalNodes>
          <leafValues>
            -1.212282479e-01 2.760257423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 2.279074863e-03</internalNodes>
          <leafValues>
            -1.643868089e-01 2.304027081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -2.630532533e-02</internalNodes>
          <leafValues>
            3.507364094e-01 -9.354478121e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -3.215304110e-03</internalNodes>
          <leafValues>
            1.916273832e-01 -1.822247505e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -2.366523631e-02</internalNodes>
          <leafValues>
            -7.737495899e-01 4.236140475e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 7.968635298e-03</internalNodes>
          <leafValues>
            2.904937044e-02 -8.288583159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -6.328223273e-03</internalNodes>
          <leafValues>
            5.517967343e-01 -6.918960065e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 5.087413592e-04</internalNodes>
          <leafValues>
            -1.152151600e-01 2.931030989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 6.229709834e-03</internalNodes>
          <leafValues>
            -8.713115007e-02 3.825443387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 2.757473849e-03</internalNodes>
          <leafValues>
            -2.108778507e-01 1.557448655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -2.315426100e-04</internalNodes>
          <leafValues>
            -2.354315966e-01 1.490590274e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>45</maxWeakCount>
      <stageThreshold>-9.141734242e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 286 -4.576995969e-02</internalNodes>
          <leafValues>
            4.280373752e-01 -6.564551592e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 -3.478913102e-03</internalNodes>
          <leafValues>
            2.083635181e-01 -2.479516566e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 6.001213565e-03</internalNodes>
          <leafValues>
            -8.694405854e-02 4.869750440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 -7.645621896e-03</internalNodes>
          <leafValues>
            2.717967927e-01 -2.188387960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 2.304870170e-03</internalNodes>
          <leafValues>
            -2.846366763e-01 1.511166841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 1.632310078e-02</internalNodes>
          <leafValues>
            -1.784017980e-01 2.393784076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -1.638507545e-01</internalNodes>
          <leafValues>
            -5.162599087e-01 7.362750918e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 7.182009518e-03</internalNodes>
          <leafValues>
            -2.213853598e-01 1.679688841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 3.811181989e-03</internalNodes>
          <leafValues>
            -1.102342904e-01 3.701817393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 -1.198125817e-02</internalNodes>
          <leafValues>
            3.765853643e-01 -9.375326335e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 4.412587732e-03</internalNodes>
          <leafValues>
            -1.197369024e-01 2.838818431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 4.651088268e-03</internalNodes>
          <leafValues>
            7.799621671e-02 -4.518067539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 -2.444691025e-02</internalNodes>
          <leafValues>
            2.644410133e-01 -1.345554590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 3.788653994e-03</internalNodes>
          <leafValues>
            -3.088203073e-01 1.302239895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 2.396482974e-03</internalNodes>
          <leafValues>
            -1.392193586e-01 2.799248993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -1.307931263e-03</internalNodes>
          <leafValues>
            2.382616401e-01 -1.616211385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 -2.256702259e-02</internalNodes>
          <leafValues>
            3.860965967e-01 -1.145637035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 2.525437158e-03</internalNodes>
          <leafValues>
            -7.347103953e-02 4.656544328e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -3.573632799e-03</internalNodes>
          <leafValues>
            5.233476758e-01 -5.443945155e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 2.348965406e-02</internalNodes>
          <leafValues>
            5.819579959e-02 -6.342653632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -3.035750240e-03</internalNodes>
          <leafValues>
            2.687497735e-01 -1.431865096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.468970673e-03</internalNodes>
          <leafValues>
            2.882848680e-01 -1.197232381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -2.036944777e-02</internalNodes>
          <leafValues>
            -8.188012242e-01 5.048315600e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 3.301488003e-03</internalNodes>
          <leafValues>
            3.513805568e-02 -6.912103295e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -1.330817956e-02</internalNodes>
          <leafValues>
            -7.688863873e-01 3.319452330e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 1.636639535e-01</internalNodes>
          <leafValues>
            3.353144974e-02 -7.746667862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 2.909146994e-02</internalNodes>
          <leafValues>
            3.616889566e-02 -7.504358888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 6.564074755e-02</internalNodes>
          <leafValues>
            2.940494940e-02 -8.203632832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 -5.469794851e-04</internalNodes>
          <leafValues>
            2.415236086e-01 -1.255787611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 5.119068176e-02</internalNodes>
          <leafValues>
            -8.472403139e-02 3.568499982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -3.604697995e-03</internalNodes>
          <leafValues>
            2.345329523e-01 -1.561826617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 1.244040392e-02</internalNodes>
          <leafValues>
            -1.597523838e-01 2.339150012e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 7.089161314e-03</internalNodes>
          <leafValues>
            -6.367385387e-02 4.933629632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -5.425650161e-03</internalNodes>
          <leafValues>
            4.308875799e-01 -7.210258394e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -1.380510977e-03</internalNodes>
          <leafValues>
            2.599773407e-01 -1.183358282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 -2.505025361e-03</internalNodes>
          <leafValues>
            -2.872880399e-01 1.151681915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 -3.039302677e-02</internalNodes>
          <leafValues>
            -7.351518273e-01 3.811879829e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -1.777717844e-02</internalNodes>
          <leafValues>
            -7.216061354e-01 3.504247963e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 -1.486361434e-04</internalNodes>
          <leafValues>
            1.764363945e-01 -1.708991230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -4.792148713e-03</internalNodes>
          <leafValues>
            -4.136900902e-01 7.751215249e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 1.383721130e-03</internalNodes>
          <leafValues>
            -9.239708632e-02 3.471729755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 -1.807856560e-02</internalNodes>
          <leafValues>
            2.506818473e-01 -1.202699095e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 1.646563560e-01</internalNodes>
          <leafValues>
            5.205532536e-02 -6.194734573e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 -8.789932355e-03</internalNodes>
          <leafValues>
            3.322173655e-01 -9.678092599e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -1.996929757e-03</internalNodes>
          <leafValues>
            1.870799065e-01 -1.845560074e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-6.199722290e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 1 -2.790869027e-02</internalNodes>
          <leafValues>
            6.278575063e-01 1.769134253e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 3.860638291e-02</internalNodes>
          <leafValues>
            -5.632262677e-02 6.184862256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -1.741148904e-02</internalNodes>
          <leafValues>
            2.175002545e-01 -2.088288516e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 -2.469990030e-02</internalNodes>
          <leafValues>
            2.512238026e-01 -2.086029798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -2.268053591e-02</internalNodes>
          <leafValues>
            2.922129631e-01 -1.686125249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 5.717989802e-02</internalNodes>
          <leafValues>
            3.284445405e-02 -7.874599695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 4.629360512e-03</internalNodes>
          <leafValues>
            -1.016319692e-01 3.779708147e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 2.507832367e-03</internalNodes>
          <leafValues>
            -1.626132578e-01 3.538604081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 3.674393520e-04</internalNodes>
          <leafValues>
            -2.337298542e-01 1.955700517e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 -5.103568081e-03</internalNodes>
          <leafValues>
            2.671687007e-01 -1.565357149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 -3.062785137e-03</internalNodes>
          <leafValues>
            2.115684599e-01 -2.429061830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 2.368121147e-01</internalNodes>
          <leafValues>
            -8.383132517e-02 5.346513987e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 4.720804840e-02</internalNodes>
          <leafValues>
            -8.695177734e-02 4.174444675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 1.952065974e-01</internalNodes>
          <leafValues>
            -1.123378351e-01 3.547676504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 3.746867925e-02</internalNodes>
          <leafValues>
            1.085675731e-01 -3.662216663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -2.434142679e-02</internalNodes>
          <leafValues>
            -6.145856977e-01 5.829834938e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 3.750801552e-04</internalNodes>
          <leafValues>
            -1.463932544e-01 2.566289008e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 -1.861531287e-02</internalNodes>
          <leafValues>
            4.128555655e-01 -9.821316600e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 3.334195120e-03</internalNodes>
          <leafValues>
            5.222638696e-02 -6.736162305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 2.192399651e-02</internalNodes>
          <leafValues>
            -1.083176807e-01 3.348466754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 -4.099484999e-03</internalNodes>
          <leafValues>
            -3.398164809e-01 1.139120758e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -5.355710629e-03</internalNodes>
          <leafValues>
            -6.355599761e-01 6.308542192e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 -1.124429852e-01</internalNodes>
          <leafValues>
            -5.858976841e-01 6.123934314e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 -3.717903048e-03</internalNodes>
          <leafValues>
            2.391069233e-01 -1.581991762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -5.233833194e-02</internalNodes>
          <leafValues>
            8.503074050e-01 -4.105394706e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 -6.347496808e-02</internalNodes>
          <leafValues>
            -8.357469440e-01 5.137075111e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 3.800619859e-03</internalNodes>
          <leafValues>
            -7.706496119e-02 5.043300390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 8.846830577e-03</internalNodes>
          <leafValues>
            -1.438260525e-01 2.415069193e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 1.338144392e-02</internalNodes>
          <leafValues>
            -1.258425713e-01 2.722125351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 1.613418162e-01</internalNodes>
          <leafValues>
            8.204401284e-02 -5.186042190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 -2.091562450e-01</internalNodes>
          <leafValues>
            -6.766911149e-01 4.083373398e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -8.936293423e-03</internalNodes>
          <leafValues>
            2.940678298e-01 -1.205728874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 -1.018343214e-02</internalNodes>
          <leafValues>
            3.251677752e-01 -9.661518037e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 3.725261986e-02</internalNodes>
          <leafValues>
            -1.515181214e-01 2.221771628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 7.784747519e-03</internalNodes>
          <leafValues>
            -1.527411491e-01 2.331783324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 -9.512253106e-03</internalNodes>
          <leafValues>
            -4.859210849e-01 8.049732447e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 7.820545696e-03</internalNodes>
          <leafValues>
            -1.103097945e-01 3.763017952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 8.788768202e-03</internalNodes>
          <leafValues>
            -2.159125507e-01 2.025153786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 5.738067627e-02</internalNodes>
          <leafValues>
            6.665050983e-02 -6.568790078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -3.450868535e-04</internalNodes>
          <leafValues>
            -4.567652941e-01 6.901021302e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 -3.656042099e-04</internalNodes>
          <leafValues>
            2.469263822e-01 -1.537608355e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>38</maxWeakCount>
      <stageThreshold>-2.809779048e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 362 -4.199622944e-02</internalNodes>
          <leafValues>
            -8.571428657e-01 7.298701406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 2.059264481e-02</internalNodes>
          <leafValues>
            1.581137441e-02 5.794955492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 -2.075537667e-02</internalNodes>
          <leafValues>
            2.367297113e-01 -2.732294798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 2.476812713e-02</internalNodes>
          <leafValues>
            -8.211001754e-02 6.593512297e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 2.857999876e-03</internalNodes>
          <leafValues>
            -2.046536207e-01 2.772327065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 4.133224022e-03</internalNodes>
          <leafValues>
            -1.235990301e-01 4.605746865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 -1.404068619e-02</internalNodes>
          <leafValues>
            2.812019885e-01 -1.898977757e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 -1.220792904e-02</internalNodes>
          <leafValues>
            4.806017876e-01 -1.291434765e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 -5.610826425e-03</internalNodes>
          <leafValues>
            -5.785115957e-01 1.018011048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -1.513459574e-04</internalNodes>
          <leafValues>
            2.039748579e-01 -2.284248769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 2.112041414e-02</internalNodes>
          <leafValues>
            -1.277457625e-01 3.851886988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -3.620028496e-03</internalNodes>
          <leafValues>
            3.175471127e-01 -1.515828669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 4.283323511e-02</internalNodes>
          <leafValues>
            -1.231876314e-01 4.082637727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 9.943020996e-04</internalNodes>
          <leafValues>
            -1.278454065e-01 3.945348561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 2.306607319e-03</internalNodes>
          <leafValues>
            -1.506274641e-01 3.267888725e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 -4.511180799e-03</internalNodes>
          <leafValues>
            2.841882706e-01 -1.577183902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 -4.262561351e-02</internalNodes>
          <leafValues>
            -8.541982174e-01 6.192479655e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -1.460955944e-03</internalNodes>
          <leafValues>
            -4.269115031e-01 1.018299535e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 2.781385090e-03</internalNodes>
          <leafValues>
            -7.268769294e-02 6.950858831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 6.492158864e-03</internalNodes>
          <leafValues>
            -3.376130462e-01 1.341015100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 -5.164316855e-03</internalNodes>
          <leafValues>
            -6.787776351e-01 6.236842647e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 -3.971109632e-03</internalNodes>
          <leafValues>
            3.190041184e-01 -1.361049712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -1.491842233e-02</internalNodes>
          <leafValues>
            4.886116683e-01 -8.822742105e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -1.135717379e-03</internalNodes>
          <leafValues>
            2.904285789e-01 -1.436557621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 1.814067923e-02</internalNodes>
          <leafValues>
            -1.544483900e-01 2.916589379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 -1.879425021e-03</internalNodes>
          <leafValues>
            4.623701274e-01 -8.891418576e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 -2.154243365e-02</internalNodes>
          <leafValues>
            3.622880876e-01 -1.070064306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 3.256078344e-03</internalNodes>
          <leafValues>
            -1.289104372e-01 3.086462915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 9.926443547e-02</internalNodes>
          <leafValues>
            -4.778489470e-02 7.817450166e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 2.126315609e-02</internalNodes>
          <leafValues>
            -1.273701787e-01 3.146957457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 5.296086892e-04</internalNodes>
          <leafValues>
            6.078461930e-02 -7.782238126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 -1.840451499e-03</internalNodes>
          <leafValues>
            5.632024407e-01 -8.138751984e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -3.845356172e-03</internalNodes>
          <leafValues>
            -7.527827621e-01 5.871850625e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 1.149902027e-02</internalNodes>
          <leafValues>
            -9.738958627e-02 4.767115116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 1.141501516e-01</internalNodes>
          <leafValues>
            6.497421116e-02 -7.456885576e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 -5.737621337e-03</internalNodes>
          <leafValues>
            -2.344647497e-01 1.698069423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 5.054395646e-02</internalNodes>
          <leafValues>
            6.409193575e-02 -7.698643804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 1.421973924e-03</internalNodes>
          <leafValues>
            -1.466317326e-01 2.947152853e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>
          4 3 14 8 -1.0</_>
        <_>
          4 3 7 4 2.0</_>
        <_>
          11 7 7 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 12 8 -1.0</_>
        <_>
          16 5 4 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 10 2 -1.0</_>
        <_>
          16 2 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 12 4 -1.0</_>
        <_>
          11 9 6 2 2.0</_>
        <_>
          17 11 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 3 8 8 -1.0</_>
        <_>
          31 3 4 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 2 3 -1.0</_>
        <_>
          17 7 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 6 4 -1.0</_>
        <_>
          3 4 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 10 2 -1.0</_>
        <_>
          11 10 5 1 2.0</_>
        <_>
          16 11 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 4 2 -1.0</_>
        <_>
          17 7 2 1 2.0</_>
        <_>
          19 8 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 12 8 -1.0</_>
        <_>
          15 3 4 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 6 3 -1.0</_>
        <_>
          11 9 3 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 8 4 -1.0</_>
        <_>
          13 10 4 2 2.0</_>
        <_>
          17 12 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 9 3 -1.0</_>
        <_>
          19 8 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 7 5 3 -1.0</_>
        <_>
          21 8 5 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 15 2 -1.0</_>
        <_>
          3 1 15 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 5 6 7 -1.0</_>
        <_>
          37 5 3 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 10 4 -1.0</_>
        <_>
          8 5 5 2 2.0</_>
        <_>
          13 7 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 4 2 -1.0</_>
        <_>
          11 3 2 1 2.0</_>
        <_>
          13 4 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 8 8 -1.0</_>
        <_>
          3 8 4 4 2.0</_>
        <_>
          7 12 4 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 10 11 -1.0</_>
        <_>
          22 3 5 11 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 6 2 -1.0</_>
        <_>
          12 4 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 11 3 -1.0</_>
        <_>
          12 8 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 5 6 -1.0</_>
        <_>
          11 7 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 6 9 -1.0</_>
        <_>
          20 4 3 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 12 6 -1.0</_>
        <_>
          12 9 6 3 2.0</_>
        <_>
          18 12 6 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 10 8 -1.0</_>
        <_>
          0 4 5 4 2.0</_>
        <_>
          5 8 5 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 21 1 -1.0</_>
        <_>
          8 2 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 3 3 -1.0</_>
        <_>
          19 8 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 9 3 -1.0</_>
        <_>
          14 8 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 3 5 -1.0</_>
        <_>
          12 2 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 3 5 -1.0</_>
        <_>
          14 2 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 2 4 6 -1.0</_>
        <_>
          32 5 4 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 8 8 -1.0</_>
        <_>
          9 6 4 4 2.0</_>
        <_>
          13 10 4 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 26 2 -1.0</_>
        <_>
          10 0 13 1 2.0</_>
        <_>
          23 1 13 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 8 3 -1.0</_>
        <_>
          8 2 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 8 3 -1.0</_>
        <_>
          3 4 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 5 3 -1.0</_>
        <_>
          8 1 5 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 12 6 -1.0</_>
        <_>
          24 5 4 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 5 12 9 -1.0</_>
        <_>
          23 5 4 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 3 5 -1.0</_>
        <_>
          16 5 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 15 7 -1.0</_>
        <_>
          15 4 5 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 10 6 -1.0</_>
        <_>
          7 4 5 3 2.0</_>
        <_>
          12 7 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 14 3 -1.0</_>
        <_>
          17 1 7 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 34 6 -1.0</_>
        <_>
          6 8 17 3 2.0</_>
        <_>
          23 11 17 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 6 3 -1.0</_>
        <_>
          15 8 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 3 3 -1.0</_>
        <_>
          17 8 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 12 4 -1.0</_>
        <_>
          5 11 6 2 2.0</_>
        <_>
          11 13 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 2 4 -1.0</_>
        <_>
          13 2 1 2 2.0</_>
        <_>
          14 4 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 3 3 -1.0</_>
        <_>
          10 1 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 18 11 -1.0</_>
        <_>
          22 2 6 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 18 2 -1.0</_>
        <_>
          6 2 9 1 2.0</_>
        <_>
          15 3 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 7 3 -1.0</_>
        <_>
          18 8 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 10 4 -1.0</_>
        <_>
          11 7 5 2 2.0</_>
        <_>
          16 9 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 6 14 -1.0</_>
        <_>
          5 2 2 14 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 6 3 -1.0</_>
        <_>
          20 6 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 5 2 -1.0</_>
        <_>
          10 14 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 4 4 -1.0</_>
        <_>
          14 9 2 2 2.0</_>
        <_>
          16 11 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 16 2 -1.0</_>
        <_>
          9 6 8 1 2.0</_>
        <_>
          17 7 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 5 6 6 -1.0</_>
        <_>
          37 5 3 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 5 6 -1.0</_>
        <_>
          9 12 5 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 24 2 -1.0</_>
        <_>
          8 2 8 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 2 4 -1.0</_>
        <_>
          11 14 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 11 3 -1.0</_>
        <_>
          17 9 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 11 3 -1.0</_>
        <_>
          14 7 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 14 3 -1.0</_>
        <_>
          15 7 14 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 21 2 -1.0</_>
        <_>
          3 2 21 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 2 4 -1.0</_>
        <_>
          10 2 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 8 6 4 -1.0</_>
        <_>
          28 8 3 2 2.0</_>
        <_>
          31 10 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 3 7 -1.0</_>
        <_>
          13 2 1 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 18 2 -1.0</_>
        <_>
          14 6 9 1 2.0</_>
        <_>
          23 7 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 14 9 -1.0</_>
        <_>
          22 1 7 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 11 12 -1.0</_>
        <_>
          4 6 11 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 8 1 -1.0</_>
        <_>
          9 9 4 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 6 3 -1.0</_>
        <_>
          17 7 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 26 5 -1.0</_>
        <_>
          14 6 13 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 29 2 -1.0</_>
        <_>
          6 1 29 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 3 2 -1.0</_>
        <_>
          15 3 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 3 10 -1.0</_>
        <_>
          15 1 1 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 12 6 -1.0</_>
        <_>
          19 6 4 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 2 3 -1.0</_>
        <_>
          12 13 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 18 2 -1.0</_>
        <_>
          10 13 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 7 12 -1.0</_>
        <_>
          5 6 7 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 7 6 -1.0</_>
        <_>
          6 8 7 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 3 12 -1.0</_>
        <_>
          4 3 1 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 3 6 -1.0</_>
        <_>
          7 5 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 6 8 10 -1.0</_>
        <_>
          27 6 4 5 2.0</_>
        <_>
          31 11 4 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 10 4 -1.0</_>
        <_>
          16 2 5 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 28 8 -1.0</_>
        <_>
          10 2 14 4 2.0</_>
        <_>
          24 6 14 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 3 1 -1.0</_>
        <_>
          15 3 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 3 1 -1.0</_>
        <_>
          13 2 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 24 1 -1.0</_>
        <_>
          19 13 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 3 6 -1.0</_>
        <_>
          7 2 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 12 2 -1.0</_>
        <_>
          6 0 6 1 2.0</_>
        <_>
          12 1 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 8 3 -1.0</_>
        <_>
          5 3 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 12 6 -1.0</_>
        <_>
          22 6 6 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 21 6 -1.0</_>
        <_>
          15 6 7 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 5 3 -1.0</_>
        <_>
          16 9 5 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 22 4 -1.0</_>
        <_>
          0 2 22 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 10 6 -1.0</_>
        <_>
          12 0 5 3 2.0</_>
        <_>
          17 3 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 15 3 -1.0</_>
        <_>
          12 7 15 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 6 6 -1.0</_>
        <_>
          5 7 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 4 6 9 -1.0</_>
        <_>
          37 4 3 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 13 15 -1.0</_>
        <_>
          7 6 13 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 12 7 -1.0</_>
        <_>
          14 4 4 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 6 4 -1.0</_>
        <_>
          15 9 3 2 2.0</_>
        <_>
          18 11 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 10 2 -1.0</_>
        <_>
          9 12 5 1 2.0</_>
        <_>
          14 13 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 30 4 -1.0</_>
        <_>
          3 0 15 2 2.0</_>
        <_>
          18 2 15 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 6 5 -1.0</_>
        <_>
          15 10 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 6 12 -1.0</_>
        <_>
          3 0 2 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 10 15 -1.0</_>
        <_>
          22 0 5 15 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 3 1 -1.0</_>
        <_>
          4 6 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 6 11 3 -1.0</_>
        <_>
          22 7 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 6 10 -1.0</_>
        <_>
          8 3 3 5 2.0</_>
        <_>
          11 8 3 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 3 5 -1.0</_>
        <_>
          16 1 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 9 7 -1.0</_>
        <_>
          15 6 3 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 6 8 -1.0</_>
        <_>
          4 2 2 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 15 3 -1.0</_>
        <_>
          17 8 15 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 15 9 -1.0</_>
        <_>
          23 4 5 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 2 11 -1.0</_>
        <_>
          4 2 1 11 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 6 1 -1.0</_>
        <_>
          16 2 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 6 1 -1.0</_>
        <_>
          10 10 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 22 4 -1.0</_>
        <_>
          12 3 11 2 2.0</_>
        <_>
          23 5 11 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 11 3 -1.0</_>
        <_>
          7 1 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 4 8 7 -1.0</_>
        <_>
          36 4 4 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 3 3 -1.0</_>
        <_>
          11 14 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 6 8 -1.0</_>
        <_>
          10 6 3 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 9 10 -1.0</_>
        <_>
          18 4 3 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 12 3 -1.0</_>
        <_>
          14 6 12 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 3 4 -1.0</_>
        <_>
          10 3 1 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 24 6 -1.0</_>
        <_>
          20 0 12 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 3 2 -1.0</_>
        <_>
          12 4 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 6 3 -1.0</_>
        <_>
          8 1 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 2 4 -1.0</_>
        <_>
          7 6 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 7 8 4 -1.0</_>
        <_>
          28 7 4 2 2.0</_>
        <_>
          32 9 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 8 9 -1.0</_>
        <_>
          3 7 8 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 6 2 -1.0</_>
        <_>
          10 13 3 1 2.0</_>
        <_>
          13 14 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 20 3 -1.0</_>
        <_>
          13 9 20 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 14 3 2 -1.0</_>
        <_>
          34 15 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 13 6 -1.0</_>
        <_>
          3 9 13 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 29 14 -1.0</_>
        <_>
          3 7 29 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 10 2 -1.0</_>
        <_>
          10 9 5 1 2.0</_>
        <_>
          15 10 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 0 6 14 -1.0</_>
        <_>
          26 0 2 14 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 2 9 -1.0</_>
        <_>
          0 6 2 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 4 4 -1.0</_>
        <_>
          3 6 2 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 14 10 -1.0</_>
        <_>
          4 2 7 5 2.0</_>
        <_>
          11 7 7 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 12 9 -1.0</_>
        <_>
          16 4 4 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 10 2 -1.0</_>
        <_>
          7 15 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 9 9 -1.0</_>
        <_>
          21 4 3 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 1 3 -1.0</_>
        <_>
          7 5 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 4 4 -1.0</_>
        <_>
          13 2 2 2 2.0</_>
        <_>
          15 4 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 6 1 -1.0</_>
        <_>
          13 4 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 38 2 -1.0</_>
        <_>
          1 0 19 1 2.0</_>
        <_>
          20 1 19 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 6 3 -1.0</_>
        <_>
          5 2 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 0 16 2 -1.0</_>
        <_>
          23 1 16 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 24 6 -1.0</_>
        <_>
          16 6 8 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 14 4 -1.0</_>
        <_>
          10 12 7 2 2.0</_>
        <_>
          17 14 7 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 10 13 -1.0</_>
        <_>
          20 1 5 13 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 6 3 -1.0</_>
        <_>
          4 4 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 6 8 -1.0</_>
        <_>
          15 7 3 4 2.0</_>
        <_>
          18 11 3 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 4 6 -1.0</_>
        <_>
          7 8 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 13 4 -1.0</_>
        <_>
          3 8 13 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 16 3 -1.0</_>
        <_>
          8 11 16 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 9 1 -1.0</_>
        <_>
          7 8 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 8 -1.0</_>
        <_>
          13 0 1 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 9 3 -1.0</_>
        <_>
          15 12 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 16 2 -1.0</_>
        <_>
          6 1 8 1 2.0</_>
        <_>
          14 2 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 4 2 -1.0</_>
        <_>
          11 1 2 1 2.0</_>
        <_>
          13 2 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 2 3 10 -1.0</_>
        <_>
          26 2 1 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 14 6 -1.0</_>
        <_>
          6 13 14 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 16 2 -1.0</_>
        <_>
          15 5 8 1 2.0</_>
        <_>
          23 6 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 8 14 -1.0</_>
        <_>
          21 2 4 14 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 15 6 -1.0</_>
        <_>
          14 5 5 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 3 12 6 -1.0</_>
        <_>
          25 3 6 3 2.0</_>
        <_>
          31 6 6 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 6 4 -1.0</_>
        <_>
          11 8 3 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 10 6 -1.0</_>
        <_>
          8 0 5 3 2.0</_>
        <_>
          13 3 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 3 4 -1.0</_>
        <_>
          16 10 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 5 15 6 -1.0</_>
        <_>
          30 5 5 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 18 10 -1.0</_>
        <_>
          14 1 6 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 3 3 -1.0</_>
        <_>
          10 13 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 12 2 4 -1.0</_>
        <_>
          20 14 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 7 3 -1.0</_>
        <_>
          6 13 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 24 1 -1.0</_>
        <_>
          9 12 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 24 10 -1.0</_>
        <_>
          8 4 8 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 8 7 -1.0</_>
        <_>
          16 0 4 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 4 8 8 -1.0</_>
        <_>
          33 4 4 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 24 2 -1.0</_>
        <_>
          3 1 24 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 11 3 -1.0</_>
        <_>
          3 2 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 1 2 -1.0</_>
        <_>
          18 8 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 17 3 -1.0</_>
        <_>
          5 9 17 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 36 6 -1.0</_>
        <_>
          16 5 12 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 4 6 -1.0</_>
        <_>
          6 7 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 2 -1.0</_>
        <_>
          2 6 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 3 6 -1.0</_>
        <_>
          14 13 3 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 19 2 -1.0</_>
        <_>
          1 14 19 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 6 3 -1.0</_>
        <_>
          18 8 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 22 3 -1.0</_>
        <_>
          5 10 22 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 13 6 3 -1.0</_>
        <_>
          32 14 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 6 15 -1.0</_>
        <_>
          4 1 3 15 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 8 3 -1.0</_>
        <_>
          6 4 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 3 3 -1.0</_>
        <_>
          9 4 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 6 12 -1.0</_>
        <_>
          17 3 2 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 3 6 -1.0</_>
        <_>
          13 8 3 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 12 6 -1.0</_>
        <_>
          7 5 6 3 2.0</_>
        <_>
          13 8 6 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 13 4 -1.0</_>
        <_>
          2 8 13 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 6 10 -1.0</_>
        <_>
          18 0 3 10 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 15 4 -1.0</_>
        <_>
          17 2 5 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 9 3 -1.0</_>
        <_>
          13 7 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 18 3 -1.0</_>
        <_>
          5 5 18 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 2 4 -1.0</_>
        <_>
          14 3 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 28 8 -1.0</_>
        <_>
          10 8 14 4 2.0</_>
        <_>
          24 12 14 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 9 2 2 -1.0</_>
        <_>
          22 9 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 18 6 -1.0</_>
        <_>
          15 7 6 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 1 6 -1.0</_>
        <_>
          2 6 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 15 9 -1.0</_>
        <_>
          15 3 5 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 13 12 -1.0</_>
        <_>
          11 7 13 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 6 3 -1.0</_>
        <_>
          8 2 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 3 6 -1.0</_>
        <_>
          4 6 1 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 6 8 10 -1.0</_>
        <_>
          32 6 4 5 2.0</_>
        <_>
          36 11 4 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 1 6 -1.0</_>
        <_>
          7 7 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 17 2 -1.0</_>
        <_>
          2 4 17 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 6 3 -1.0</_>
        <_>
          8 12 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 10 -1.0</_>
        <_>
          0 6 1 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 4 3 -1.0</_>
        <_>
          7 12 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 6 3 -1.0</_>
        <_>
          14 1 2 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 12 3 -1.0</_>
        <_>
          4 9 4 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 6 4 6 -1.0</_>
        <_>
          36 8 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 3 6 11 -1.0</_>
        <_>
          27 3 2 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 9 8 -1.0</_>
        <_>
          8 7 3 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 6 4 -1.0</_>
        <_>
          12 9 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 3 8 -1.0</_>
        <_>
          14 1 1 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 18 3 -1.0</_>
        <_>
          14 8 18 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 14 9 -1.0</_>
        <_>
          4 7 14 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 7 16 3 -1.0</_>
        <_>
          20 8 16 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 20 2 -1.0</_>
        <_>
          5 1 20 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 14 3 2 -1.0</_>
        <_>
          22 15 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 6 3 -1.0</_>
        <_>
          8 14 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 3 3 -1.0</_>
        <_>
          19 7 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 1 -1.0</_>
        <_>
          5 0 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 12 2 -1.0</_>
        <_>
          12 12 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 4 14 -1.0</_>
        <_>
          10 2 2 7 2.0</_>
        <_>
          12 9 2 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 14 2 2 -1.0</_>
        <_>
          23 15 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 5 6 -1.0</_>
        <_>
          7 7 5 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 12 3 -1.0</_>
        <_>
          2 13 12 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 7 6 -1.0</_>
        <_>
          5 10 7 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 18 2 -1.0</_>
        <_>
          16 7 9 1 2.0</_>
        <_>
          25 8 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 14 16 -1.0</_>
        <_>
          7 8 14 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 1 8 14 -1.0</_>
        <_>
          30 1 4 7 2.0</_>
        <_>
          34 8 4 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 3 3 -1.0</_>
        <_>
          11 11 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 5 8 -1.0</_>
        <_>
          12 10 5 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 26 13 -1.0</_>
        <_>
          19 1 13 13 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 9 4 -1.0</_>
        <_>
          12 8 3 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 5 12 6 -1.0</_>
        <_>
          29 5 6 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 6 4 -1.0</_>
        <_>
          12 7 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 36 5 -1.0</_>
        <_>
          15 7 12 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 7 3 -1.0</_>
        <_>
          4 3 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 11 3 -1.0</_>
        <_>
          2 3 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 4 7 6 -1.0</_>
        <_>
          29 7 7 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 12 8 -1.0</_>
        <_>
          6 7 4 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 3 4 -1.0</_>
        <_>
          8 5 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 12 6 -1.0</_>
        <_>
          8 2 6 3 2.0</_>
        <_>
          14 5 6 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 6 8 -1.0</_>
        <_>
          12 3 3 4 2.0</_>
        <_>
          15 7 3 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 8 10 -1.0</_>
        <_>
          18 3 4 10 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 3 7 -1.0</_>
        <_>
          5 5 1 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 3 7 -1.0</_>
        <_>
          5 4 1 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 6 -1.0</_>
        <_>
          0 9 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 2 11 2 -1.0</_>
        <_>
          28 3 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 2 2 -1.0</_>
        <_>
          16 4 1 1 2.0</_>
        <_>
          17 5 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 33 15 -1.0</_>
        <_>
          5 6 33 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 20 2 -1.0</_>
        <_>
          16 4 10 1 2.0</_>
        <_>
          26 5 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 34 2 -1.0</_>
        <_>
          2 14 17 1 2.0</_>
        <_>
          19 15 17 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 1 6 -1.0</_>
        <_>
          10 12 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 20 3 -1.0</_>
        <_>
          7 12 20 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 22 3 -1.0</_>
        <_>
          18 3 22 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 2 -1.0</_>
        <_>
          2 1 18 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 7 3 -1.0</_>
        <_>
          19 7 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 4 -1.0</_>
        <_>
          16 0 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 8 6 2 -1.0</_>
        <_>
          24 8 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 14 6 -1.0</_>
        <_>
          9 10 7 3 2.0</_>
        <_>
          16 13 7 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 13 6 2 -1.0</_>
        <_>
          31 14 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 6 4 -1.0</_>
        <_>
          14 8 3 2 2.0</_>
        <_>
          17 10 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 9 4 -1.0</_>
        <_>
          8 10 9 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 6 12 -1.0</_>
        <_>
          3 3 2 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 5 4 -1.0</_>
        <_>
          5 6 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 3 6 3 -1.0</_>
        <_>
          34 4 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 3 1 -1.0</_>
        <_>
          12 3 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 2 1 -1.0</_>
        <_>
          14 10 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 12 10 -1.0</_>
        <_>
          15 3 6 10 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 3 6 -1.0</_>
        <_>
          6 7 3 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 27 3 -1.0</_>
        <_>
          6 8 27 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 9 6 -1.0</_>
        <_>
          8 7 9 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 6 9 -1.0</_>
        <_>
          19 5 3 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 33 7 -1.0</_>
        <_>
          14 5 11 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 4 12 9 -1.0</_>
        <_>
          26 4 4 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 9 1 -1.0</_>
        <_>
          15 11 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 10 -1.0</_>
        <_>
          2 2 2 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 10 2 -1.0</_>
        <_>
          7 14 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 2 6 -1.0</_>
        <_>
          0 13 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 36 4 -1.0</_>
        <_>
          3 3 18 2 2.0</_>
        <_>
          21 5 18 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 12 8 -1.0</_>
        <_>
          22 5 4 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 8 3 -1.0</_>
        <_>
          3 3 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 10 6 -1.0</_>
        <_>
          11 6 5 3 2.0</_>
        <_>
          16 9 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 8 4 -1.0</_>
        <_>
          7 9 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 11 3 -1.0</_>
        <_>
          9 7 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 27 3 -1.0</_>
        <_>
          13 1 27 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 2 4 -1.0</_>
        <_>
          0 5 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 9 1 -1.0</_>
        <_>
          8 8 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 12 12 -1.0</_>
        <_>
          9 2 4 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 8 6 6 -1.0</_>
        <_>
          33 10 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 1 9 15 -1.0</_>
        <_>
          27 1 3 15 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 4 2 4 -1.0</_>
        <_>
          30 4 1 2 2.0</_>
        <_>
          31 6 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 12 5 -1.0</_>
        <_>
          7 7 6 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 32 4 -1.0</_>
        <_>
          8 1 16 2 2.0</_>
        <_>
          24 3 16 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 3 10 -1.0</_>
        <_>
          3 1 1 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 4 3 -1.0</_>
        <_>
          7 11 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 26 1 -1.0</_>
        <_>
          20 15 13 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 10 4 -1.0</_>
        <_>
          2 8 10 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 4 3 6 -1.0</_>
        <_>
          36 6 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 2 3 -1.0</_>
        <_>
          8 10 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 14 1 -1.0</_>
        <_>
          17 0 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 2 4 -1.0</_>
        <_>
          13 0 1 2 2.0</_>
        <_>
          14 2 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 29 4 -1.0</_>
        <_>
          4 12 29 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 18 3 -1.0</_>
        <_>
          8 10 18 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 16 4 -1.0</_>
        <_>
          5 5 8 2 2.0</_>
        <_>
          13 7 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 4 12 8 -1.0</_>
        <_>
          30 4 6 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 19 6 -1.0</_>
        <_>
          18 7 19 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 10 8 -1.0</_>
        <_>
          3 8 5 4 2.0</_>
        <_>
          8 12 5 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 9 11 -1.0</_>
        <_>
          23 5 3 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 6 3 -1.0</_>
        <_>
          10 12 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 7 2 -1.0</_>
        <_>
          8 13 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 6 4 -1.0</_>
        <_>
          9 9 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 9 6 -1.0</_>
        <_>
          2 5 9 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 4 6 -1.0</_>
        <_>
          6 8 4 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 39 10 -1.0</_>
        <_>
          0 6 39 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 30 4 -1.0</_>
        <_>
          2 10 15 2 2.0</_>
        <_>
          17 12 15 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 20 14 -1.0</_>
        <_>
          18 1 10 14 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 34 2 -1.0</_>
        <_>
          17 8 17 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 9 2 -1.0</_>
        <_>
          6 9 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 1 3 -1.0</_>
        <_>
          13 1 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 10 4 -1.0</_>
        <_>
          9 1 5 2 2.0</_>
        <_>
          14 3 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 1 2 8 -1.0</_>
        <_>
          27 1 1 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 16 4 -1.0</_>
        <_>
          11 11 8 2 2.0</_>
        <_>
          19 13 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 15 -1.0</_>
        <_>
          0 5 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 2 6 -1.0</_>
        <_>
          0 11 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 30 5 -1.0</_>
        <_>
          15 7 15 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 28 2 -1.0</_>
        <_>
          3 5 14 1 2.0</_>
        <_>
          17 6 14 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 4 6 -1.0</_>
        <_>
          10 11 4 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 9 9 -1.0</_>
        <_>
          10 4 3 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 6 2 -1.0</_>
        <_>
          9 14 3 1 2.0</_>
        <_>
          12 15 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 9 3 -1.0</_>
        <_>
          13 10 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 8 5 -1.0</_>
        <_>
          18 9 4 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 30 6 -1.0</_>
        <_>
          20 10 10 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 18 8 -1.0</_>
        <_>
          13 2 6 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 12 1 -1.0</_>
        <_>
          14 2 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 6 8 -1.0</_>
        <_>
          9 1 3 4 2.0</_>
        <_>
          12 5 3 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 14 10 -1.0</_>
        <_>
          5 1 7 5 2.0</_>
        <_>
          12 6 7 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 5 9 7 -1.0</_>
        <_>
          27 5 3 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 8 9 7 -1.0</_>
        <_>
          22 8 3 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 4 9 9 -1.0</_>
        <_>
          31 4 3 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 5 8 11 -1.0</_>
        <_>
          36 5 4 11 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 0 6 13 -1.0</_>
        <_>
          37 0 3 13 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 2 -1.0</_>
        <_>
          0 1 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 3 3 -1.0</_>
        <_>
          10 6 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 8 6 -1.0</_>
        <_>
          0 9 8 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 12 6 -1.0</_>
        <_>
          2 3 12 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 12 5 -1.0</_>
        <_>
          16 8 4 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 3 6 -1.0</_>
        <_>
          18 7 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 18 1 -1.0</_>
        <_>
          16 13 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 3 3 -1.0</_>
        <_>
          17 9 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 3 8 6 -1.0</_>
        <_>
          29 6 8 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 9 -1.0</_>
        <_>
          2 1 2 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 11 6 5 -1.0</_>
        <_>
          25 11 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 3 3 -1.0</_>
        <_>
          7 9 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 2 10 12 -1.0</_>
        <_>
          25 2 5 6 2.0</_>
        <_>
          30 8 5 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 22 2 -1.0</_>
        <_>
          6 13 11 1 2.0</_>
        <_>
          17 14 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 8 9 -1.0</_>
        <_>
          10 10 8 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 1 3 -1.0</_>
        <_>
          17 7 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 11 2 -1.0</_>
        <_>
          3 12 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 21 3 -1.0</_>
        <_>
          0 12 21 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 12 2 -1.0</_>
        <_>
          6 8 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 6 1 -1.0</_>
        <_>
          16 15 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 3 2 -1.0</_>
        <_>
          16 3 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 8 7 -1.0</_>
        <_>
          20 2 4 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 6 1 -1.0</_>
        <_>
          10 8 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 3 11 -1.0</_>
        <_>
          5 5 1 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 5 8 6 -1.0</_>
        <_>
          26 5 4 3 2.0</_>
        <_>
          30 8 4 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 3 4 4 -1.0</_>
        <_>
          30 3 2 2 2.0</_>
        <_>
          32 5 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 6 14 -1.0</_>
        <_>
          10 0 3 7 2.0</_>
        <_>
          13 7 3 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 6 2 -1.0</_>
        <_>
          14 11 3 1 2.0</_>
        <_>
          17 12 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 5 9 11 -1.0</_>
        <_>
          30 5 3 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 0 6 11 -1.0</_>
        <_>
          31 0 2 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 6 10 -1.0</_>
        <_>
          9 7 6 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 10 6 -1.0</_>
        <_>
          12 8 5 3 2.0</_>
        <_>
          17 11 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 2 1 -1.0</_>
        <_>
          1 9 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 3 1 -1.0</_>
        <_>
          16 5 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 2 3 -1.0</_>
        <_>
          9 9 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 9 3 -1.0</_>
        <_>
          12 9 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 10 14 -1.0</_>
        <_>
          7 1 5 7 2.0</_>
        <_>
          12 8 5 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 8 6 -1.0</_>
        <_>
          8 10 8 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 4 3 -1.0</_>
        <_>
          7 3 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
