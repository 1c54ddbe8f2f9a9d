/**
 * Lekcja po polsku, w terminologii wykładu (kwaternion, czysty kwaternion, kwaternion
 * sprzężony, norma, kwaternion znormalizowany, kwaternion odwrotny, obrót, macierz obrotu,
 * złożenie obrotów). The shape is `LessonText` from ./en.ts; the compiler checks parity.
 */
import type { LessonText } from "./en";

export const pl = {
  chrome: {
    siteName: "Kwaterniony",
    pageTitle: "Kwaterniony i obroty w 3D: interaktywna lekcja",
    description:
      "Interaktywna lekcja o kwaternionach i obrotach w 3D według wykładu „Kwaterniony” (Grafika czasu rzeczywistego, Uniwersytet Śląski): wszystkie wzory, intuicje i ilustracje do samodzielnego sprawdzania.",
    heading: "Kwaterniony i obroty w 3D",
    lead: "Interaktywna lekcja według wykładu *Kwaterniony* z przedmiotu *Grafika czasu rzeczywistego* na Uniwersytecie Śląskim (autor wykładu: Krzysztof Gdawiec). Przy każdym zagadnieniu znajdziesz wzór zapisany tak jak na slajdach, wyjaśnienie, dlaczego jest poprawny, oraz ilustrację, na której można go wypróbować. Wektory zapisujemy pogrubioną czcionką.",
    skipLink: "Przejdź do treści lekcji",
    tocHeading: "Spis treści",
    languageNav: "Wybór języka",
    languageName: "Polski",
    beyondLecture: "Poza wykładem",
    sectionLink: "Odnośnik do tej sekcji:",
    wideFormula: "Szeroki wzór: przewiń w bok, aby zobaczyć całość",
    withoutScript:
      "Bez JavaScriptu strona pokazuje cały tekst, wszystkie wzory i treść każdego zadania. Ilustracje interaktywne, sprawdzanie odpowiedzi, rozwiązania krok po kroku i nowe zadania wymagają JavaScriptu; tekst i wzory obok każdej ilustracji wyjaśniają to samo, a zadania można rozwiązać na kartce.",
    figureNeedsScript: "Ilustracja interaktywna: wymaga JavaScriptu.",
    figureLoading: "Ilustracja interaktywna wczyta się, gdy do niej przewiniesz.",
    figureNeedsWebGL:
      "Ta trójwymiarowa ilustracja wymaga WebGL, którego ta przeglądarka nie udostępnia. Tekst i wzory obok wyjaśniają to samo.",
    credit:
      "Źródło: wykład *Kwaterniony* z przedmiotu *Grafika czasu rzeczywistego*, autor: Krzysztof Gdawiec, Uniwersytet Śląski. Wyjaśnienia wykraczające poza slajdy, sekcje oznaczone jako *Poza wykładem* i ilustracje pochodzą od autorów tej strony, którzy odpowiadają też za ewentualne błędy.",
  },
  sections: {
    history: {
      title: "Skąd się wzięły kwaterniony",
      paragraphs: {
        intro:
          "Liczby zespolone zamieniają obrót na płaszczyźnie w mnożenie. Zapiszmy punkt $(x, y)$ jako $x + iy$ i pomnóżmy go przez $\\cos\\theta + i\\sin\\theta$: wynikiem jest ten punkt obrócony wokół początku układu o kąt $\\theta$.",
        search:
          "W XIX wieku próbowano znaleźć uogólnienie tego obrotu 2D na przypadek 3D: liczby o trzech składowych, których mnożenie obracałoby przestrzeń. William Rowan Hamilton szukał ich latami. **16 października 1843 roku**, podczas spaceru z żoną wzdłuż Kanału Królewskiego w Dublinie, wpadł na pomysł, jak to zrobić: nowe liczby potrzebują *czterech* składowych, a ich mnożenie nie może być przemienne. Reguły wyrył w kamieniu mostu Broom Bridge, a swój twór nazwał *kwaternionami*.",
        today:
          "Dziś kwaterniony są standardowym narzędziem grafiki 3D, gier i robotyki: cztery liczby opisują dowolną orientację, złożenie dwóch obrotów to jedno mnożenie, a płynna animacja między orientacjami jest prosta. Lekcja idzie krok po kroku za wykładem; sekcje oznaczone jako *Poza wykładem* dodają to, czego na slajdach nie ma.",
      },
    },
    definition: {
      title: "Definicja",
      paragraphs: {
        form: "Hamilton zdefiniował **kwaternion** jako liczbę postaci",
        rules:
          "gdzie $s, a, b, c$ są liczbami rzeczywistymi, a $i$, $j$, $k$ to trzy nowe jednostki, różne od siebie i od liczb rzeczywistych. Wszystkie reguły mnożenia wynikają z jednego ciągu równości:",
        set: "Wszystkie kwaterniony tworzą zbiór $\\mathbb{H}$, oznaczony tak od nazwiska Hamiltona. Każda z jednostek $i$, $j$, $k$ zachowuje się jak jednostka urojona liczb zespolonych ($i^2 = -1$), więc liczby zespolone $s + ia$ mieszczą się w $\\mathbb{H}$. Nowe jest to, jak jednostki mnożą się *między sobą*: o tym mówi następna sekcja.",
      },
    },
    units: {
      title: "Iloczyny jednostek",
      paragraphs: {
        rules: "Z równości $i^2 = j^2 = k^2 = ijk = -1$ wynika sześć iloczynów dwóch różnych jednostek:",
        derive: "Na przykład: mnożymy $ijk = -1$ z prawej strony przez $k$ i korzystamy z $k^2 = -1$:",
        cycle:
          "Łatwo je zapamiętać: idąc po cyklu $i \\to j \\to k \\to i$ do przodu, dostajemy znak plus, a idąc wstecz – minus. To dokładnie reguły iloczynu wektorowego wektorów bazowych ($i \\times j = k$) i nie jest to przypadek: iloczyn wektorowy pojawi się wewnątrz iloczynu kwaternionów. Już teraz widać, że $ij = k$, ale $ji = -k$: kolejność czynników ma znaczenie.",
      },
    },
    "scalar-vector": {
      title: "Skalar i wektor",
      paragraphs: {
        form: "Kwaternion ma jedną część rzeczywistą i trzy współczynniki przy $i$, $j$, $k$. Wygodnie jest potraktować część rzeczywistą jako **część skalarną** $s$, a trzy pozostałe współczynniki zebrać w **część wektorową** $\\mathbf{v}$. Kwaternion możemy więc zapisać w równoważnej postaci:",
        basis:
          "Jeśli $i$, $j$, $k$ potraktujemy jako wektory bazowe $\\mathbb{R}^3$, to wektor $\\mathbf{v}$ jest ich kombinacją liniową, a kwaternion przyjmuje postać",
        example: "Ten sam kwaternion można więc zapisać na oba sposoby, na przykład",
        notation:
          "Na tej stronie wektory piszemy pogrubioną czcionką ($\\mathbf{v}$, $\\mathbf{a}$, $\\mathbf{p}$); slajdy zapisują je przeważnie zwykłymi literami. To właśnie postać skalarno-wektorowa sprawia, że kwaterniony przydają się w geometrii: w części wektorowej zapiszemy punkt albo oś obrotu, a część skalarna razem z długością wektora zakoduje kąt.",
      },
    },
    product: {
      title: "Mnożenie",
      paragraphs: {
        formula:
          "Podstawowym działaniem, jakiego będziemy potrzebować, jest **mnożenie**. W postaci skalarno-wektorowej iloczyn kwaternionów $q_a = [s_a, \\mathbf{a}]$ i $q_b = [s_b, \\mathbf{b}]$ to",
        reading:
          "Przeanalizujmy go po kolei. Część skalarna to iloczyn skalarów minus iloczyn skalarny wektorów. Część wektorowa to suma wektorów pomnożonych przez skalar drugiego kwaternionu i iloczynu wektorowego $\\mathbf{a}\\times\\mathbf{b}$.",
        origin:
          "Skąd ten wzór? Wymnóżmy $(s_a + \\mathbf{a})(s_b + \\mathbf{b})$ wyraz po wyrazie. Trzy z czterech składników to zwykłe mnożenie przez liczbę. Czwarty to iloczyn dwóch części wektorowych; rozpisany za pomocą reguł $i^2 = -1$, $ij = k$, … z poprzednich sekcji daje",
        check:
          "Sprawdźmy to na jednostkach: $[0, i][0, j] = [-i\\cdot j,\\ i\\times j] = [0, k]$, czyli $ij = k$, oraz $[0, i][0, i] = [-1, \\mathbf{0}]$, czyli $i^2 = -1$. Iloczyn kwaternionów zawiera więc oba znane iloczyny wektorów: skalarny w części skalarnej i wektorowy w części wektorowej.",
      },
    },
    "not-commutative": {
      title: "Mnożenie nie jest przemienne",
      paragraphs: {
        claim:
          "Iloczyn wektorowy zmienia znak po zamianie czynników, $\\mathbf{b}\\times\\mathbf{a} = -\\mathbf{a}\\times\\mathbf{b}$, a reszta wzoru na iloczyn jest symetryczna. Dlatego w ogólności $q_a q_b \\ne q_b q_a$ i wykład mocno to podkreśla: **mnożenie kwaternionów nie jest przemienne**. W przykładzie z wykładu bierzemy",
        parts:
          "Tutaj $s_a = 2$, $\\mathbf{a} = -2i + 3j - 4k$, $s_b = 1$ i $\\mathbf{b} = -2i + 5j - 6k$. W obu iloczynach korzystamy z tego samego iloczynu skalarnego i wektorowego:",
        difference:
          "Części skalarne są równe, a części wektorowe różne. Różnica to zawsze podwojony iloczyn wektorowy, więc dwa kwaterniony są przemienne dokładnie wtedy, gdy ich części wektorowe są równoległe (albo jedna z nich jest zerowa):",
        necessity:
          "To nie wada, lecz konieczność. Obroty przestrzeni też nie są przemienne: obróć książkę o 90° wokół osi pionowej, a potem o 90° wokół osi poziomej, a następnie zacznij od nowa w odwrotnej kolejności – książka znajdzie się w innym położeniu. Mnożenie liczb opisujących obroty musi więc tak samo zależeć od kolejności.",
      },
    },
    "product-matrix": {
      title: "Postać macierzowa mnożenia",
      paragraphs: {
        intro:
          "Przy ustalonym $q_a$ iloczyn $q_a q_b$ zależy liniowo od czterech liczb kwaternionu $q_b$, więc mnożenie kwaternionów możemy również przedstawić w postaci macierzowej: macierz $4\\times 4$ zbudowana z $q_a = [s_a, x_a i + y_a j + z_a k]$ razy kolumna $(s_b, x_b, y_b, z_b)$:",
        check:
          "Każdy wiersz to jedna rozpisana składowa wzoru na iloczyn; pierwszy wiersz to na przykład $s_a s_b - x_a x_b - y_a y_b - z_a z_b = s_a s_b - \\mathbf{a}\\cdot\\mathbf{b}$. Dla przykładu z wykładu:",
        cost: "Postać macierzowa pozwala też policzyć koszt: macierz $4\\times 4$ razy kolumna to 16 mnożeń i 12 dodawań i tyle właśnie kosztuje jeden iloczyn kwaternionów. Oznaczenie $L(q_a)$ (od mnożenia przez $q_a$ z *lewej* strony) jest nasze; na slajdach macierz jest po prostu wypisana.",
      },
    },
    addition: {
      title: "Dodawanie/odejmowanie i mnożenie przez skalar",
      paragraphs: {
        sum: "Dodawanie/odejmowanie kwaternionów odbywa się składowa po składowej, jak dla wektorów o czterech składowych:",
        scalar: "Podobnie wygląda **mnożenie przez skalar** $\\lambda$:",
        example: "Dla kwaternionów z przykładu:",
        note: "W przeciwieństwie do iloczynu te działania są przemienne. Mnożenie przez skalar przyda się później: kwaternion $q$ i każda jego niezerowa wielokrotność $\\lambda q$ opisują ten sam obrót, dlatego do obrotów zawsze wystarczą kwaterniony o normie jeden.",
      },
    },
    "pure-quaternion": {
      title: "Czysty kwaternion",
      paragraphs: {
        definition:
          "Kwaternion, dla którego $s = 0$, nazywamy **czystym kwaternionem**. Czysty kwaternion $[0, \\mathbf{p}]$ to po prostu wektor $\\mathbf{p}$ z $\\mathbb{R}^3$ umieszczony w $\\mathbb{H}$.",
        split:
          "Każdy niezerowy wektor to jego długość razy wektor o długości jeden, $\\mathbf{v} = v\\hat{\\mathbf{v}}$, gdzie $v = \\|\\mathbf{v}\\|$ i $\\|\\hat{\\mathbf{v}}\\| = 1$, więc czysty kwaternion możemy przedstawić w postaci",
        example: "Na przykład $\\|3i + 4k\\| = 5$, więc",
        role: "W czystych kwaternionach będziemy przechowywać obracane punkty. Iloczyn dwóch czystych kwaternionów, $[0, \\mathbf{a}][0, \\mathbf{b}] = [-\\mathbf{a}\\cdot\\mathbf{b},\\ \\mathbf{a}\\times\\mathbf{b}]$, w ogólności *nie* jest czysty – to pierwsza wskazówka, dlaczego do obrotu punktu nie wystarczy jedno mnożenie.",
      },
    },
    "unit-quaternion": {
      title: "Kwaternion jednostkowy",
      paragraphs: {
        slides:
          "Kwaternion postaci $[0, \\hat{\\mathbf{v}}]$, gdzie $\\|\\hat{\\mathbf{v}}\\| = 1$, wykład nazywa **kwaternionem jednostkowym**:",
        strictly:
          "Uwaga terminologiczna. W większości podręczników kwaternion jednostkowy to *każdy* kwaternion o normie jeden, $|q| = 1$, niezależnie od części skalarnej (normę poznamy dwie sekcje dalej). Kwaternion $[0, \\hat{\\mathbf{v}}]$ to szczególny przypadek, który jest przy tym czysty, więc, ściśle mówiąc, jest to *czysty kwaternion jednostkowy*. Ta różnica ma znaczenie, bo kwaterniony, które obracają przestrzeń, są jednostkowe w ogólnym sensie i prawie nigdy nie są czyste, na przykład",
        square:
          "Czyste kwaterniony jednostkowe mają własność, która później wyjaśni wzór na obrót. Podnosząc taki kwaternion do kwadratu według wzoru na iloczyn, dostajemy",
        meaning:
          "czyli każdy czysty kwaternion jednostkowy jest pierwiastkiem z $-1$, tak jak $i$. Kwaternion obrotu $\\cos\\frac12\\theta + \\sin\\frac12\\theta\\,\\hat{\\mathbf{v}}$ wygląda więc dokładnie jak liczba zespolona $\\cos\\varphi + i\\sin\\varphi$ z pierwszej sekcji (dla $\\varphi = \\frac12\\theta$), a rolę $i$ gra w nim oś $\\hat{\\mathbf{v}}$.",
      },
    },
    conjugate: {
      title: "Kwaternion sprzężony",
      paragraphs: {
        definition:
          "**Kwaternion sprzężony** do kwaternionu $q = [s, \\mathbf{v}]$ ma tę samą część skalarną i przeciwną część wektorową:",
        example: "Dla przykładu z wykładu:",
        properties: "Sprzężenie kwaternionu ma dwie własności:",
        why: "Pierwsza wynika stąd, że w iloczynie $q$ i kwaternionu sprzężonego nie zostaje część wektorowa: składniki $s\\mathbf{v}$ i $-s\\mathbf{v}$ się znoszą, a $\\mathbf{v}\\times\\mathbf{v} = \\mathbf{0}$. W odwrotnej kolejności dzieje się to samo.",
        order:
          "Druga odwraca kolejność czynników, tak jak transpozycja dla macierzy, $(AB)^T = B^T A^T$. To konsekwencja nieprzemienności mnożenia; ta sama reguła wróci przy kwaternionie odwrotnym.",
      },
    },
    norm: {
      title: "Norma",
      paragraphs: {
        definition:
          "**Norma** (długość) kwaternionu $q = [s, \\mathbf{v}]$ to długość jego czterech składowych traktowanych jak wektor z $\\mathbb{R}^4$:",
        properties:
          "Norma ma trzy własności. Pierwszą, $qq^* = |q|^2$, pokazała już poprzednia sekcja; dwie pozostałe mówią, że norma iloczynu jest iloczynem norm:",
        example: "W przykładzie z wykładu:",
        why: "Ta reguła sprawia, że kwaterniony jednostkowe nadają się do obrotów: jeśli $|q_a| = |q_b| = 1$, to $|q_a q_b| = 1$, więc składanie obrotów nigdy nie wyprowadza poza kwaterniony jednostkowe.",
      },
    },
    normalised: {
      title: "Kwaternion znormalizowany",
      paragraphs: {
        definition:
          "Dzieląc niezerowy kwaternion przez jego normę, dostajemy kwaternion o normie jeden. Kwaternion $q'$ nazywamy **znormalizowanym**, gdy",
        example: "Dla przykładu z wykładu:",
        practice:
          "W praktyce program przechowuje orientację właśnie jako kwaternion znormalizowany. Po wielu mnożeniach błędy zaokrągleń powoli oddalają $|q|$ od jedynki, a ponowna normalizacja kosztuje 4 mnożenia, 3 dodawania, jeden pierwiastek i 4 dzielenia – dużo mniej niż naprawianie macierzy obrotu. Kwaternion zerowy nie ma postaci znormalizowanej.",
      },
    },
    inverse: {
      title: "Kwaternion odwrotny",
      paragraphs: {
        definition:
          "Każdy niezerowy kwaternion $q$ ma **kwaternion odwrotny** $q^{-1}$, dla którego $qq^{-1} = q^{-1}q = 1$:",
        why: "Wzór jest poprawny, ponieważ $qq^*$ jest liczbą rzeczywistą $|q|^2$:",
        order:
          "Podobnie jak przy sprzężeniu, odwrotność iloczynu odwraca kolejność – jak ze skarpetkami i butami: co zakładamy na końcu, zdejmujemy na początku.",
        unit: "Dla kwaternionu o normie jeden mamy $|q|^2 = 1$, więc kwaternion odwrotny to po prostu kwaternion sprzężony, bez żadnego dzielenia. Dlatego w kodzie obrotów pisze się $q^*$ tam, gdzie na slajdach jest $q^{-1}$:",
        example: "Dla $q_a$ z przykładu mamy $|q_a|^2 = 33$, więc",
      },
    },
    rotation: {
      title: "Obrót",
      paragraphs: {
        setup:
          "Pora na powód, dla którego kwaterniony trafiły do wykładu z grafiki. Weźmy oś wyznaczoną przez wektor jednostkowy $\\hat{\\mathbf{v}}$ i kąt $\\theta$ i zbudujmy kwaternion",
        point: "Obracany punkt (wektor) $\\mathbf{p}$ umieszczamy w czystym kwaternionie:",
        claim: "Jeśli policzymy",
        result:
          "to okazuje się, że otrzymujemy czysty kwaternion przechowujący wektor $\\mathbf{p}'$, czyli wektor $\\mathbf{p}$ obrócony wokół osi $\\hat{\\mathbf{v}}$ o kąt $\\theta$. W ten sposób kwaterniony realizują **obrót**.",
        direction:
          "W którą stronę? Zgodnie z **regułą prawej dłoni**: kciuk prawej dłoni wskazuje kierunek $\\hat{\\mathbf{v}}$, a zgięte palce pokazują kierunek dodatniego kąta $\\theta$. Równoważnie: patrząc z końca wektora $\\hat{\\mathbf{v}}$ w stronę początku układu, obrót o dodatni kąt odbywa się przeciwnie do ruchu wskazówek zegara. Najprostszy test to obrót o 90° wokół $k$ (osi $z$), który musi przeprowadzić $i$ na $j$, a $j$ na $-i$:",
        sandwich:
          "Dlaczego „kanapka” $qpq^{-1}$, a nie samo $qp$? Rozłóżmy $\\mathbf{p}$ na składową równoległą do osi i składową do niej prostopadłą. Składową prostopadłą obraca już samo mnożenie przez $q$ z lewej strony, ale tylko o *połowę* kąta:",
        parallel:
          "Natomiast składowa równoległa do osi daje w $qp$ niezerową część skalarną, więc wynik przestaje być czystym kwaternionem, czyli punktem:",
        repair:
          "Mnożenie przez $q^{-1}$ z prawej strony naprawia jedno i drugie: obraca składową prostopadłą o drugą połowę kąta i znosi część skalarną wniesioną przez składową równoległą. Dlatego kwaternion zawiera $\\frac12\\theta$, a nie $\\theta$: każda strona kanapki dokłada połowę obrotu. W sumie kanapka daje znany wzór na obrót wokół osi (wzór Rodriguesa):",
        remarks:
          "Jeszcze dwie uwagi. Kanapka nie zależy od normy $q$, bo $(\\lambda q)p(\\lambda q)^{-1} = qpq^{-1}$, więc każdy niezerowy kwaternion opisuje jakiś obrót, a kod obrotów najpierw go normalizuje. A skoro występuje połowa kąta, kąty $\\theta$ i $\\theta + 360^\\circ$ dają kwaterniony $q$ i $-q$, które opisują ten sam obrót (zob. *Podwójne pokrycie* niżej).",
      },
    },
    "inverse-rotation": {
      title: "Obrót w odwrotną stronę",
      paragraphs: {
        claim:
          "Kwaternion $q^{-1}pq$ dokonuje obrotu w odwrotną stronę, tzn. o kąt $-\\theta$. Powód: dla kwaternionu o normie jeden kwaternion odwrotny to kwaternion sprzężony, a zmiana znaku części wektorowej to to samo co zmiana znaku kąta, bo cosinus jest funkcją parzystą, a sinus nieparzystą:",
        undo: "Zatem $q^{-1}pq$ to kanapka obrotu o $-\\theta$ i cofa ona $qpq^{-1}$:",
        transpose:
          "To kwaternionowy odpowiednik mnożenia przez transpozycję macierzy obrotu, która jest jej macierzą odwrotną.",
      },
    },
    "rotation-matrix": {
      title: "Macierz obrotu",
      paragraphs: {
        setup:
          "Karty graficzne i większość silników pracują na macierzach. Niech $q = [s, xi + yj + zk]$ i $|q| = 1$ oraz $p = [0, x_p i + y_p j + z_p k]$. Po rozpisaniu obu iloczynów kwaternion $qpq^{-1}$ można zapisać w postaci macierzowej: macierz $4\\times 4$ nie zmienia zerowej części skalarnej, a na wektor działa blokiem $R$ o wymiarach $3\\times 3$:",
        matrix: "Macierz",
        columns:
          "reprezentuje **macierz obrotu** kwaternionu $q$. Jej kolumny to obrazy $i$, $j$ i $k$. Dla obrotu o 90° wokół $k$ z sekcji *Obrót* macierz przeprowadza $i$ na $j$, a $j$ na $-i$, tak jak powinna:",
        notes:
          "Każdy wyraz składa się z iloczynów dwóch spośród $s, x, y, z$, więc zamiana $q$ na $-q$ niczego nie zmienia: $q$ i $-q$ dają tę samą macierz. Wzór zakłada $|q| = 1$; każdy inny kwaternion trzeba najpierw znormalizować. Gotowa macierz obraca punkt kosztem 9 mnożeń i 6 dodawań, dlatego renderer zamienia kwaternion na macierz raz, a potem stosuje ją do tysięcy wierzchołków.",
      },
    },
    composition: {
      title: "Złożenie obrotów",
      paragraphs: {
        setup:
          "Załóżmy, że chcemy dokonać dwóch obrotów po sobie, które są reprezentowane przez kwaterniony $q_1$ i $q_2$. Najpierw dokonujemy obrotu za pomocą $q_1$:",
        second:
          "a następnie obracamy wynik za pomocą $q_2$. Łączność mnożenia i wzór $(q_2 q_1)^{-1} = q_1^{-1} q_2^{-1}$ z sekcji o kwaternionie odwrotnym dają",
        order:
          "Złożenie obrotów to zatem jeden obrót, kwaternionem $q_2 q_1$. Uwaga na kolejność: **najpierw $q_1$, potem $q_2$ to iloczyn $q_2 q_1$**. Kwaternion zapisany najbliżej $p$ działa pierwszy, tak jak przy składaniu funkcji, $g(f(x))$, i przy macierzach, $R_2 R_1 \\mathbf{p}$.",
        example:
          "Przykład pokazuje, że kolejność naprawdę ma znaczenie. Niech $q_1$ będzie obrotem o 90° wokół $i$ (osi $x$), a $q_2$ obrotem o 90° wokół $j$ (osi $y$):",
        result:
          "Oba iloczyny to obroty o $120^\\circ$, ale wokół różnych osi, o kierunkach $(1, 1, -1)$ i $(1, 1, 1)$, i przeprowadzają $i$ w różne miejsca:",
      },
    },
    efficiency: {
      title: "Składanie obrotów: najpierw kwaterniony, potem macierz",
      paragraphs: {
        claim:
          "Kuszące jest przekonwertowanie kwaternionów na macierze i wymnożenie ich. Wykład ostrzega, że nie jest to najbardziej efektywny sposób składania obrotów: najlepiej składać je jako kwaterniony, a otrzymany kwaternion przekonwertować na macierz raz, na końcu. Obie drogi dają tę samą macierz,",
        counts:
          "ale kosztują różnie. W prostym zapisie iloczyn kwaternionów to 16 mnożeń (×) i 12 dodawań (+), a iloczyn dwóch macierzy $3\\times 3$ to 27 mnożeń i 18 dodawań:",
        conversion:
          "Zamiana kwaternionu na macierz kosztuje 3 podwojenia, 9 mnożeń i 12 dodawań lub odejmowań, więc konwersja obu kwaternionów przed mnożeniem tylko dokłada pracy. Przy długich łańcuchach obrotów, np. w stawach szkieletu postaci albo przy orientacji aktualizowanej w każdej klatce, kwaterniony zajmują też 4 liczby zamiast 9 i łatwiej utrzymać je jako poprawny obrót: normalizacja kwaternionu jest tańsza niż naprawianie macierzy.",
        caveat:
          "Liczenie działań to tylko model: rzeczywista szybkość zależy od procesora, kompilatora i pamięci. Ilustracja poniżej mierzy obie drogi w twojej przeglądarce.",
      },
    },
    "double-cover": {
      title: "Podwójne pokrycie",
      paragraphs: {
        intro:
          "Ta i następna sekcja wykraczają poza wykład. Każdemu obrotowi odpowiadają dokładnie dwa kwaterniony jednostkowe: $q$ i $-q$. Znaki znoszą się w kanapce, bo $(-q)^{-1} = -q^{-1}$:",
        angle:
          "W języku osi i kąta $-q$ to obrót o $\\theta + 360^\\circ$, czyli ten sam obrót, bo połowa kąta zmienia się o $180^\\circ$:",
        turn: "W szczególności dla pełnego obrotu wzór daje nie $1$, lecz $-1$, choć oba kwaterniony opisują ten sam obrót, czyli brak obrotu:",
        meaning:
          "Matematycy mówią, że kwaterniony jednostkowe pokrywają obroty dwukrotnie. W praktyce: nie porównuj dwóch orientacji składowa po składowej (sprawdzaj, czy $q_a = \\pm q_b$), a przy interpolacji wybieraj znak dający krótszą drogę, jak w następnej sekcji. Ciekawą konsekwencją jest sztuczka z paskiem: pasek skręcony o 720° da się rozplątać bez obracania jego końców, a skręcony o 360° – nie. To ta sama różnica między $-1$ a $1$, widoczna w świecie fizycznym.",
      },
    },
    slerp: {
      title: "Płynna interpolacja: slerp",
      paragraphs: {
        problem:
          "Animacja często potrzebuje orientacji pośrednich między dwiema klatkami kluczowymi $q_a$ i $q_b$. Interpolacja kątów Eulera albo wyrazów macierzy daje nierówny, a nawet niepoprawny ruch. Kwaterniony jednostkowe leżą na sferze jednostkowej w $\\mathbb{R}^4$, więc naturalną drogą jest łuk koła wielkiego między nimi, przebywany ze stałą prędkością: **interpolacja sferyczna**, w skrócie **slerp** (ang. *spherical linear interpolation*; Ken Shoemake, 1985).",
        angle: "Kąt $\\Omega$ między kwaternionami daje ich czterowymiarowy iloczyn skalarny:",
        formula: "a dla $t$ od 0 do 1",
        sign: "Jeśli $q_a \\cdot q_b < 0$, najpierw zastępujemy $q_b$ przez $-q_b$: to ten sam obrót (podwójne pokrycie), a łuk do niego jest krótszy, więc animacja idzie krótszą drogą. Obie orientacje dzieli obrót o kąt $2\\Omega$, a slerp przechodzi go ze stałą prędkością kątową. W połowie drogi od braku obrotu do obrotu o 90° wokół $k$ leży obrót o 45°:",
        nlerp:
          "Tańsze przybliżenie, znormalizowana interpolacja liniowa ($(1 - t)\\,q_a + t\\,q_b$ podzielone przez normę), idzie tą samą drogą, ale nie ze stałą prędkością; dla bliskich klatek kluczowych różnica jest niewielka.",
        power:
          "Tę samą drogę można krócej zapisać za pomocą potęgi. Dla kwaternionu jednostkowego $q = [\\cos\\tfrac12\\theta, \\sin\\tfrac12\\theta\\,\\hat{\\mathbf{v}}]$ potęga $q^t$ to obrót o $t\\theta$ wokół tej samej osi, czyli ułamek $t$ tego obrotu. Slerp mnoży $q_a$ przez ułamek $t$ obrotu $q_a^{-1}q_b$, który prowadzi od $q_a$ do $q_b$, bo $q_a\\,(q_a^{-1}q_b) = q_b$ (ze znakiem $q_b$ wybranym jak wyżej):",
      },
    },
    euler: {
      title: "Kąty Eulera i blokada przegubu",
      paragraphs: {
        intro:
          "Także ta sekcja i dwie następne wykraczają poza wykład. W sekcji o slerpie wspomnieliśmy, że interpolacja kątów Eulera daje nierówny ruch; tu wyjaśniamy, czym są kąty Eulera i dlaczego silniki przechowują zamiast nich kwaterniony. Kąty Eulera zapisują obrót jako trzy obroty wokół osi układu, w kolejności oznaczonej literami.",
        order:
          "W nazewnictwie three.js kolejność ZYX to macierz $R_z(\\alpha)R_y(\\beta)R_x(\\gamma)$. Czytana od lewej obraca o $\\alpha$ wokół $z$ (odchylenie), potem o $\\beta$ wokół nowej osi $y$ (pochylenie), potem o $\\gamma$ wokół najnowszej osi $x$ (przechylenie): to obroty *wewnętrzne*, każdy wokół osi ustawionych przez poprzedni. Czytany od prawej ten sam iloczyn obraca wokół nieruchomych osi $x$, potem $y$, potem $z$: to obroty *zewnętrzne*, w odwrotnej kolejności. W układzie współrzędnych ilustracji (oś $z$ w górę) ZYX jest kolejnością naturalną. Jej kwaternion to iloczyn kwaternionów trzech obrotów, w tej samej kolejności:",
        lock: "Zawieszenie kardanowe (gimbal) buduje dokładnie ten iloczyn: trzy zagnieżdżone pierścienie, z których każdy obraca wszystko, co jest w nim. Gdy środkowy kąt wynosi $\\pm 90^\\circ$, oś pierścienia wewnętrznego pokrywa się z osią zewnętrznego, więc liczy się tylko suma albo różnica pierwszego i trzeciego kąta: jeden stopień swobody przepada. To **blokada przegubu** (ang. *gimbal lock*). Żaden obrót żadnego pierścienia nie obróci samolotu wokół trzeciego kierunku, a przeliczenie z powrotem na kąty nie ma jednej odpowiedzi (umownie trzeci kąt ustawia się na 0).",
        storage:
          "Kwaternion jednostkowy nie ma takiego punktu: każda orientacja to punkt na sferze kwaternionów jednostkowych, a każdy mały obrót wokół dowolnej osi to mały krok po niej. Dlatego silniki przechowują orientacje jako kwaterniony, interpolują je slerpem, a kąty Eulera udostępniają tylko do edycji przez człowieka.",
      },
    },
    forms: {
      title: "Jeden obrót, cztery postaci",
      paragraphs: {
        intro:
          "Obrót można zapisać w czterech postaciach: jako oś i kąt, kwaternion jednostkowy, macierz obrotu $3 \\times 3$ i trzy kąty Eulera. Silniki i formaty plików używają jednej lub kilku z nich, więc programista ciągle przelicza jedną na drugą. Od osi i kąta do kwaternionu prowadzi wzór z wykładu $q = [\\cos\\tfrac12\\theta, \\sin\\tfrac12\\theta\\,\\hat{\\mathbf{v}}]$, a od kwaternionu do macierzy jego macierz $R$.",
        back: "W drodze powrotnej, od $R$ do $q$, odczytujemy kwaternion z przekątnej $R$. Liczba 1 plus suma wyrazów przekątnej, wziętych z odpowiednimi znakami, daje czterokrotność kwadratu każdej składowej:",
        largest:
          "Te cztery liczby sumują się do 4, więc największa wynosi co najmniej 1. Bierzemy pierwiastek z największej; pozostałe trzy składowe to sumy lub różnice wyrazów spoza przekątnej podzielone przez czterokrotność tej wyznaczonej składowej (np. przez $4s$). Gdy największa jest $4s^2$:",
        why: "Dlaczego największa? W pobliżu obrotu o 180° $s = \\cos\\tfrac12\\theta$ jest bliskie 0, a dzielenie przez liczbę bliską 0 wzmacnia błędy zaokrągleń; przy dokładnie 180° powyższy wzór dzieli 0 przez 0. Największa z czterech liczb, $4c^2$, wynosi co najmniej 1, więc wyznaczona z niej składowa $c$ ma co najmniej $\\tfrac12$, a dzielnik $4c$ co najmniej 2: błędy pozostają małe. To metoda Shepperda (1978). Daje $q$ albo $-q$, czyli ten sam obrót; zwykle wybiera się $s \\ge 0$.",
        engines:
          "Silniki różnią się też tym, jak zapisują kwaternion i jak zorientowany jest ich układ współrzędnych. three.js, gl-matrix i glTF stawiają skalar na końcu, $[x, y, z, w]$; konstruktory GLM i Eigen przyjmują najpierw $w$. glTF i Unity ustalają oś $y$ w górę, a układ współrzędnych Unity jest lewoskrętny. Ilustracja zapisuje obrót dla każdego z nich, przeliczony tam, gdzie jego układ współrzędnych różni się od prawoskrętnego układu tej strony z osią $z$ w górę.",
      },
    },
    between: {
      title: "Obrót jednego kierunku na drugi",
      paragraphs: {
        intro:
          "Programy często potrzebują obrotu, który przeprowadza jeden kierunek na drugi: skierować kamerę na cel, obrócić postać w stronę, w którą idzie, postawić model na zboczu. Dla wektorów jednostkowych $\\mathbf{a}$ i $\\mathbf{b}$ najkrótszy taki obrót odbywa się w ich płaszczyźnie, wokół $\\mathbf{a}\\times\\mathbf{b}$, o kąt między nimi (w three.js to setFromUnitVectors):",
        opposite:
          "Kąt bierzemy z atan2, a nie z $\\arccos(\\mathbf{a}\\cdot\\mathbf{b})$, który traci cyfry w pobliżu 0° i 180°. Gdy $\\mathbf{b} = -\\mathbf{a}$, iloczyn wektorowy jest zerowy, a każda oś prostopadła do $\\mathbf{a}$ daje obrót o 180° na $\\mathbf{b}$. Nie ma jednego najkrótszego obrotu, więc program musi któryś wybrać; kod, który zapomina o tym przypadku, dzieli przez zero.",
      },
    },
  },
  figures: {
    units: {
      title: "Tabliczka mnożenia Hamiltona",
      caption:
        "Wiersz razy kolumna: wybierz jednostkę z lewej i jednostkę z góry, aby zobaczyć ich iloczyn i regułę, z której wynika. Porównaj $ij$ z $ji$.",
    },
    noncommutative: {
      title: "Kolejność ma znaczenie",
      caption:
        "Wykonaj te same dwa obroty w obu kolejnościach i porównaj, gdzie trafia obiekt. Potem wybierz dwa obroty wokół tej samej osi: teraz kolejność nie ma znaczenia.",
    },
    product: {
      title: "Kalkulator kwaternionów",
      caption:
        "Wpisz dwa kwaterniony w notacji z wykładu, np. $[2, -2i + 3j - 4k]$, aby zobaczyć $q_a q_b$ i $q_b q_a$, macierz $L(q_a)$, sumę, różnicę i iloczyn przez skalar. Zacznij od przykładu z wykładu, a potem zamień czynniki miejscami.",
    },
    properties: {
      title: "Sprzężenie, norma, odwrotność",
      caption:
        "Wpisz dowolny kwaternion, aby zobaczyć $q^*$, $|q|$, $q/|q|$ i $q^{-1}$ i sprawdzić, że $qq^{-1} = 1$. Spróbuj kwaternionu zerowego: nie ma odwrotności.",
    },
    rotation: {
      title: "Obrót wektora przez $qpq^{-1}$",
      caption:
        "Ustaw oś $\\hat{\\mathbf{v}}$, kąt $\\theta$ i wektor $\\mathbf{p}$; ilustracja pokazuje $\\mathbf{p}$, oś i obrócony wektor. Sprawdź regułę prawej dłoni dla dodatniego kąta, a potem przełącz na $q^{-1}pq$ i zobacz obrót w odwrotną stronę.",
    },
    matrix: {
      title: "Od kwaternionu do macierzy",
      caption:
        "Zmieniaj obrót i obserwuj, jak każdy wyraz $R$ wynika ze wzoru; porównaj kolumny $R$ z tym, dokąd trafiają $i$, $j$ i $k$.",
    },
    composition: {
      title: "Najpierw $q_1$, potem $q_2$",
      caption:
        "Wybierz dwa obroty i porównaj wykonanie najpierw $q_1$, a potem $q_2$, z jednym kwaternionem $q_2 q_1$ oraz z błędną kolejnością $q_1 q_2$. Liczby działań i pomiar czasu na twoim urządzeniu porównują składanie kwaternionów z mnożeniem macierzy.",
    },
    slerp: {
      title: "Slerp i podwójne pokrycie",
      caption:
        "Wybierz dwie orientacje i przesuwaj $t$ od 0 do 1, aby zobaczyć obrót ze stałą prędkością. Zmień znak $q_b$: obrót się nie zmienia, ale bez reguły krótszego łuku droga biegłaby dłuższym łukiem.",
    },
    euler: {
      title: "Zawieszenie kardanowe (gimbal)",
      caption:
        "Zmieniaj trzy kąty i patrz, jak każdy pierścień obraca wszystko, co jest w nim. Ustaw środkowy kąt na 90° (albo −90°): pierścienie wewnętrzny i zewnętrzny ustawiają się w jednej płaszczyźnie, a „Wypróbuj” pokazuje, że ich obroty dają teraz to samo. Zmień kolejność, aby zobaczyć pięć pozostałych zawieszeń.",
    },
    interpolation: {
      title: "Kąty a slerp",
      caption:
        "Te same dwie orientacje połączone na dwa sposoby: każdy kąt Eulera zmienia się w stałym tempie (pierwszy widok: po lewej, a na wąskim ekranie u góry) i slerp (drugi). Naciśnij Odtwórz i porównaj kropki, po jednej co ósmą część czasu: kąty raz się zagęszczają, raz rozrzedzają, a kropki slerpa leżą równo na jednym łuku.",
    },
    convert: {
      title: "Jeden obrót, cztery postaci",
      caption:
        "Zmień dowolną postać: oś i kąt, kwaternion, macierz albo kąty Eulera, i zobacz, jak pozostałe trzy nadążają. Ustaw środkowy kąt Eulera na 90°, aby zobaczyć blokadę przegubu, wpisz macierz, która nie jest obrotem, i skopiuj obrót do swojego silnika.",
    },
    between: {
      title: "Od a do b",
      caption:
        "Przeciągnij grot wektora b albo wpisz jego składowe i patrz, jak dziób obraca się na niego wokół a × b. Potem skieruj b dokładnie do tyłu: a × b znika, a ilustracja pokazuje oś, którą wybiera program.",
    },
  },
} satisfies LessonText;
